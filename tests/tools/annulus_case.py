"""A gas-only or frozen-particle cfdDemFoam case on the RFB annulus, for the tests: the
template cases/common/rfb_cfd (0/, system/, transportProperties) with the test's own
couplingProperties and controlDict, meshed by cases/common/rfb_mesh.py and blockMesh."""
import os
import shutil
import sys

from logged_run import run

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
TEMPLATE = os.path.join(ROOT, "cases", "common", "rfb_cfd")


def make_annulus_case(case, properties, particles, end, dt, mesh, blockmesh, env):
    """Write case/ (removed first): couplingProperties = properties (the text after the header),
    constant/particles.dat = particles (lines 'x y z d'), endTime end, deltaT dt; mesh: the
    arguments of rfb_mesh.py after the case (e.g. ['--nr', '24', '--periodic'])."""
    shutil.rmtree(case, ignore_errors=True)
    for sub in ("0", "system"):
        shutil.copytree(os.path.join(TEMPLATE, sub), os.path.join(case, sub))
    os.makedirs(os.path.join(case, "constant"))
    shutil.copy(os.path.join(TEMPLATE, "constant", "transportProperties"), os.path.join(case, "constant"))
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
    run([sys.executable, os.path.join(ROOT, "cases", "common", "rfb_mesh.py"), case] + mesh, env,
        os.path.join(case, "log.rfb_mesh"))
    run([blockmesh, "-case", case], env, os.path.join(case, "log.blockMesh"))
