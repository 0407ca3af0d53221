#!/usr/bin/python3
"""The coupled case drivers (cases/rfb-reduced/Allrun, cases/fb-paper/Allrun) refuse each bad
option value with exit status 2 and an error line "Allrun: error: <message>" naming the option,
before they run or write anything (the run folder given stays absent). A case whose message is
empty or does not name its option is refused: it would pass on any error. Each driver's --help
(cases/rfb-dem/Allrun's too) must exit 0 with its usage, also with RFB_MPIEXEC unset (set -u)."""
import os
import subprocess
import sys
import tempfile

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
RFB = os.path.join(ROOT, "cases", "rfb-reduced", "Allrun")
FB = os.path.join(ROOT, "cases", "fb-paper", "Allrun")
DEM = os.path.join(ROOT, "cases", "rfb-dem", "Allrun")
DPM = os.path.join(ROOT, "cases", "fb-dpmfoam", "Allrun")
CASES = [
    (RFB, ["--swirl", "spin"], "--swirl must be none, vessel or slip, got 'spin'"),
    (RFB, ["--filter-wall", "wall"], "--filter-wall must be lab, lab-mesh or frame, got 'wall'"),
    (RFB, ["--filter-wall", "lab-mesh", "--frame", "lab"], "--filter-wall lab-mesh (the mesh turned against the frame) needs --frame rotating"),
    (RFB, ["--filter-wall", "frame", "--frame", "lab"], "--filter-wall frame (turning with the vessel) needs --frame rotating"),
    (RFB, ["--lab-walls", "surface", "--frame", "lab"], "--lab-walls must be move or primitive, got 'surface'"),
    (RFB, ["--lab-walls", "primitive"], "--lab-walls primitive (the lab frame's turning cylinder) needs --frame lab"),
    (DEM, ["--lab-walls", "spinning"], "--lab-walls expects move, surface or primitive, got 'spinning'"),
    (RFB, ["--held-force", "frozen"], "--held-force must be axial or cartesian, got 'frozen'"),
    (RFB, ["--vessel-wall", "smooth"], "--vessel-wall must be primitive or mesh, got 'smooth'"),
    (RFB, ["--vessel-wall", "mesh", "--frame", "lab"], "--vessel-wall mesh (the STL at rest in the frame) needs --frame rotating"),
    (RFB, ["--umf", "bogus"], "--umf must be ramp, annulus or wenyu, got 'bogus'"),
    (RFB, ["--umf-seeds", "0"], "--umf-seeds expects a positive integer, got '0'"),
    (RFB, ["--coat-start", "-1"], "--coat-start expects a non-negative number, got '-1'"),
    (RFB, ["--cone-height", "0"], "--cone-height must be > 0, got '0'"),
    (RFB, ["--half-angle", "95"], "--half-angle must be in (0, 90), got '95'"),
    (RFB, ["--track-seed", "x"], "--track-seed expects a positive integer, got 'x'"),
    (RFB, ["--fluid-velocity", "nodal"], "--fluid-velocity must be cell or interpolated, got 'nodal'"),
    (RFB, ["--voidage-smoothing", "-1"], "--voidage-smoothing expects a non-negative number, got '-1'"),
    (RFB, ["--dem-dt", "0"], "--dem-dt must be > 0, got '0'"),
    (RFB, ["--kn", "stiff"], "--kn expects a non-negative number, got 'stiff'"),
    (RFB, ["--skin", "0"], "--skin must be > 0, got '0'"),
    (RFB, ["--drag", "Stokes"], "--drag must be ErgunWenYu, DiFelice or Beetstra, got 'Stokes'"),
    (RFB, ["--coating", "paint"], "--coating must be residence, flux or shadow, got 'paint'"),
    (RFB, ["--drag", "DiFelice"], "--drag DiFelice needs --umf annulus or wenyu"),
    (RFB, ["--preset", "turbo"], "--preset must be fast, paper or accurate, got 'turbo'"),
    (FB, ["--preset", "slow"], "--preset must be fast, paper or accurate, got 'slow'"),
    (RFB, ["--guards", "off"], "--guards must be stop or warn, got 'off'"),
    (RFB, ["--radial-cells", "0"], "--radial-cells expects a positive integer, got '0'"),
    (RFB, ["--tangential-cells", "1.5"], "--tangential-cells expects a positive integer, got '1.5'"),
    (RFB, ["--tangential-cells", "31"], "--tangential-cells must be a multiple of 3 (three 120-degree blocks), got '31'"),
    (RFB, ["--grading", "-2"], "--grading expects a non-negative number, got '-2'"),
    (FB, ["--dem-dt", "-1e-5"], "--dem-dt expects a non-negative number, got '-1e-5'"),
    (FB, ["--kn", "0"], "--kn must be > 0, got '0'"),
    (FB, ["--skin", "wide"], "--skin expects a non-negative number, got 'wide'"),
    (FB, ["--guards", "maybe"], "--guards must be stop or warn, got 'maybe'"),
    (FB, ["--seed", "0"], "--seed expects a positive integer, got '0'"),
    (FB, ["--seed", "2", "--restart", "bed.restart"], "--seed settles a new bed; it does not apply to --restart FILE"),
    (FB, ["--voidage-smoothing", "wide"], "--voidage-smoothing expects a non-negative number, got 'wide'"),
    (FB, ["--coat-start", "soon"], "--coat-start expects a non-negative number, got 'soon'"),
    (FB, ["--track-seed", "0"], "--track-seed expects a positive integer, got '0'"),
    # --resume needs the run folder and a complete checkpoint in it (checked before anything runs)
    (RFB, ["--resume"], "--resume: no run folder"),
    (FB, ["--resume"], "--resume: no run folder"),
    # an existing run folder without a checkpoint: named, and left as it was (empty)
    (RFB, ["--resume"], "--resume: ", {}, "no complete checkpoint"),
    (DPM, ["--end", "x"], "option --end: 'x' is not a non-negative number"),
    (DPM, ["--bogus"], "unknown option '--bogus' (see --help)"),
    # the MPI launcher is $RFB_MPIEXEC (cases/common/driver_lib.sh): a missing one is named
    (RFB, ["--np", "2"], "--np 2 needs the MPI launcher '/nonexistent/mpiexec'", {"RFB_MPIEXEC": "/nonexistent/mpiexec"}),
    (FB, ["--np", "2"], "--np 2 needs the MPI launcher '/nonexistent/mpiexec'", {"RFB_MPIEXEC": "/nonexistent/mpiexec"}),
    (DPM, ["--np", "2"], "--np 2 needs the MPI launcher '/nonexistent/mpiexec'", {"RFB_MPIEXEC": "/nonexistent/mpiexec"}),
]


def main():
    failures = []
    bare = {k: v for k, v in os.environ.items() if k not in ("RFB_MPIEXEC", "RFB_BIN")}
    for driver in (RFB, FB, DEM):
        name = f"{os.path.basename(os.path.dirname(driver))} --help"
        r = subprocess.run([driver, "--help"], capture_output=True, text=True, timeout=60, stdin=subprocess.DEVNULL, env=bare)
        if r.returncode != 0 or "Usage:" not in r.stdout:
            failures.append(f"{name}: exit {r.returncode}, stderr {r.stderr.strip()[-300:]!r}; expected 0 and a usage text")
        else:
            print(f"ok: {name}")
    with tempfile.TemporaryDirectory() as work:
        for k, (driver, options, message, *extra) in enumerate(CASES):
            env = extra[0] if extra else {}
            existing = extra[1] if len(extra) > 1 else None  # the run folder exists (empty); the error says this
            name = f"{os.path.basename(os.path.dirname(driver))} {' '.join(options)}"
            if not message.strip() or options[0] not in message:
                failures.append(f"{name}: the expected message {message!r} does not name the option {options[0]}")
                continue
            run_dir = os.path.join(work, f"run{k}")
            if existing:
                os.makedirs(run_dir)
            r = subprocess.run([driver] + options + ["--run-dir", run_dir], capture_output=True, text=True,
                               timeout=120, stdin=subprocess.DEVNULL, env=dict(os.environ, **env))
            errors = [l for l in r.stderr.splitlines() if l.startswith("Allrun: error: ")]
            if r.returncode != 2 or not any(l.startswith("Allrun: error: " + message) and (not existing or existing in l)
                                            for l in errors):
                failures.append(f"{name}: exit {r.returncode}, stderr {r.stderr.strip()[-300:]!r}; expected 2 and "
                                f"{message!r}{' ... ' + repr(existing) if existing else ''}")
            elif os.path.exists(run_dir) and (not existing or os.listdir(run_dir)):
                failures.append(f"{name}: refused, but wrote {run_dir}")
            else:
                print(f"ok: {name}: {message}")
        # an option that does nothing with the others is said, not passed over in silence (the
        # bad --half-angle stops the run before it starts)
        warning = "Allrun: warning: --umf-seeds is for --umf ramp; with --umf annulus it is ignored"
        for umf, warned in (["--umf", "annulus"], True), ([], False):  # the default --umf ramp uses it: no warning
            r = subprocess.run([RFB] + umf + ["--umf-seeds", "2", "--half-angle", "95", "--run-dir", os.path.join(work, "warn")],
                               capture_output=True, text=True, timeout=120, stdin=subprocess.DEVNULL)
            said = any(l.startswith("Allrun: warning: --umf-seeds") for l in r.stderr.splitlines())
            name = f"rfb-reduced {' '.join(umf + ['--umf-seeds', '2'])}"
            if r.returncode != 2 or said != warned or (warned and warning not in r.stderr.splitlines()):
                failures.append(f"{name}: exit {r.returncode}, stderr {r.stderr.strip()[-300:]!r}; expected 2 and "
                                + (repr(warning) if warned else "no warning"))
            else:
                print(f"ok: {name}: " + (warning if warned else "no warning"))
    if failures:
        sys.exit("\n".join(failures))
    print(f"{len(CASES) + 5} passed, 0 failed")


if __name__ == "__main__":
    main()
