"""Continuing a coupled run from its last complete checkpoint (the drivers' --resume).

cfdDemFoam writes, at every written time T, the gas fields (T/, or processor*/T/ on several
ranks) and the LIGGGHTS restart checkpoints/dem_<T>.restart, then checkpoints/dem_<T>.info and
checkpoints/latest ("time T", "step S", "restart FILE"; openfoam-solver/cfdDemFoam/DemCheckpoints.H).
A run killed after that left outputs written past T; `prepare` takes the run folder back to the
checkpoint, so that the continued run writes every row once:

- time folders after T (in the case and in processor*/) are removed: they may be half written;
- LIGGGHTS dumps: the samples of tracked.txt after step S, and the one-file-per-step dumps
  (particles_<step>.txt/.vtk) after S, are removed, as are the end-of-run files
  (particles_final.txt, bed_final.restart), the summary, the plots and the results folder;
- the logs of the run that stopped are kept as <log>.until-<T> (the continued run writes new ones).

pressureDrop.dat and coating.csv are trimmed by the solver and by fix spray/coating themselves.

    python3 -m rfbcoating.checkpoint prepare RUN_DIR     prints T, S and what it removed
    python3 -m rfbcoating.checkpoint latest RUN_DIR      prints T (exit 1 when there is none)
"""
import glob
import os
import re
import shutil
import sys

LOGS = ("log.cfdDemFoam", "log.liggghts", "screen.liggghts", "log.decomposePar", "log.reconstructPar",
        "log.foamToVTK", "log.writeCellCentres")
END_OF_RUN = ("summary.txt", "summary.json", "results", os.path.join("VTK-particles", "particles_final.txt"),
              os.path.join("postProcessing", "bed_final.restart"), "VTK")


class CheckpointError(Exception):
    """No usable checkpoint; the message names the folder and the file."""


def latest(run_dir):
    """(time name, time, DEM step) of the run's newest complete checkpoint."""
    record = os.path.join(run_dir, "checkpoints", "latest")
    if not os.path.isfile(record):
        raise CheckpointError("%s: no complete checkpoint (%s missing): the run wrote none before it stopped "
                              "(it writes one at every written time), so it cannot be continued; run it again "
                              "without --resume" % (run_dir, record))
    values = {}
    with open(record) as f:
        for line in f:
            parts = line.split(None, 1)
            if len(parts) == 2:
                values[parts[0]] = parts[1].strip()
    try:
        name, step = values["time"], int(values["step"])
        time = float(name)
    except (KeyError, ValueError):
        raise CheckpointError("%s: expected lines 'time T', 'step S', 'restart FILE', got %r" % (record, values)) from None
    restart = os.path.join(run_dir, "checkpoints", "dem_%s.restart" % name)
    if not os.path.isfile(restart):
        raise CheckpointError("%s names the checkpoint at %s s, but %s is missing" % (record, name, restart))
    return name, time, step


def _is_time(name):
    return re.fullmatch(r"[0-9]+(\.[0-9]*)?([eE][-+]?[0-9]+)?", name) is not None


def _time_folders(case):
    return [os.path.join(case, d) for d in os.listdir(case) if _is_time(d) and os.path.isdir(os.path.join(case, d))]


def trim_dump(path, last_step):
    """Keep the snapshots of a multi-snapshot LIGGGHTS text dump up to last_step, and none cut
    short; rewritten whole (path.tmp, renamed). Returns the number of snapshots dropped."""
    if not os.path.isfile(path):
        return 0
    with open(path) as f:
        text = f.read()
    blocks = re.split(r"(?m)^(?=ITEM: TIMESTEP\s*$)", text)
    kept, dropped = [], 0
    for block in blocks:
        if not block:
            continue
        lines = block.splitlines()
        if lines[0].strip() != "ITEM: TIMESTEP" or len(lines) < 2:
            raise CheckpointError("%s: not a LIGGGHTS text dump (a snapshot starts with %r)" % (path, lines[0]))
        complete = block.endswith("\n") and _complete_snapshot(lines)
        if complete and int(lines[1]) <= last_step:
            kept.append(block)
        else:
            dropped += 1
    if dropped:
        with open(path + ".tmp", "w") as f:
            f.write("".join(kept))
        os.replace(path + ".tmp", path)
    return dropped


def _complete_snapshot(lines):
    """A snapshot holds as many atom rows as its ITEM: NUMBER OF ATOMS says."""
    try:
        n = int(lines[lines.index("ITEM: NUMBER OF ATOMS") + 1])
        start = next(i for i, line in enumerate(lines) if line.startswith("ITEM: ATOMS")) + 1
    except (ValueError, StopIteration, IndexError):
        return False
    return len(lines) - start == n


def prepare(run_dir):
    """Take run_dir back to its newest complete checkpoint; returns (time name, step, removed)."""
    name, time, step = latest(run_dir)
    removed = []
    for case in [run_dir] + sorted(glob.glob(os.path.join(run_dir, "processor*"))):
        for folder in _time_folders(case):
            if float(os.path.basename(folder)) > time * (1 + 1e-12):
                shutil.rmtree(folder)
                removed.append(os.path.relpath(folder, run_dir))
    dumps = os.path.join(run_dir, "VTK-particles")
    dropped = trim_dump(os.path.join(dumps, "tracked.txt"), step)
    if dropped:
        removed.append("%d samples of VTK-particles/tracked.txt" % dropped)
    for path in glob.glob(os.path.join(dumps, "particles_*.*")):
        m = re.fullmatch(r"particles_([0-9]+)\.(txt|vtk)", os.path.basename(path))
        if m and int(m.group(1)) > step:
            os.remove(path)
            removed.append(os.path.relpath(path, run_dir))
    for rel in END_OF_RUN + tuple(os.path.basename(p) for p in glob.glob(os.path.join(run_dir, "*.png"))):
        path = os.path.join(run_dir, rel)
        if os.path.isdir(path):
            shutil.rmtree(path)
            removed.append(rel)
        elif os.path.exists(path):
            os.remove(path)
            removed.append(rel)
    for log in LOGS:
        path = os.path.join(run_dir, log)
        if os.path.exists(path):
            os.replace(path, "%s.until-%s" % (path, name))
    return name, step, removed


def main(argv):
    if len(argv) != 3 or argv[1] not in ("prepare", "latest"):
        print(__doc__, file=sys.stderr)
        return 2
    try:
        if argv[1] == "latest":
            print(latest(argv[2])[0])
            return 0
        name, step, removed = prepare(argv[2])
    except CheckpointError as e:
        print("checkpoint: error: %s" % e, file=sys.stderr)
        return 1
    print("checkpoint: continuing %s from t = %s s (DEM step %d); removed what the stopped run wrote after it: %s"
          % (argv[2], name, step, ", ".join(removed) if removed else "nothing"))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
