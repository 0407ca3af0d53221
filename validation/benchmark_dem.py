#!/usr/bin/python3
"""DEM cost on the paper's spun-up bed (30000 particles, 10 G), measured in one run.

Configurations, each started from the same restart (cases/rfb-dem --full, 2.0 s spin-up):
  lab-stock      /usr/bin/liggghts, lab frame: the 240-gon cylinder mesh turned by
                 fix move/mesh rotate (the equivalent lab set-up), covers with surface_ang_vel,
                 fix gravity; velocities turned into lab velocities (v + w x r)
  lab-surface    the same with surface_ang_vel on the cylinder (cheaper, not equivalent)
  rotating       liggghts-rfb, rotating frame: primitive walls at rest, fix rotating/frame
  rotating+residence, +flux, +shadow   the same plus fix spray/coating with each model
  rotating+residence-noskip, +flux-noskip   the same with `skip no reduce 1`: every particle
                 tested every step, the flux model's area summed over the ranks every step (the
                 fix before issue 10's skip)
  rotating-stockkernel   rotating, with LIGGGHTS' own pair loop (pair_style gran ... kernel stock)
                 instead of liggghts-rfb's paper kernel (the default of pair_style gran in
                 liggghts-rfb, doc/pair_gran_paper.txt); the Pair time of the two is reported
  rotating-stocklists   rotating, with LIGGGHTS' own build of the neighbour lists
                 (pair_style gran ... lists stock) instead of liggghts-rfb's (NeighborRfb,
                 liggghts-plugin/neighbor_rfb.h); the same lists, so the same steps to the bit
  rest-frame     the vessel at rest: fix rotating/frame omega 0 0 0 with its gravity keyword (the
                 fix then hooks only gravity into the step; issue 10 asks to measure that an
                 omega of 0 costs nothing)
  rest-gravity   the same bed and walls with fix gravity instead of fix rotating/frame
The two rest configurations are compared by LIGGGHTS' "Other" time (fixes, integration: the
part a fix can cost), reported for every configuration.
For the spray configurations the fix's own time (its global vector entry 11: the slowest rank's
seconds in the fix) is reported as a share of the loop time of the same run, with the fraction
of steps that were full passes and the particles tested per step (entries 12, 13).
Each runs --steps steps on 1 and 2 ranks; the configurations are interleaved and repeated
(--repeats) so that the machine's drift hits all alike; the median loop time is reported, as
microseconds per particle-step (wall time / (steps x particles)) and as ratios.
Writes a Markdown table to --out (default build/benchmarks/dem_benchmark.md) and prints it.
With --perf CONFIG the script profiles that configuration instead, once per rank count, with
Linux perf (perf record -F 999 over the whole run, all ranks): the share of the samples per
function, grouped (the pair kernel, the tangential-history and normal contact models, walls,
integrators, our fixes, MPI), written to --out (default build/benchmarks/dem_profile.md).
A benchmark, a study: it asserts nothing (exit 0 whatever the timings; non-zero only when a run
fails)."""
import argparse
import os
import re
import shutil
import statistics
import subprocess
import sys
import tempfile

from rfbcoating.runs import build_bin
from rfbcoating.results import save_figure

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), ".."))
COMMON = os.path.join(ROOT, "cases", "common")
CASE = os.path.join(ROOT, "cases", "rfb-dem")
PYTHON = "/usr/bin/python3"

HEADER = """atom_style      granular
atom_modify     map array
newton          off
communicate     single vel yes
units           si
processors      * 1 *
read_restart    {restart}
neigh_modify    delay 0
include         {common}/paper_dem.in
include         {common}/contact_law.in
variable omega  equal sqrt(10*${{g0}}/${{R}})
variable periodic equal 0
variable depth  equal ${{depth0}}
variable yBack  equal -0.5*${{depth}}
variable yFront equal  0.5*${{depth}}
variable caseDir string {case}
variable meshDir string {meshes}
"""

TO_LAB = """# rotating-frame velocities -> lab velocities: v + w x r, w = (0, omega, 0)
variable vxLab atom vx+v_omega*z
variable vzLab atom vz-v_omega*x
velocity        all set v_vxLab NULL v_vzLab
"""

SPRAY = {
    "residence": "model residence",
    "flux": "model flux 1e-4",
    "shadow": "model shadow 1e-4 2000",
}


def script(config, restart, meshes):
    text = HEADER.format(restart=restart, common=COMMON, case=CASE, meshes=meshes)
    if config.startswith("rest"):
        frame = open(os.path.join(CASE, "DEM", "frame_rotating.in")).read()
        if config == "rest-gravity":
            frame = re.sub(r"^fix frame .*$", "fix gravi all gravity ${g0} vector 0 0 -1", frame, flags=re.M)
        text += "variable omega equal 0\n" + frame
    elif config.startswith("lab"):
        text += TO_LAB
        text += f"variable labWalls string {'surface' if config == 'lab-surface' else 'move'}\n"
        text += f"include {CASE}/DEM/frame_lab.in\n"
    else:
        text += f"include {CASE}/DEM/frame_rotating.in\n"
        if config in ("rotating-stockkernel", "rotating-stocklists"):
            keyword = "kernel" if config == "rotating-stockkernel" else "lists"
            text += (f"pair_style gran model hooke/stiffness tangential history absolute_damping on {keyword} stock\n"
                     "pair_coeff * *\n")
        model = config.split("+")[1] if "+" in config else None
        if model:
            noskip = model.endswith("-noskip")
            model = model.replace("-noskip", "")
            text += ("fix spray all spray/coating cone apex 0 0 0 axis 0 0 1 height 0.048 halfangle 30 "
                     f"frame frame {SPRAY[model]}{' skip no reduce 1' if noskip else ''}\n")
            text += "thermo_style custom step atoms f_spray[11] f_spray[12] f_spray[13]\n"
    text += "thermo 1000\nrun {steps}\n"
    return text


def measure(binary, text, steps, np, work, perf_data=None):
    path = os.path.join(work, "in.bench")
    with open(path, "w") as f:
        f.write(text.replace("{steps}", str(steps)))
    cmd = [binary, "-in", path, "-log", os.path.join(work, "log"), "-screen", os.path.join(work, "screen")]
    if np > 1:
        cmd = ["mpirun", "--allow-run-as-root", "-np", str(np)] + (["--oversubscribe"] if np > 2 else []) + cmd
    if perf_data:
        cmd = ["perf", "record", "-F", "999", "-q", "-o", perf_data, "--"] + cmd
    result = subprocess.run(cmd, cwd=work, capture_output=True, text=True, errors="replace", timeout=3600)
    log = open(os.path.join(work, "log"), errors="replace").read()
    if result.returncode != 0:
        sys.exit(f"{' '.join(cmd)} failed:\n{log[-2000:]}{result.stderr[-1000:]}")
    m = re.findall(r"Loop time of (\S+) on (\d+) procs for (\d+) steps with (\d+) atoms", log)
    if not m:
        sys.exit(f"no loop time in the log of {binary}")
    seconds, _, nsteps, atoms = m[-1]
    builds = re.findall(r"Neighbor list builds = (\d+)", log)
    # the fix's cost: the last thermo row before the loop time (step atoms seconds full tested)
    fix = None
    rows = re.findall(r"^\s*(\d+)\s+(\d+)\s+(\S+)\s+(\S+)\s+(\S+)\s*$", log.split("Loop time")[-2], re.M)
    if "f_spray[11]" in text and rows:
        fix = tuple(float(v) for v in rows[-1][2:])
    other = re.findall(r"Other time \(%\) = (\S+)", log)
    pair = re.findall(r"Pair  time \(%\) = (\S+)", log)
    return (float(seconds), int(nsteps), int(atoms), int(builds[-1]) if builds else -1, fix, float(other[-1]),
            float(pair[-1]))


# perf symbols -> groups of the profile (first match wins)
GROUPS = [("pair kernel (stock Granular<...>::compute_force, the neighbour loop)", r"PairStyles::Granular<.*compute_force"),
          ("tangential model with history (TangentialModel<2>)", r"TangentialModel<"),
          ("normal model hooke/stiffness (NormalModel<1>)", r"NormalModel<"),
          ("walls (fix wall/gran, primitive)", r"Walls::Granular|FixWallGran"),
          ("integrator (fix nve/sphere)", r"FixNVESphere"),
          ("fix rotating/frame (ours)", r"FixRotatingFrame|rfb::FreeFlight|rfb::RotatingFrame"),
          ("neighbour lists", r"Neighbor::|NeighborRfb::|NPair|granular_bin"),
          ("MPI (Open MPI)", r"^(opal_|ompi_|mca_|PMPI)|libopen-pal|libmpi|mca_btl|mca_coll|mca_pml"),
          ("unresolved addresses in libliggghts", r"^0x"),
          ("kernel", r"\[kernel"),
          ("other", r".")]


def perf_table(data):
    """{symbol: percent} of a perf.data (perf report --no-children, dso and symbol). Unresolved
    addresses are summed per library, Open MPI's and the kernel's symbols keep a prefix that the
    groups match."""
    r = subprocess.run(["perf", "report", "-i", data, "--no-children", "--sort", "dso,symbol", "--stdio"],
                       capture_output=True, text=True, errors="replace")
    rows = {}
    for line in r.stdout.splitlines():
        m = re.match(r"^\s+([\d.]+)%\s+(\S+)\s+\[[.k]\]\s+(.*)$", line)
        if not m:
            continue
        share, dso = float(m.group(1)), m.group(2)
        # perf pads the symbol column and may add columns after it ("-  -"): the symbol ends at
        # the first run of two spaces
        symbol = re.split(r"\s{2,}", m.group(3).strip())[0]
        if symbol.startswith("0x"):
            key = "0x (" + dso + ")"
        elif dso.startswith(("libmpi", "mca_", "libopen")):
            key = "mca_ " + dso
        elif "kernel" in dso:
            key = "[kernel] " + symbol
        else:
            key = symbol
        rows[key] = rows.get(key, 0.0) + share
    return rows


def profile(a, config, ranks, ours):
    lines = [f"DEM profile of `{config}` on the spun-up bed, {a.steps} steps, Linux perf (perf record -F 999, "
             "perf report --no-children): share of all samples", ""]
    with tempfile.TemporaryDirectory() as work:
        meshes = os.path.join(work, "meshes")
        subprocess.run([PYTHON, os.path.join(CASE, "make_meshes.py"), "--dir", meshes, "--depth", "0.051"],
                       check=True, capture_output=True)
        for n in ranks:
            data = os.path.join(work, f"perf{n}.data")
            binary = "/usr/bin/liggghts" if config.startswith("lab") else ours
            seconds, steps, atoms, builds, _, _, _ = measure(binary, script(config, a.restart, meshes), a.steps, n, work, data)
            rows = perf_table(data)
            groups = {g: 0.0 for g, _ in GROUPS}
            for symbol, share in rows.items():
                for g, pattern in GROUPS:
                    if re.search(pattern, symbol):
                        groups[g] += share
                        break
            lines += [f"### {n} rank(s): loop {seconds:.2f} s under perf, {1e6 * seconds * n / (steps * atoms):.3f} us per "
                      "particle-step x ranks", "", "| group | % of samples |", "|---|---|"]
            lines += [f"| {g} | {v:.1f} |" for g, v in groups.items() if v >= 0.05]
            lines += ["", "| function (top 12) | % |", "|---|---|"]
            top = sorted(rows.items(), key=lambda kv: -kv[1])[:12]
            lines += [f"| `{k.strip()[:110]}` | {v:.2f} |" for k, v in top] + [""]
            print(f"profiled {config} on {n} rank(s)", flush=True)
    return lines


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--restart", default=os.path.join(CASE, "run", "full-rotating", "bed_spunup.restart"))
    p.add_argument("--steps", type=int, default=2000)
    p.add_argument("--repeats", type=int, default=2)
    p.add_argument("--np", default="1,2")
    p.add_argument("--configs", default="lab-stock,lab-surface,rotating,rotating+residence,rotating+flux,rotating+shadow,"
                                        "rotating+residence-noskip,rotating+flux-noskip,rest-frame,rest-gravity,rotating-stockkernel,"
                                        "rotating-stocklists")
    p.add_argument("--out", default=None, help="default build/benchmarks/dem_benchmark.md (dem_profile.md with --perf)")
    p.add_argument("--perf", metavar="CONFIG", help="profile this configuration with Linux perf instead")
    a = p.parse_args()
    if a.out is None:
        a.out = os.path.join(ROOT, "build", "benchmarks", "dem_profile.md" if a.perf else "dem_benchmark.md")
    a.restart = os.path.abspath(a.restart)  # LIGGGHTS runs in a temporary folder
    if not os.path.isfile(a.restart):
        sys.exit(f"{a.restart} not found: run cases/rfb-dem/Allrun --full --coat 0 first")
    ours = os.path.join(build_bin(), "liggghts-rfb")
    configs = a.configs.split(",")
    ranks = [int(n) for n in a.np.split(",")]
    if a.perf:
        if not shutil.which("perf"):
            sys.exit("benchmark_dem.py --perf: no 'perf' on PATH (Debian: apt install linux-perf)")
        lines = profile(a, a.perf, ranks, ours)
        os.makedirs(os.path.dirname(os.path.abspath(a.out)), exist_ok=True)
        open(a.out, "w").write("\n".join(lines) + "\n")
        print("\n".join(lines))
        return
    times = {(c, n): [] for c in configs for n in ranks}
    shares = {(c, n): [] for c in configs for n in ranks}
    others = {(c, n): [] for c in configs for n in ranks}
    pairs = {(c, n): [] for c in configs for n in ranks}
    info = {}
    with tempfile.TemporaryDirectory() as work:
        meshes = os.path.join(work, "meshes")
        subprocess.run([PYTHON, os.path.join(CASE, "make_meshes.py"), "--dir", meshes, "--depth", "0.051"],
                       check=True, capture_output=True)
        for repeat in range(a.repeats):
            for n in ranks:
                for c in configs:
                    binary = "/usr/bin/liggghts" if c.startswith("lab") else ours
                    seconds, steps, atoms, builds, fix, other, pair = measure(binary, script(c, a.restart, meshes),
                                                                                a.steps, n, work)
                    times[(c, n)].append(seconds)
                    others[(c, n)].append(other)
                    pairs[(c, n)].append(pair)
                    info[(c, n)] = (steps, atoms, builds, fix)
                    if fix:
                        shares[(c, n)].append(100 * fix[0] / seconds)
                    own = (f", fix {fix[0]:.3f} s ({100 * fix[0] / seconds:.1f} % of the loop), full passes "
                           f"{100 * fix[1]:.1f} %, {fix[2]:.0f} tested per step" if fix else "")
                    print(f"repeat {repeat + 1}: {c:26s} np {n}: {seconds:8.2f} s, {builds} neighbour builds{own}",
                          flush=True)
    lines = [f"DEM cost on the spun-up bed ({info[(configs[0], ranks[0])][1]} particles, 10 G), "
             f"{a.steps} steps, median of {a.repeats}; us per particle-step = wall / (steps x particles)", "",
             "| configuration | ranks | wall s | us/particle-step | vs lab-stock | vs rotating | neighbour builds "
             "| Pair s (median) | Other s (median) | fix spray/coating, % of the loop (median) | full passes | tested per step |",
             "|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for n in ranks:
        base_lab = statistics.median(times[("lab-stock", n)]) if ("lab-stock", n) in times else None
        base_rot = statistics.median(times[("rotating", n)]) if ("rotating", n) in times else None
        for c in configs:
            t = statistics.median(times[(c, n)])
            steps, atoms, builds, fix = info[(c, n)]
            us = 1e6 * t / (steps * atoms)
            vs_lab = f"{base_lab / t:.2f}x faster" if base_lab and c != "lab-stock" else "-"
            vs_rot = f"{100 * (t / base_rot - 1):+.1f} %" if base_rot and c.startswith("rotating+") else "-"
            own = (f"{statistics.median(shares[(c, n)]):.2f} | {100 * fix[1]:.1f} % | {fix[2]:.0f}" if fix
                   else "- | - | -")
            lines.append(f"| {c} | {n} | {t:.2f} | {us:.3f} | {vs_lab} | {vs_rot} | {builds} | "
                         f"{statistics.median(pairs[(c, n)]):.3f} | {statistics.median(others[(c, n)]):.3f} | {own} |")
    os.makedirs(os.path.dirname(os.path.abspath(a.out)), exist_ok=True)
    open(a.out, "w").write("\n".join(lines) + "\n")
    print("\n".join(lines))
    plot_shares(shares, configs, ranks, os.path.splitext(a.out)[0] + "_spray.png")


def plot_shares(shares, configs, ranks, path):
    """Bars: the fix spray/coating's share of the loop per configuration and rank count."""
    spray = [c for c in configs if "+" in c and shares[(c, ranks[0])]]
    if not spray:
        return
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(7, 3.6))
    width = 0.8 / len(ranks)
    for k, n in enumerate(ranks):
        values = [statistics.median(shares[(c, n)]) for c in spray]
        ax.bar([i + k * width for i in range(len(spray))], values, width, label=f"{n} rank(s)")
    ax.axhline(5.0, color="k", ls="--", lw=0.8, label="issue 10 target (5 %)")
    ax.set_xticks([i + 0.4 - width / 2 for i in range(len(spray))])
    ax.set_xticklabels([c.replace("rotating+", "") for c in spray], rotation=20, fontsize=8)
    ax.set_ylabel("fix spray/coating, % of the DEM loop")
    ax.legend(fontsize=8)
    fig.tight_layout()
    save_figure(fig, path, dpi=120)
    print(f"wrote {path}")


if __name__ == "__main__":
    main()
