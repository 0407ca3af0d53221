"""The pressure drop a fluidized RFB bed needs, from its particles as they turn.

In a fluidized bed the gas carries the particles: per unit volume the radial pressure gradient
equals the particles' radial load, dP/dr = n m Omega^2 r, where Omega is the particle's own
rate about the axis (its centripetal acceleration is Omega^2 r, not the vessel's omega^2 r,
when the bed turns faster or slower than the vessel). Integrated over an annulus of depth L,
each particle adds m Omega_j^2 r_j / (2 pi r_j L):

    dP_full = sum_j m_j Omega_j^2 / (2 pi L)

With Omega_j = omega this is the bed's weight in the centrifugal field, (1 - eps) rho_p omega^2
(R^2 - r_i^2) / 2 for a uniform bed. The reduced slice's bed turns faster than the vessel (its
gas enters with the slip wall's swirl and keeps its angular momentum as it moves inward: it
runs ahead of the frame and drags the bed along); 0.2-0.3 m/s ahead on average raises the
load by 20-35 % (docs/verification-coupling.md).

Used by cases/common/plot_coupled.py (summary.txt), validation/paper/paper_runs.py (the figures'
operating point) and tests/tools/coupled_smoke.py (the RFB physics test). The axis is +y (the
cases' meshes)."""
import math
import os
import re


def turning_bed(rows, frame_omega, vessel_omega, depth, rho_p, filter_radius):
    """rows: particles (dicts with x, z, vx, vz, radius) of one dump; frame_omega: rate of the
    frame the velocities are given in (vessel_omega in the rotating frame, 0 in the lab);
    vessel_omega: the vessel's rate (rad/s); depth: L (m); rho_p: particle density.
    Returns dict(full=dP_full (Pa), at_vessel_rate=the same with Omega = omega (Pa),
    slip=mean v_theta relative to the vessel (m/s), near_filter=share of the particles within
    5 mm of the filter)."""
    if not rows:
        raise ValueError("no particles")
    full = at_vessel = slip = 0.0
    near = 0
    for q in rows:
        r = math.hypot(q["x"], q["z"])
        mass = rho_p * 4.0 / 3.0 * math.pi * q["radius"] ** 3
        # e_theta = y x r / r = (z, 0, -x) / r: the sense of a positive rate about +y
        v_theta = (q["vx"] * q["z"] - q["vz"] * q["x"]) / r
        rate = frame_omega + v_theta / r
        full += mass * rate ** 2
        at_vessel += mass * vessel_omega ** 2
        slip += (rate - vessel_omega) * r
        near += r < filter_radius + 0.005
    scale = 1.0 / (2.0 * math.pi * depth)
    return {"full": full * scale, "at_vessel_rate": at_vessel * scale, "slip": slip / len(rows),
            "near_filter": near / len(rows)}


def frame_rate(run):
    """The frame's rate about the axis (0: lab frame), from RUN/constant/couplingProperties' frame
    entry."""
    m = re.search(r"^frame\s*\{\s*omega\s*\(\s*\S+\s+(\S+)\s+\S+\s*\)",
                  open(os.path.join(run, "constant", "couplingProperties")).read(), re.M)
    return float(m.group(1)) if m else 0.0


def turning_load(run, case, omega, since):
    """Mean of turning_bed over the particle dumps of a coupled run from `since` (s of the coupled
    run) on: the fully fluidized drop of the bed as it turns, and its slip. case: the run's
    rfbcoating.runs.read_coupled_case; omega: the vessel's rate. None without dumps."""
    from rfbcoating.liggghts import read_dump
    from rfbcoating.params import read as paper_parameters
    folder = os.path.join(run, "VTK-particles")
    if not os.path.isdir(folder):
        return None
    rho_p = paper_parameters()["rho"]
    from rfbcoating.runs import dem_clock
    dem_time = dem_clock(run, case["demTimeStep"])  # not step x dt when the DEM step changed since step 0
    loads = []
    for f in os.listdir(folder):
        if not (f.startswith("particles_") and f.endswith(".txt") and "final" not in f):
            continue
        step = int(f.split("_")[1].split(".")[0])
        if dem_time(step) - case["clockOrigin"] < since - 1e-9:
            continue
        d = read_dump(os.path.join(folder, f))
        rows = [dict(x=x, z=z, vx=vx, vz=vz, radius=r)
                for x, z, vx, vz, r in zip(d["x"], d["z"], d["vx"], d["vz"], d["radius"])]
        loads.append(turning_bed(rows, frame_rate(run), omega, case["depth"], rho_p, case["filterRadius"]))
    if not loads:
        return None
    return {k: sum(x[k] for x in loads) / len(loads) for k in loads[0]}
