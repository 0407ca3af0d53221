#!/usr/bin/python3
"""A coupled run killed with SIGKILL in the middle and continued from its last checkpoint must
give the outputs of a run that was never interrupted: every row once (no gap, no duplicate),
the same sample times, and the same final state.

  --mode solver   cfdDemFoam on tests/cases/single_particle (three particles settling in
                  viscous gas, 0.3 s, fields written every 0.02 s; no contacts): the run is
                  killed once its checkpoint at >= --kill-after s exists, taken back to it by
                  rfbcoating.checkpoint (the drivers' --resume), continued with startTime at the
                  checkpoint and compared with an uninterrupted run BIT FOR BIT: the final
                  fields, pressureDrop.dat line by line, the final particle dump and the forces
                  LIGGGHTS holds at the end (the restart keeps positions, velocities and the
                  forces of fix cfd/force exactly); then continued once more from its checkpoint
                  at the end time, which runs no step and must write the same final dump (with
                  a fix spray/coating's array beside it, and no "run 0" before the dump).
  --mode driver   cases/rfb-reduced/Allrun (a 0.1 s spin-up, then --end s with the spray open from
                  0.1 s), killed after its checkpoint at >= --kill-after s and continued with
                  --resume (and a --resume with another --half-angle must be refused, exit 2,
                  naming couplingProperties): the results folder (rfb-results/1) must hold the same times as the
                  uninterrupted run's in coating.csv, pressure_drop.csv and particles_cm.csv, each
                  once, and the same rows up to the checkpoint; after it, the bed (thousands of
                  contacts) is chaotic and LIGGGHTS sums the contact forces in another order after
                  a restart (its neighbour lists are rebuilt at the restart step), so the final
                  statistics are compared within --tolerance (relative) and the differences printed.

  coupled_resume.py --mode solver --solver BIN/cfdDemFoam [--np 1|2] [--kill-after 0.1] [--keep DIR]
  coupled_resume.py --mode driver [--end 0.3] [--kill-after 0.15] [--tolerance 0.05] [--keep DIR]
"""
import argparse
import csv
import os
import shutil
import signal
import subprocess
import sys
import time

from rfbcoating import checkpoint, mpi
from rfbcoating.testing import replace_in, run_logged as run, work_folder

ROOT = os.path.abspath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))
COMMON = os.path.join(ROOT, "cases", "common")


def rows_past(case, t):
    """Rows of the case's pressureDrop.dat after time t (the solver writes one per step)."""
    try:
        with open(os.path.join(case, "postProcessing", "pressureDrop.dat")) as f:
            return [l for l in f if l.endswith("\n") and not l.startswith("#") and float(l.split()[0]) > t + 1e-9]
    except OSError:
        return []


def start_and_kill(command, case, kill_after, env=None, log=None):
    """Start command in its own process group; once case's checkpoints/latest names a time
    >= kill_after and the run has written pressure-drop rows past it, SIGKILL it and every
    process of the case. Fails when the run ends first."""
    out = open(log, "w") if log else subprocess.DEVNULL
    process = subprocess.Popen(command, stdout=out, stderr=subprocess.STDOUT, env=env, start_new_session=True)
    deadline = time.time() + 1500
    while time.time() < deadline:
        if process.poll() is not None:
            sys.exit(f"the run to be killed ended by itself (exit {process.returncode}) before it got past a "
                     f"checkpoint at >= {kill_after} s: see {log}")
        try:
            t = checkpoint.latest(case)[1]
            if t >= kill_after - 1e-9 and len(rows_past(case, t)) >= 3:
                break
        except checkpoint.CheckpointError:
            pass
        time.sleep(0.005)
    else:
        sys.exit("no checkpoint within 1500 s")
    os.killpg(process.pid, signal.SIGKILL)
    # MPI ranks live in their launcher's daemon's session, not in its process group: every
    # process of this case goes too (a job killed as a whole, as a scheduler or a power cut does)
    subprocess.run(["pkill", "-KILL", "-f", "--", "-case " + case], check=False)
    process.wait()
    while subprocess.run(["pgrep", "-f", "--", "-case " + case], capture_output=True).returncode == 0:
        time.sleep(0.05)
    name, t, step = checkpoint.latest(case)
    print(f"killed the run with SIGKILL after its checkpoint at t = {name} s (DEM step {step}), "
          f"{len(rows_past(case, t))} pressure-drop rows past it")
    return t


def solver_case(case, end, write):
    shutil.copytree(os.path.join(ROOT, "tests", "cases", "single_particle"), case)
    replace_in(os.path.join(case, "constant", "transportProperties"), "nu  1.4938e-05;", f"nu  {3.8e-3 / 1.205!r};")
    replace_in(os.path.join(case, "system", "controlDict"), "endTime         0.1;", f"endTime         {end};")
    replace_in(os.path.join(case, "system", "controlDict"), "writeInterval   0.1;", f"writeInterval   {write};")
    particles = [(0.0025, 0.0025, 0.15, 0.0005), (0.0075, 0.005, 0.14, 0.0007), (0.005, 0.0075, 0.16, 0.0004)]
    creation = []
    for i, (x, y, z, d) in enumerate(particles, 1):
        creation += [f"create_atoms 1 single {x!r} {y!r} {z!r} units box", f"set atom {i} diameter {d!r} density 1373.0"]
    lines = ["# written by tests/tools/coupled_resume.py", f"include {COMMON}/paper_dem.in", f"include {COMMON}/contact_law.in",
             'if "${resumed} == 0" then ' + " ".join(f'"{c}"' for c in creation),
             "fix grav all gravity 9.81 vector 0 0 -1", "fix integr all nve/sphere"]
    open(os.path.join(case, "DEM", "particles.in"), "w").write("\n".join(lines) + "\n")


def solver_mode(a):
    env = dict(os.environ, WM_PROJECT_DIR=a.project_dir)
    end, write = 0.3, 0.02
    with work_folder(a.keep, "coupled-resume-") as work:
        cases = {}
        for name in ("whole", "killed"):
            case = cases[name] = os.path.join(work, name)
            shutil.rmtree(case, ignore_errors=True)
            solver_case(case, end, write)
            run([a.blockmesh, "-case", case], env, os.path.join(case, "log.blockMesh"))
            if a.np > 1:
                with open(os.path.join(case, "system", "decomposeParDict"), "w") as f:
                    f.write("FoamFile { version 2.0; format ascii; class dictionary; object decomposeParDict; }\n"
                            f"numberOfSubdomains {a.np};\nmethod simple;\ncoeffs {{ n (1 1 {a.np}); }}\n")
                run(["/usr/bin/decomposePar", "-case", case], env, os.path.join(case, "log.decomposePar"))

        def command(case):
            solver = [os.path.abspath(a.solver), "-case", case]
            return mpi.command(solver + ["-parallel"], a.np) if a.np > 1 else solver

        run(command(cases["whole"]), env, os.path.join(cases["whole"], "log.cfdDemFoam"), timeout=600)
        killed = cases["killed"]
        t = start_and_kill(command(killed), killed, a.kill_after, env, os.path.join(killed, "log.killed"))
        name, step, removed = checkpoint.prepare(killed)
        print(f"prepared the continuation from t = {name} s: removed {', '.join(removed) or 'nothing'}")
        replace_in(os.path.join(killed, "system", "controlDict"), "startTime       0;", f"startTime       {name};")
        log = run(command(killed), env, os.path.join(killed, "log.cfdDemFoam"), timeout=600)
        first = next((float(l.split()[3]) for l in log.splitlines() if l.startswith("progress: t = ")), None)
        if first is None or first <= t:
            sys.exit(f"the continued run did not start from the checkpoint at {name} s (first progress line at {first})")
        if a.np > 1:
            for case in cases.values():
                run(["/usr/bin/reconstructPar", "-case", case, "-latestTime"], env, os.path.join(case, "log.reconstructPar"))
        mpi.assert_ranks(log, a.np, os.path.join(killed, "log.cfdDemFoam"))

        failures = []
        last = f"{end:g}"
        for field in ("U", "p", "voidage", "Ksl", "Us", "phi"):
            same = [open(os.path.join(cases[n], last, field)).read() for n in ("whole", "killed")]
            if same[0] != same[1]:
                failures.append(f"field {field} at t = {last} s differs from the uninterrupted run's")
        # pressureDrop.dat: the drops bit for bit; the times to 1e-12 (the uninterrupted run's clock
        # is a sum of time steps, 0.10100000000000008; the continued one starts from the folder
        # name 0.1, 0.10100000000000001)
        rows = [[l.split() for l in open(os.path.join(cases[n], "postProcessing", "pressureDrop.dat"))
                 if not l.startswith("#")] for n in ("whole", "killed")]
        times = [r[0] for r in rows[1]]
        if len(times) != len(set(times)):
            failures.append("pressureDrop.dat of the continued run holds a time twice")
        if len(rows[0]) != len(rows[1]):
            failures.append(f"pressureDrop.dat: {len(rows[1])} rows against the uninterrupted run's {len(rows[0])}")
        for w, k in zip(*rows):
            if abs(float(w[0]) - float(k[0])) > 1e-12 * float(w[0]) or w[1:] != k[1:]:
                failures.append(f"pressureDrop.dat: row {k} against the uninterrupted run's {w}")
                break
        dumps = [open(os.path.join(cases[n], "particles_final.txt")).read() for n in ("whole", "killed")]
        if dumps[0] != dumps[1]:
            failures.append("the final particle dump differs from the uninterrupted run's")
        forces = []
        for n in ("whole", "killed"):
            thermo = open(os.path.join(cases[n], "log.liggghts"), errors="replace").read().splitlines()
            header = max(i for i, l in enumerate(thermo) if l.split()[:2] == ["Step", "Time"])
            values = thermo[header + 1].split()
            # not the Time column: LIGGGHTS 3.8 keeps no simulation time in restart files (its
            # time restarts at 0; fix spray/coating keeps its own clock, the gas has OpenFOAM's)
            forces.append(values[:1] + values[2:])
        if forces[0] != forces[1]:
            failures.append(f"the final thermo line (step, forces LIGGGHTS holds) differs: {forces[0]} against {forces[1]}")
        print(f"solver, np {a.np}: killed after t = {name} s, continued to {last} s; fields, "
              f"{len(rows[1])} pressure-drop rows, final dump and forces compared bit for bit")
        # continued once more, from its checkpoint at the end time: no step runs, and the end-of-run
        # dump is written from the restart alone: the same particles, and the per-particle arrays
        # of our fixes readable without a run (the RFB cases' final dump of f_spray crashed in
        # LIGGGHTS' DumpCustom::pack_fix there, 2026-12-20): the case's "run 0" goes, and a spray
        # fix (fresh: C_m 0, last exit -1) is dumped beside the forces
        end_name, _, _ = checkpoint.prepare(killed)
        replace_in(os.path.join(killed, "system", "controlDict"), f"startTime       {name};", f"startTime       {end_name};")
        properties = os.path.join(killed, "constant", "couplingProperties")
        replace_in(properties, '"run 0"', "")
        replace_in(properties, 'f_gas[3] modify format \\"%d', 'f_gas[3] f_spray[1] f_spray[4] modify format \\"%d %.17g %.17g')
        with open(os.path.join(killed, "DEM", "particles.in"), "a") as f:
            f.write("fix spray all spray/coating cone apex 0.005 0.005 0.3 axis 0 0 -1 height 0.2 halfangle 30\n")
        run(command(killed), env, os.path.join(killed, "log.at-end"), timeout=600)

        def particle_rows(text):  # the rows after ITEM: ATOMS, by id
            lines = text.splitlines()
            start = next(i for i, l in enumerate(lines) if l.startswith("ITEM: ATOMS")) + 1
            return sorted((l.split() for l in lines[start:] if l.strip()), key=lambda r: int(r[0]))

        whole_rows = particle_rows(dumps[0])
        at_end = particle_rows(open(os.path.join(killed, "particles_final.txt")).read())
        if [r[:-2] for r in at_end] != whole_rows or any(r[-2:] != ["0", "-1"] for r in at_end):
            failures.append(f"continued from its checkpoint at the end ({end_name} s): the final dump differs "
                            f"from the uninterrupted run's, or the spray fix's columns are not 0 -1")
        print(f"continued from the checkpoint at the end time ({end_name} s): no step; the final dump, with "
              f"fix spray/coating's array, written from the restart")
    if failures:
        sys.exit("FAILED:\n  " + "\n  ".join(failures))
    print("OK")


def read_csv(path):
    with open(path) as f:
        return list(csv.DictReader(f))


def driver_mode(a):
    allrun = os.path.join(ROOT, "cases", "rfb-reduced", "Allrun")
    with work_folder(a.keep, "coupled-resume-driver-") as work:
        dem = os.path.join(work, "dem")
        if not os.path.exists(os.path.join(dem, "bed_spunup.restart")):
            run([os.path.join(ROOT, "cases", "rfb-dem", "Allrun"), "--spinup", "0.1", "--coat", "0", "--run-dir", dem],
                None, os.path.join(work, "log.dem"))
        options = ["--restart", os.path.join(dem, "bed_spunup.restart"), "--umf", "annulus", "--end", repr(a.end),
                   "--coat-start", "0.1"]
        whole, killed = os.path.join(work, "whole"), os.path.join(work, "killed")
        started = time.time()
        run([allrun] + options + ["--run-dir", whole], None, os.path.join(work, "log.whole"), timeout=1500)
        wall_whole = time.time() - started
        # a continuation with other physics is refused, naming the file that differs
        r = subprocess.run([allrun] + options + ["--half-angle", "20", "--run-dir", whole, "--resume"],
                           capture_output=True, text=True, timeout=600)
        if r.returncode != 2 or "was started with other options" not in r.stderr or "couplingProperties" not in r.stderr:
            sys.exit(f"--resume with another --half-angle: exit {r.returncode}, expected 2 and a refusal naming "
                     f"couplingProperties; stderr: {r.stderr[-500:]}")
        print("refused: " + next(l for l in r.stderr.splitlines() if "other options" in l)[:200])
        shutil.rmtree(killed, ignore_errors=True)
        started = time.time()
        t = start_and_kill([allrun] + options + ["--run-dir", killed], killed, a.kill_after, log=os.path.join(work, "log.killed"))
        out = run([allrun] + options + ["--run-dir", killed, "--resume"], None, os.path.join(work, "log.resumed"), timeout=1500)
        wall_pieces = time.time() - started
        print("\n".join(l for l in out.splitlines() if l.startswith("Allrun: continuing") or "checkpoint" in l))
        name = f"{t:g}"

        failures = []
        results = {n: os.path.join(d, "results") for n, d in (("whole", whole), ("killed", killed))}
        for table, key in (("coating.csv", "time"), ("pressure_drop.csv", "time"), ("particles_cm.csv", ("time", "id"))):
            rows = {n: read_csv(os.path.join(results[n], table)) for n in results}
            keys = {n: [tuple(r[k] for k in key) if isinstance(key, tuple) else r[key] for r in rows[n]] for n in rows}
            if len(keys["killed"]) != len(set(keys["killed"])):
                failures.append(f"{table}: a row appears twice in the continued run")
            if keys["killed"] != keys["whole"]:
                missing = sorted(set(keys["whole"]) - set(keys["killed"]))[:3]
                extra = sorted(set(keys["killed"]) - set(keys["whole"]))[:3]
                failures.append(f"{table}: other rows than the uninterrupted run's ({len(keys['killed'])} against "
                                f"{len(keys['whole'])}; missing {missing}, extra {extra})")
            before = [r for r in rows["killed"] if float(r["time"]) <= t + 1e-9]
            if before != rows["whole"][:len(before)]:
                failures.append(f"{table}: the rows before the checkpoint at {name} s are not the uninterrupted run's")
            print(f"{table}: {len(rows['killed'])} rows, {len(before)} before the checkpoint")
        coating = {n: read_csv(os.path.join(results[n], "coating.csv"))[-1] for n in results}
        drop = {n: read_csv(os.path.join(results[n], "pressure_drop.csv")) for n in results}
        stats = {}
        for n in results:
            tail = [float(r["dp"]) for r in drop[n] if float(r["time"]) > t]
            stats[n] = {"cv": float(coating[n]["cv"]), "mean_cm": float(coating[n]["mean_cm"]),
                        "dp_after_checkpoint": sum(tail) / len(tail)}
        for k in stats["whole"]:
            w, c = stats["whole"][k], stats["killed"][k]
            rel = abs(c - w) / max(abs(w), 1e-300)
            print(f"final {k}: uninterrupted {w:.9g}, killed and continued {c:.9g} (relative difference {rel:.2e})")
            if rel > a.tolerance:
                failures.append(f"final {k} differs by {rel:.3g} (> {a.tolerance})")
        print(f"wall: uninterrupted {wall_whole:.0f} s, killed + continued {wall_pieces:.0f} s")
    if failures:
        sys.exit("FAILED:\n  " + "\n  ".join(failures))
    print("OK")


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--mode", choices=("solver", "driver"), required=True)
    p.add_argument("--solver", help="cfdDemFoam (mode solver)")
    p.add_argument("--blockmesh", default="/usr/bin/blockMesh")
    p.add_argument("--project-dir", default="/usr/share/openfoam")
    p.add_argument("--np", type=int, choices=(1, 2), default=1)
    p.add_argument("--end", type=float, default=0.3, help="mode driver: simulated time, s")
    p.add_argument("--kill-after", type=float, help="kill once a checkpoint at >= this time exists (default: solver 0.1, driver 0.15)")
    p.add_argument("--tolerance", type=float, default=0.05, help="mode driver: relative difference of the final statistics")
    p.add_argument("--keep", help="run in this folder and keep it")
    a = p.parse_args()
    if a.kill_after is None:
        a.kill_after = 0.1 if a.mode == "solver" else 0.15

    if a.mode == "solver":
        if not a.solver:
            p.error("--mode solver needs --solver")
        solver_mode(a)
    else:
        driver_mode(a)


if __name__ == "__main__":
    main()
