#!/usr/bin/python3
"""voidageSmoothingLength (coupling/VoidageSmoother.h) in cfdDemFoam: frozen random particles in
the packed-bed box (tests/cases/packed_bed, 4 x 4 x 20 cells of 5 mm, walls all round), run on
1 and on 2 ranks with a smoothing length of 4 mm: the written voidage must be the same on both
bit for bit (every rank smooths the whole grid), the solid volume the same as without smoothing
(the solver's own balance of the cells' solid volume against the particles', to round-off:
the spreading is conservative, the walls keep it), and the field smoother (its
largest jump between neighbouring cells smaller than without).

  smoothing_ranks.py --solver BIN/cfdDemFoam [--blockmesh B] [--project-dir D] [--keep DIR]"""
import argparse
import os
import random
import shutil
import sys

from rfbcoating import mpi
from rfbcoating.openfoam import read_field
from rfbcoating.testing import run_logged as run, work_folder

ROOT = os.path.abspath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))
NX, NY, NZ = 4, 4, 20


def particles():
    rng = random.Random(3)
    return [(rng.uniform(0.001, 0.019), rng.uniform(0.001, 0.019), rng.uniform(0.021, 0.05), 0.002) for _ in range(700)]


def run_case(work, name, solver, blockmesh, env, np_, smoothing):
    case = os.path.join(work, name)
    shutil.rmtree(case, ignore_errors=True)
    shutil.copytree(os.path.join(ROOT, "tests", "cases", "packed_bed"), case)
    props = os.path.join(case, "constant", "couplingProperties")
    text = open(props).read()
    if "minVoidage      0;" not in text:
        sys.exit(f"{props}: 'minVoidage      0;' not found (the test case changed?)")
    open(props, "w").write(text.replace("minVoidage      0;", f"minVoidage      0;\nvoidageSmoothingLength {smoothing!r};"))
    with open(os.path.join(case, "constant", "particles.dat"), "w") as f:
        f.write("# x y z d (m)\n" + "".join(f"{x!r} {y!r} {z!r} {d!r}\n" for x, y, z, d in particles()))
    run([blockmesh, "-case", case], env, os.path.join(case, "log.blockMesh"))
    command = [os.path.abspath(solver), "-case", case]
    if np_ > 1:
        with open(os.path.join(case, "system", "decomposeParDict"), "w") as f:
            f.write("FoamFile { version 2.0; format ascii; class dictionary; object decomposeParDict; }\n"
                    f"numberOfSubdomains {np_};\nmethod simple;\ncoeffs {{ n (1 1 {np_}); }}\n")
        run(["/usr/bin/decomposePar", "-case", case], env, os.path.join(case, "log.decomposePar"))
        command = mpi.command(command + ["-parallel"], np_)
    log = run(command, env, os.path.join(case, "log.cfdDemFoam"))
    mpi.assert_ranks(log, np_, os.path.join(case, "log.cfdDemFoam"))
    if np_ > 1:
        run(["/usr/bin/reconstructPar", "-case", case, "-latestTime"], env, os.path.join(case, "log.reconstructPar"))
    times = sorted((d for d in os.listdir(case) if d.replace(".", "").isdigit() and float(d) > 0), key=float)
    progress = [l for l in log.splitlines() if l.startswith("progress:")]
    if not progress:
        sys.exit(f"{case}: no progress line")
    # the solver's own balance, in memory: sum (1 - eps) V + outside against the particles' volume
    error = float(progress[-1].split("solid volume error ")[1].split(",")[0])
    return read_field(os.path.join(case, times[-1], "voidage"), NX * NY * NZ), error


def largest_jump(eps):
    """Largest voidage difference between cells that share a face (x fastest, then y, z)."""
    jump = 0.0
    for k in range(NZ):
        for j in range(NY):
            for i in range(NX):
                c = i + NX * (j + NY * k)
                for di, dj, dk in ((1, 0, 0), (0, 1, 0), (0, 0, 1)):
                    if i + di < NX and j + dj < NY and k + dk < NZ:
                        jump = max(jump, abs(eps[c] - eps[(i + di) + NX * ((j + dj) + NY * (k + dk))]))
    return jump


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--solver", required=True)
    p.add_argument("--blockmesh", default="/usr/bin/blockMesh")
    p.add_argument("--project-dir", default="/usr/share/openfoam")
    p.add_argument("--keep")
    a = p.parse_args()
    env = dict(os.environ, WM_PROJECT_DIR=a.project_dir)
    with work_folder(a.keep, "smoothing-ranks-") as work:
        raw, _ = run_case(work, "raw", a.solver, a.blockmesh, env, 1, 0.0)
        one, error_one = run_case(work, "np1", a.solver, a.blockmesh, env, 1, 0.004)
        two, error_two = run_case(work, "np2", a.solver, a.blockmesh, env, 2, 0.004)
    failures = []
    if one != two:
        diff = max(abs(x - y) for x, y in zip(one, two))
        failures.append(f"the smoothed voidage differs between 1 and 2 ranks (largest difference {diff:.3g})")
    if max(error_one, error_two) > 1e-12:
        failures.append(f"solid volume error of the smoothed runs {error_one:.3g} / {error_two:.3g} (> 1e-12)")
    jumps = (largest_jump(raw), largest_jump(one))
    if not jumps[1] < jumps[0]:
        failures.append(f"the smoothed field is not smoother: largest jump {jumps[1]:.4f} against {jumps[0]:.4f}")
    print(f"solid volume error of the smoothed runs (the solver's balance) {error_one:.2e} (1 rank), {error_two:.2e} (2); 1 and 2 ranks "
          f"{'identical' if one == two else 'differ'}; largest jump between cells {jumps[0]:.4f} raw, {jumps[1]:.4f} smoothed; "
          f"voidage {min(one):.4f} to {max(one):.4f} smoothed ({min(raw):.4f} to {max(raw):.4f} raw)")
    if failures:
        sys.exit("FAILED:\n  " + "\n  ".join(failures))
    print("OK")


if __name__ == "__main__":
    main()
