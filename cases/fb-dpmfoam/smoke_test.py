#!/usr/bin/python3
"""Smoke test of cases/fb-dpmfoam (ctest, label integration): ./Allrun for --steps DPMFoam steps
(default 30, 4.5 ms) from our settled bed in a temporary folder, the spray open from t = 0, then
post.py. Passes when Allrun exits 0, every one of the settled bed's particles is still in the box
(centres a radius inside the walls, below the outlet), the drop in Pa is finite and between half
and five times the bed's weight per area (a packed bed pushed at u0 = 1.8 u_mf: Ergun above the
weight), and results/ reads back as rfb-results/1 with the particle count, coating rows and the
pressure-drop series. With --resume the run is made in two pieces, the second by `Allrun --resume`
without --np (the rank count is the first piece's, from run_info.json), and it must end at --steps on
the same ranks."""
import argparse
import json
import os
import shutil
import subprocess
import sys
import tempfile

import numpy as np

from rfbcoating import results

from post import dpmfoam_samples  # this folder's post.py

HERE = os.path.dirname(os.path.abspath(__file__))
WEIGHT_PA = 276.5  # N m g / (W D) of the slice (cases/fb-paper/README.md)


def fail(msg):
    print("FAIL: %s" % msg)
    sys.exit(1)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--steps", type=int, default=30)
    ap.add_argument("--np", type=int, default=1)
    ap.add_argument("--resume", action="store_true",
                    help="run in two pieces: the first half, then Allrun --resume (without --np) to the end")
    ap.add_argument("--keep", action="store_true", help="keep the run folder")
    a = ap.parse_args()
    work = tempfile.mkdtemp(prefix="fb-dpmfoam-smoke-")
    run = os.path.join(work, "run")
    end = a.steps * 1.5e-4
    write = end / 2 if a.resume else end
    if a.resume and a.steps % 2:
        fail("--resume needs an even --steps (the first piece ends on a restart write at half of it)")
    cmd = [os.path.join(HERE, "Allrun"), "--end", "%.6g" % write, "--np", str(a.np), "--run-dir", run,
           "--coat-start", "0", "--sample", "5", "--write", "%.6g" % write]
    pieces = [cmd]
    if a.resume:
        pieces.append([os.path.join(HERE, "Allrun"), "--resume", "--end", "%.6g" % end, "--run-dir", run])
    for piece in pieces:
        print(" ".join(piece), flush=True)
        r = subprocess.run(piece)
        if r.returncode != 0:
            fail("Allrun exited with %d (%s)" % (r.returncode, os.path.join(run, "log.DPMFoam")))
    if a.resume:
        log = open(os.path.join(run, "log.DPMFoam")).read()
        if ("nProcs : %d" % a.np) not in log and a.np > 1:
            fail("the resumed piece did not run on the first piece's %d ranks (%s)" % (a.np, os.path.join(run, "log.DPMFoam")))
        walls = [l.split() for l in open(os.path.join(run, "wall_times.txt"))]
        if len(walls) != 2 or abs(float(walls[1][1]) - end) > 1e-9 or int(walls[1][2]) != a.np:
            fail("wall_times.txt %s: expected two pieces, the second ending at %g s on %d ranks" % (walls, end, a.np))
    res = results.read(os.path.join(run, "results"))
    n = res.manifest["particles"]
    if n != 3529:
        fail("results/manifest.json: %d particles, the settled slice has 3529" % n)
    times = np.unique(res.particles_cm["time"])
    last = res.particles_cm["cm"][res.particles_cm["time"] == times[-1]]
    if len(last) != n:
        fail("particles_cm.csv: %d particles at t = %g s, expected %d" % (len(last), times[-1], n))
    s = json.load(open(os.path.join(run, "summary.json")))
    if s["lost_particles"]:
        fail("%d particles lost (escaped or not matched)" % s["lost_particles"])
    t, frames, _ = dpmfoam_samples(run)
    x, z = frames[-1][:, 0], frames[-1][:, 2]
    if not (np.all(np.abs(x) <= 0.06 - 0.0009) and np.all(z >= 0.0009) and np.all(z < 0.25)):
        fail("a centre outside the box at t = %g s: |x| max %g, z in [%g, %g] m" % (t[-1], np.abs(x).max(), z.min(), z.max()))
    dp = res.pressure_drop["dp"]
    if not np.all(np.isfinite(dp)) or not (0.5 * WEIGHT_PA < dp[-1] < 5 * WEIGHT_PA):
        fail("pressure drop %g Pa at the end, expected within [%g, %g] Pa" % (dp[-1], 0.5 * WEIGHT_PA, 5 * WEIGHT_PA))
    if len(res.coating["time"]) == 0:
        fail("coating.csv has no rows")
    print("PASS: %d steps, %d particles in the box, drop %.1f Pa (%.2f of the weight), %d coating rows, "
          "mean C_m %.0f steps" % (a.steps, n, dp[-1], dp[-1] / WEIGHT_PA, len(res.coating["time"]), np.mean(last)))
    if not a.keep:
        shutil.rmtree(work, ignore_errors=True)
    else:
        print("kept %s" % run)


if __name__ == "__main__":
    main()
