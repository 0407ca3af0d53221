#!/usr/bin/python3
"""Paper Fig. 9: Cv(t) of the coating mass at 10 G for three gas velocities (the paper names 1.8
and 2.1 u_mf; 1.5 is added). Asserted: Cv falls with time in each run, and with gas velocity at
the end (Cv(1.5) > Cv(1.8) > Cv(2.1)). Renewal theory: Cv^2 t tends to a constant (plotted).
Reduced slice, 5 s of coating time (about 30 circulations per particle).

  validation/paper/fig09_cv_gas_velocity.py [--quick] [--end 5.3]"""
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

import paper_runs as pr  # noqa: E402

MULTIPLES = (1.5, 1.8, 2.1)


def main():
    p = pr.parser(__doc__)
    a = p.parse_args()
    runs = {m: pr.rfb(f"rfb-G10-{m}umf", 10, m, a.end, a.quick) for m in MULTIPLES}
    rows, items, final = [], [], {}
    fig, (ax, ax2) = plt.subplots(1, 2, figsize=(10, 4))
    for m, folder in runs.items():
        data, spray_on = pr.coating(folder)
        t = data["time"] - spray_on  # coating time
        cv = data["Cv"]
        for ti, ci, ui in zip(t, cv, data["uncoatedFraction"]):
            rows.append([m, f"{ti:.5g}", f"{ci:.6g}", f"{ui:.6g}"])
        ax.plot(t, cv, label=f"{m} u_mf")
        ax2.plot(t, cv ** 2 * t, label=f"{m} u_mf")
        final[m] = cv[-1]
        quarter = cv[len(cv) // 4]
        items.append(pr.item(f"Cv falls with time at {m} u_mf (Cv at 1/4 of the coating time > at the end)",
                             f"{quarter:.3f} -> {cv[-1]:.3f}", quarter > cv[-1]))
    order = [final[m] for m in MULTIPLES]
    items.append(pr.item("Cv at the end falls with gas velocity (1.5 > 1.8 > 2.1 u_mf)",
                         " > ".join(f"{c:.3f}" for c in order), order[0] > order[1] > order[2],
                         paper="Cv(1.8) > Cv(2.1)", note="no seed-to-seed spread measured: ordering only"))
    ax.set_xlabel("coating time (s)"); ax.set_ylabel("Cv of C_m (eq. 19)"); ax.set_yscale("log")
    ax.set_title("Fig. 9: RFB 10 G, reduced slice"); ax.legend()
    ax2.set_xlabel("coating time (s)"); ax2.set_ylabel("Cv^2 t (s)"); ax2.set_title("renewal check: tends to a constant")
    fig.tight_layout(); fig.savefig(f"{pr.out_dir(a.quick)}/fig09.png", dpi=120)
    sys.exit(pr.write_result("fig09", items, rows, ["u0_over_umf", "time", "cv", "never_coated"], a.quick,
                             sys.argv, {f"{m}umf": f for m, f in runs.items()}))


if __name__ == "__main__":
    main()
