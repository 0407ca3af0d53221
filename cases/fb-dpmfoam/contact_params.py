#!/usr/bin/python3
"""DPMFoam contact parameters matching the paper's linear contact law (cases/common/paper_dem.in).

DPMFoam's pairSpringSliderDashpot / wallSpringSliderDashpot (OpenFOAM v1912,
src/lagrangian/intermediate/submodels/Kinematic/CollisionModel/PairCollision):
    F_n = k_N delta^b - eta_N v_n,   k_N = 4/3 sqrt(R) E*,   eta_N = alpha sqrt(M k_N) delta^(1/4)
with b = 1.5 (Hertz), pair: E* = E / (2 (1 - nu^2)), R = d/4, M = m/2; wall: E* = 1 / ((1 - nu^2)/E
+ (1 - nu_w^2)/E_w), R = d/2, M = m. With the delta^(1/4) dashpot the restitution depends on alpha
only (Tsuji et al. 1992), so one alpha gives e = 0.9 for both; E and E_w are then set so that the
maximum overlap at the reference impact speed equals that of our linear spring (k = 5000 N/m,
the same e) for the same pair. Prints the numbers as JSON (--json) or as a table.
"""
import argparse
import json
import math
import sys

import numpy as np
from scipy.integrate import solve_ivp
from scipy.optimize import brentq

D, RHO, KN, E_TARGET = 0.002, 1373.0, 5000.0, 0.90   # paper Table 2 (cases/common/paper_dem.in)
MASS = RHO * math.pi * D ** 3 / 6


def collide(force, mass, v0):
    """Normal impact at v0 of a point mass against the repulsive force(delta, d delta/dt): restitution and maximum
    overlap, integrated to the separation (delta back to 0)."""
    def rhs(t, y):
        return [y[1], -force(max(y[0], 0.0), y[1]) / mass]
    def separated(t, y):
        return y[0]
    separated.terminal, separated.direction = True, -1
    # time scale: the linear contact's half period at the same mass (a generous bound below)
    t_end = 50 * math.pi * math.sqrt(mass / KN)
    sol = solve_ivp(rhs, (0, t_end), [0.0, v0], events=separated, rtol=1e-10, atol=1e-14,
                    max_step=t_end / 2e4, dense_output=False)
    if not sol.t_events[0].size:
        raise RuntimeError("no separation within %g s" % t_end)
    return -sol.y_events[0][0][1] / v0, float(np.max(sol.y[0])), float(sol.t_events[0][0])


def linear(mass, v0, e=E_TARGET):
    """Ours: linear spring and dashpot, eta = -2 ln e / sqrt(pi^2 + ln^2 e) sqrt(m_eff k) (paper eq. 12)."""
    eta = -2 * math.log(e) / math.sqrt(math.pi ** 2 + math.log(e) ** 2) * math.sqrt(mass * KN)
    return collide(lambda x, v: KN * x + eta * v if x > 0 else 0.0, mass, v0)


def hertz(mass, radius, estar, alpha, v0):
    kN = 4.0 / 3.0 * math.sqrt(radius) * estar
    return collide(lambda x, v: kN * x ** 1.5 + alpha * math.sqrt(mass * kN) * x ** 0.25 * v if x > 0 else 0.0,
                   mass, v0)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--v-ref", type=float, default=0.5, help="reference impact speed, m/s (default 0.5)")
    ap.add_argument("--nu", type=float, default=0.3, help="Poisson's ratio of particle and wall (default 0.3)")
    ap.add_argument("--json", action="store_true", help="print JSON")
    a = ap.parse_args()
    v, nu = a.v_ref, a.nu
    pp_mass, pp_radius = MASS / 2, D / 4
    pw_mass, pw_radius = MASS, D / 2
    # alpha for e = 0.9 (any mass, stiffness and speed: check at two speeds below)
    alpha = brentq(lambda al: hertz(pp_mass, pp_radius, 1e7, al, v)[0] - E_TARGET, 1e-4, 2.0, xtol=1e-10)
    e_lin_pp, d_lin_pp, t_lin_pp = linear(pp_mass, v)
    e_lin_pw, d_lin_pw, t_lin_pw = linear(pw_mass, v)
    # E* of the pair and the wall that give the linear law's maximum overlap at v
    es_pp = math.exp(brentq(lambda le: hertz(pp_mass, pp_radius, math.exp(le), alpha, v)[1] - d_lin_pp, 12, 25))
    es_pw = math.exp(brentq(lambda le: hertz(pw_mass, pw_radius, math.exp(le), alpha, v)[1] - d_lin_pw, 12, 25))
    E = es_pp * 2 * (1 - nu ** 2)
    inv_w = 1 / es_pw - (1 - nu ** 2) / E
    if inv_w <= 0:
        sys.exit("contact_params.py: the wall needs E*_w = %.4g Pa above the particle's own limit E/(1-nu^2) = %.4g Pa"
                 % (es_pw, E / (1 - nu ** 2)))
    Ew = (1 - nu ** 2) / inv_w
    out = {"v_ref": v, "nu": nu, "alpha": alpha, "E": E, "E_wall": Ew, "Estar_pp": es_pp, "Estar_pw": es_pw,
           "linear": {"pp": {"e": e_lin_pp, "overlap": d_lin_pp, "duration": t_lin_pp},
                      "pw": {"e": e_lin_pw, "overlap": d_lin_pw, "duration": t_lin_pw}},
           "checks": []}
    for vv in (0.1, 0.25, v, 1.0, 2.0):
        h = hertz(pp_mass, pp_radius, es_pp, alpha, vv)
        hw = hertz(pw_mass, pw_radius, es_pw, alpha, vv)
        l, lw = linear(pp_mass, vv), linear(pw_mass, vv)
        out["checks"].append({"v": vv, "pp": {"e_hertz": h[0], "overlap_hertz": h[1], "overlap_linear": l[1],
                                               "duration_hertz": h[2], "duration_linear": l[2]},
                              "pw": {"e_hertz": hw[0], "overlap_hertz": hw[1], "overlap_linear": lw[1],
                                     "duration_hertz": hw[2], "duration_linear": lw[2]}})
    if a.json:
        print(json.dumps(out, indent=1))
        return
    print("alpha = %.5f (e = 0.9), E = %.4g Pa, E_wall = %.4g Pa (nu = %g), matched at v_ref = %g m/s"
          % (alpha, E, Ew, nu, v))
    print("%6s | %-44s | %-44s" % ("v m/s", "pair: e, overlap/d Hertz vs linear, duration", "wall: same"))
    for c in out["checks"]:
        print("%6.2f | %.4f %6.3f%% %6.3f%% %.2e %.2e | %.4f %6.3f%% %6.3f%% %.2e %.2e" % (
            c["v"], c["pp"]["e_hertz"], 100 * c["pp"]["overlap_hertz"] / D, 100 * c["pp"]["overlap_linear"] / D,
            c["pp"]["duration_hertz"], c["pp"]["duration_linear"],
            c["pw"]["e_hertz"], 100 * c["pw"]["overlap_hertz"] / D, 100 * c["pw"]["overlap_linear"] / D,
            c["pw"]["duration_hertz"], c["pw"]["duration_linear"]))


if __name__ == "__main__":
    main()
