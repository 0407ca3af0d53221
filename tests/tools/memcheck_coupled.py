#!/usr/bin/python3
"""A short coupled run under valgrind memcheck: the reduced RFB at the paper's settings (rotating
frame, lab-fixed bag filter mesh, spray on from the start, stability guard, checkpoints) for a few
CFD steps of cfdDemFoam, from a bed spun up for 0.1 s at 10 G in its own folder. Our code must be clean: no error and no definitely
lost block whose innermost frame outside valgrind's allocator and the C library lies in the build's own objects
(cfdDemFoam with the coupling core, librfbLiggghtsStyles.so). What memcheck reports inside
Debian's libraries (OpenFOAM, LIGGGHTS, Open MPI) is counted and listed by library, not failed
on: docs/sanitizers.md says what it is.

  memcheck_coupled.py [--steps 5] [--keep]

Exit 0 when our code is clean, 1 when it is not (each error printed with its stack), 2 on a
set-up failure; 77 (skipped) without valgrind."""
import argparse
import collections
import os
import re
import shutil
import subprocess
import sys
import tempfile
import xml.etree.ElementTree as ET

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.abspath(os.path.join(HERE, "..", ".."))
from rfbcoating import params, runs

DRIVER = os.path.join(ROOT, "cases", "rfb-reduced", "Allrun")


def ours(obj, build):
    return obj.startswith(build + os.sep) or os.path.basename(obj) in ("cfdDemFoam", "librfbLiggghtsStyles.so")


def classify(root, build):
    """(Counter of (kind, library) not ours, [(kind, what, frames)] ours) of a memcheck XML tree."""
    counts, mine = collections.Counter(), []
    for error in root.iter("error"):
        kind = error.findtext("kind")
        frames = [(f.findtext("obj") or "", f.findtext("fn") or "?", f.findtext("file"), f.findtext("line"))
                  for f in error.find("stack").iter("frame")]
        # the allocator's and the C library's frames (strdup, getline, ...) are not where a block was lost
        first = next((f for f in frames if "vgpreload" not in f[0] and "/valgrind/" not in f[0]
                      and not os.path.basename(f[0]).startswith("libc.so")), ("?", "?", None, None))
        if ours(first[0], build):
            xwhat = error.find("xwhat")
            mine.append((kind, error.findtext("what") or (xwhat.findtext("text") if xwhat is not None else ""), frames))
        else:
            counts[(kind, os.path.basename(first[0]) or "(unloaded object: an Open MPI plugin)")] += 1
    return counts, mine


SELF_TEST = """<valgrindoutput>
<error><kind>Leak_DefinitelyLost</kind><xwhat><text>8 bytes lost</text></xwhat><stack>
<frame><obj>/usr/libexec/valgrind/vgpreload_memcheck-amd64-linux.so</obj><fn>operator new[]</fn></frame>
<frame><obj>BUILD/bin/cfdDemFoam</obj><fn>Foam::CfdDemCoupling::evolve</fn><file>CfdDemCoupling.C</file><line>1</line></frame>
</stack></error>
<error><kind>InvalidRead</kind><what>Invalid read of size 16</what><stack>
<frame><obj>/usr/lib/openfoam/openfoam1912/platforms/linux64GccDPInt32Opt/lib/libOpenFOAM.so</obj><fn>Foam::sqr</fn></frame>
<frame><obj>BUILD/bin/cfdDemFoam</obj><fn>main</fn></frame>
</stack></error>
</valgrindoutput>"""


def self_test():
    """The classification on a made-up report: a leak allocated by our code is ours, an invalid read
    inside libOpenFOAM called from our main is not."""
    counts, mine = classify(ET.fromstring(SELF_TEST.replace("BUILD", "/b")), "/b")
    ok = len(mine) == 1 and mine[0][0] == "Leak_DefinitelyLost" and counts == {("InvalidRead", "libOpenFOAM.so"): 1}
    print("memcheck_coupled.py self-test: " + ("ok" if ok else f"FAILED: ours {mine}, others {dict(counts)}"))
    return ok


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--steps", type=int, default=5, help="CFD steps under memcheck (10 DEM steps each)")
    p.add_argument("--keep", action="store_true", help="keep the run folder")
    a = p.parse_args()
    if not self_test():
        sys.exit(1)
    if a.steps < 1:
        sys.exit("memcheck_coupled.py: --steps must be >= 1")
    if not shutil.which("valgrind"):
        print("skipped: valgrind is not installed")
        sys.exit(77)
    binary = os.path.join(runs.build_bin(), "cfdDemFoam")
    build = os.path.dirname(os.path.realpath(runs.build_bin()))
    work = tempfile.mkdtemp(prefix="rfb-memcheck-")
    case, bed = os.path.join(work, "case"), os.path.join(work, "bed")
    r = subprocess.run([os.path.join(ROOT, "cases", "rfb-dem", "Allrun"), "--spinup", "0.1", "--coat", "0", "--run-dir", bed],
                       stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, stdin=subprocess.DEVNULL)
    if r.returncode == 0:
        r = subprocess.run([DRIVER, "--umf", "annulus", "--end", "0.0045", "--coat-start", "0", "--restart",
                            os.path.join(bed, "bed_spunup.restart"), "--run-dir", case],
                           stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, stdin=subprocess.DEVNULL)
    if r.returncode != 0:
        print(f"memcheck_coupled.py: the case driver failed:\n{r.stdout[-2000:]}")
        sys.exit(2)
    for entry in os.listdir(case):
        if re.match(r"^[0-9.e+-]+$", entry) and entry != "0":
            shutil.rmtree(os.path.join(case, entry))
    shutil.rmtree(os.path.join(case, "checkpoints"), ignore_errors=True)
    control = os.path.join(case, "system", "controlDict")
    end = a.steps * 10 * params.read()["dt"]
    text = re.sub(r"\nendTime\s+[^;]+;", f"\nendTime         {end!r};", open(control).read())
    open(control, "w").write(re.sub(r"\nwriteInterval\s+[^;]+;", f"\nwriteInterval   {end!r};", text))
    report = os.path.join(case, "memcheck.xml")
    # Open MPI unloads its plugins at exit: kept loaded, their frames have names (docs/sanitizers.md)
    env = dict(os.environ, WM_PROJECT_DIR="/usr/share/openfoam", OMPI_MCA_mca_base_component_disable_dlclose="1")
    r = subprocess.run(["valgrind", "--tool=memcheck", "--xml=yes", f"--xml-file={report}", "--num-callers=40",
                        "--leak-check=full", "--show-leak-kinds=definite", "--errors-for-leak-kinds=definite",
                        binary, "-case", case], stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                       env=env, stdin=subprocess.DEVNULL)
    if r.returncode != 0 or "\nEnd" not in r.stdout:
        print(f"memcheck_coupled.py: cfdDemFoam under memcheck did not finish (exit {r.returncode}):\n{r.stdout[-2000:]}")
        sys.exit(2)
    counts, mine = classify(ET.parse(report).getroot(), build)
    print(f"memcheck: {a.steps} CFD steps of the reduced RFB (3529 particles); errors in Debian's libraries "
          f"(innermost frame's object), not ours:")
    for (kind, obj), n in sorted(counts.items()):
        print(f"  {n:4d} {kind:22s} {obj}")
    for kind, what, frames in mine:
        print(f"OURS: {kind}: {what}")
        for obj, fn, file, line in frames[:12]:
            print(f"    {fn}  ({file}:{line})" if file else f"    {fn}  [{os.path.basename(obj)}]")
    print(f"memcheck: {len(mine)} in our code")
    if a.keep or mine:
        print(f"memcheck: the run and its report: {case}")
    else:
        shutil.rmtree(work, ignore_errors=True)
    sys.exit(1 if mine else 0)


if __name__ == "__main__":
    main()
