#!/usr/bin/python3
"""cases/fb-paper/Allrun --seed N: another seed settles another bed (the seed-to-seed spread of
the FB, and the beds the DPMFoam comparison runs from), and a settled bed is reused only for its
own seed. Short settles (--settle 0.002 s, reduced slice) in a temporary folder:
  - the default and --seed 7 start from the same lattice with other velocities;
  - the settle folder records seed=7; a second --seed 7 reuses it ("using the settled bed");
  - --seed 8 into that folder settles afresh (the seed is part of what must match);
  - without --settle-dir the folder is run/settle-reduced-...-S7 (checked by --help's text only:
    the case's run/ is not touched)."""
import os
import subprocess
import sys
import tempfile

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
FB = os.path.join(ROOT, "cases", "fb-paper", "Allrun")


def settle(folder, *extra):
    r = subprocess.run([FB, "--reduced", "--settle", "0.002", "--settle-only", "--settle-dir", folder, *extra],
                       capture_output=True, text=True)
    if r.returncode != 0:
        sys.exit("fb_settle_seed: Allrun %s failed (%d):\n%s%s" % (" ".join(extra), r.returncode, r.stdout, r.stderr))
    return r.stdout


def atoms(folder):
    """id -> (x, y, z, vx, vy, vz) of bed_initial.data"""
    lines = open(os.path.join(folder, "bed_initial.data")).read().split("\n")
    out, section = {}, None
    for line in lines:
        word = line.split("#")[0].strip()
        if word in ("Atoms", "Velocities"):
            section = word
            continue
        f = word.split()
        if section == "Atoms" and len(f) >= 7:
            out.setdefault(int(f[0]), {})["x"] = tuple(map(float, f[-3:]))
        elif section == "Velocities" and len(f) >= 4:
            out.setdefault(int(f[0]), {})["v"] = tuple(map(float, f[1:4]))
    return out


def key(folder, name):
    for line in open(os.path.join(folder, "run_info.txt")):
        if line.startswith(name + "="):
            value = line.strip().split("=", 1)[1]
    return value


def main():
    failures = []
    with tempfile.TemporaryDirectory(prefix="fb-settle-seed-") as tmp:
        default, seeded = os.path.join(tmp, "default"), os.path.join(tmp, "seeded")
        settle(default)
        settle(seeded, "--seed", "7")
        a, b = atoms(default), atoms(seeded)
        if not a or a.keys() != b.keys() or any("v" not in p for p in a.values()):
            failures.append("bed_initial.data: no atoms, or other ids, or no velocities (%d / %d atoms)" % (len(a), len(b)))
        else:
            if any(a[i]["x"] != b[i]["x"] for i in a):
                failures.append("--seed changed the lattice positions: only the velocities may differ")
            same = sum(a[i]["v"] == b[i]["v"] for i in a)
            if same:
                failures.append("--seed 7 left %d of %d initial velocities the default's" % (same, len(a)))
        if key(default, "seed") != "" or key(seeded, "seed") != "7":
            failures.append("run_info.txt seed= is '%s' (default) and '%s' (--seed 7), expected '' and '7'"
                            % (key(default, "seed"), key(seeded, "seed")))
        again = settle(seeded, "--seed", "7")
        if "using the settled bed" not in again:
            failures.append("a second --seed 7 did not reuse its settled bed:\n" + again)
        other = settle(seeded, "--seed", "8")
        if "using the settled bed" in other or key(seeded, "seed") != "8":
            failures.append("--seed 8 reused the bed of seed 7 (run_info seed=%s)" % key(seeded, "seed"))
    usage = subprocess.run([FB, "--help"], capture_output=True, text=True).stdout
    if "-S<seed>" not in usage:
        failures.append("--help does not say that --seed N names the settle folder -S<N>")
    for f in failures:
        print("fb_settle_seed: FAIL: " + f)
    if failures:
        sys.exit(1)
    print("fb_settle_seed: the seeded bed differs only in its velocities, is reused for its seed and remade for another")


if __name__ == "__main__":
    main()
