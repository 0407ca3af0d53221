"""Building and running the small solver cases of the checks (tests/tools, validation/): a
command run with its output kept in a log, and a gas-only or frozen-particle cfdDemFoam case on
the RFB annulus.

The annulus case is the template cases/common/rfb_cfd (0/, system/, transportProperties) with
the check's own couplingProperties and controlDict, meshed by cases/common/rfb_mesh.py and
blockMesh. The template and the mesher are those of the tree holding this package."""
import contextlib
import os
import shutil
import subprocess
import sys
import tempfile

ROOT = os.path.abspath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))
ANNULUS_TEMPLATE = os.path.join(ROOT, "cases", "common", "rfb_cfd")


@contextlib.contextmanager
def work_folder(keep, prefix):
    """The folder a check runs in: `keep` (made if missing, always kept) or a new temporary one,
    removed when the check passes and kept, with its path printed, when it fails or stops."""
    work = keep or tempfile.mkdtemp(prefix=prefix)
    os.makedirs(work, exist_ok=True)
    try:
        yield work
    except BaseException:
        print(f"(the run is kept in {work})", file=sys.stderr)
        raise
    if not keep:
        shutil.rmtree(work, ignore_errors=True)


def replace_in(path, old, new):
    """Replace old (which must be there) by new in the file at path; exits the check naming the
    file when old is missing (the template it edits changed)."""
    text = open(path).read()
    if old not in text:
        sys.exit(f"{path}: '{old}' not found (the template changed?)")
    with open(path, "w") as f:
        f.write(text.replace(old, new))


def run_logged(command, env, log, timeout=900):
    """stdout of command (env: its environment, None for ours), its output kept in the file log;
    exits the check with the tail of that output when the command fails."""
    result = subprocess.run(command, env=env, capture_output=True, text=True, errors="replace", timeout=timeout)
    with open(log, "w") as f:
        f.write(result.stdout + result.stderr)
    if result.returncode != 0:
        sys.exit(f"{' '.join(command)} failed ({result.returncode}):\n{(result.stdout + result.stderr)[-3000:]}")
    return result.stdout


def spun_up_bed(work, spinup=0.1):
    """The reduced rotating-frame bed spun up for `spinup` s (cases/rfb-dem/Allrun --coat 0) into
    work/bed, its log work/log.bed; the folder (bed_spunup.restart, bed_spunup.dump). A short
    spin-up is enough for checks that need a bed, not a settled one."""
    bed = os.path.join(work, "bed")
    run_logged([os.path.join(ROOT, "cases", "rfb-dem", "Allrun"), "--spinup", repr(spinup), "--coat", "0",
                "--run-dir", bed], None, os.path.join(work, "log.bed"))
    return bed


def make_annulus_case(case, properties, particles, end, dt, mesh, blockmesh, env):
    """Write case/ (removed first): couplingProperties = properties (the text after the header),
    constant/particles.dat = particles (lines 'x y z d'), endTime end, deltaT dt; mesh: the
    arguments of rfb_mesh.py after the case (e.g. ['--nr', '24', '--periodic'])."""
    shutil.rmtree(case, ignore_errors=True)
    for sub in ("0", "system"):
        shutil.copytree(os.path.join(ANNULUS_TEMPLATE, sub), os.path.join(case, sub))
    os.makedirs(os.path.join(case, "constant"))
    shutil.copy(os.path.join(ANNULUS_TEMPLATE, "constant", "transportProperties"), os.path.join(case, "constant"))
    with open(os.path.join(case, "constant", "couplingProperties"), "w") as f:
        f.write("FoamFile { version 2.0; format ascii; class dictionary; object couplingProperties; }\n" + properties)
    with open(os.path.join(case, "constant", "particles.dat"), "w") as f:
        f.write("# x y z d (m)\n" + "".join(line + "\n" for line in particles))
    with open(os.path.join(case, "system", "controlDict"), "w") as f:
        f.write("FoamFile { version 2.0; format ascii; class dictionary; object controlDict; }\n"
                f"application cfdDemFoam;\nstartFrom startTime;\nstartTime 0;\nstopAt endTime;\nendTime {end};\n"
                f"deltaT {dt};\nwriteControl runTime;\n"
                f"writeInterval {end};\npurgeWrite 0;\nwriteFormat ascii;\nwritePrecision 12;\n"
                "timeFormat general;\ntimePrecision 8;\nrunTimeModifiable false;\n")
    os.remove(os.path.join(case, "system", "controlDict.template"))
    run_logged([sys.executable, os.path.join(ROOT, "cases", "common", "rfb_mesh.py"), case] + mesh, env,
               os.path.join(case, "log.rfb_mesh"))
    run_logged([blockmesh, "-case", case], env, os.path.join(case, "log.blockMesh"))
