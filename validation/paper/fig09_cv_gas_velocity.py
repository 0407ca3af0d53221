#!/usr/bin/python3
"""Paper Fig. 9: Cv(t) of the coating mass at 10 G for three gas velocities (the paper names 1.8
and 2.1 u_mf; 1.5 is added). Asserted: Cv falls with time in each run, and with gas velocity at
the end (Cv(1.5) > Cv(1.8) > Cv(2.1)) by more than twice the standard error of the seed means
(--seeds beds per velocity, default 3; rfbcoating.trends.falls), and at each velocity the bed stays off
the bag filter (under 1 % of the particles within 5 mm of it at every dump, in every seed). Renewal theory: Cv^2 t tends to a
constant (plotted). Reduced slice, 5 s of coating time (about 30 circulations per particle).

  validation/paper/fig09_cv_gas_velocity.py [--quick] [--end 5.3] [--seeds 3]"""
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

import paper_runs as pr  # noqa: E402

MULTIPLES = (1.5, 1.8, 2.1)


def main():
    p = pr.parser(__doc__, seeds=True)
    a = p.parse_args()
    seeds = pr.seeds_of(a)
    runs = {(m, k): pr.rfb(f"rfb-G10-{m}umf", 10, m, a.end, a.quick, seed=k) for m in MULTIPLES for k in seeds}
    rows, items, final, falling = [], [], {}, {m: [] for m in MULTIPLES}
    fig, (ax, ax2) = plt.subplots(1, 2, figsize=(10, 4))
    colours = dict(zip(MULTIPLES, ("C0", "C1", "C2")))
    for (m, k), folder in runs.items():
        data, spray_on = pr.coating(folder)
        t = data["time"] - spray_on  # coating time
        cv = data["Cv"]
        for ti, ci, ui in zip(t, cv, data["uncoatedFraction"]):
            rows.append([m, k, f"{ti:.5g}", f"{ci:.6g}", f"{ui:.6g}"])
        style = dict(color=colours[m], lw=1.5 if k == 1 else 0.7, label=f"{m} u_mf" if k == 1 else None)
        ax.plot(t, cv, **style)
        ax2.plot(t, cv ** 2 * t, **style)
        final[m, k] = cv[-1]
        falling[m].append((cv[len(cv) // 4], cv[-1]))
    for m in MULTIPLES:
        items.append(pr.item(f"Cv falls with time at {m} u_mf (Cv at 1/4 of the coating time > at the end)",
                             ", ".join(f"{q:.3f} -> {e:.3f}" for q, e in falling[m]),
                             all(q > e for q, e in falling[m]),
                             note=f"in each of {len(seeds)} seeds" if len(seeds) > 1 else ""))
    value, holds, note = pr.falls([f"{m} u_mf" for m in MULTIPLES], [[final[m, k] for k in seeds] for m in MULTIPLES])
    items.append(pr.item("Cv at the end falls with gas velocity (1.5 > 1.8 > 2.1 u_mf)", value, holds,
                         paper="Cv(1.8) > Cv(2.1)", note=note))
    # the operating point of each velocity in every seed, as Fig. 10 checks each G: a bed blown onto
    # the bag filter is held there in the spray cone, and its C_m grows without bound (Fig. 8)
    for m in MULTIPLES:
        ops = [pr.operating_point(runs[m, k]) for k in seeds]
        near = [op["near_filter_max"] for op in ops]
        items.append(pr.item(f"operating point 10 G, {m} u_mf: particles within 5 mm of the filter below 1 % at every dump",
                             f"at most {100 * max(near):.2f} %" + (" (seeds: " + ", ".join(f"{100 * v:.2f} %" for v in near) + ")"
                                                                    if len(seeds) > 1 else ""),
                             max(near) < 0.01,
                             note="drop / weight " + ", ".join(f"{op['drop_over_weight']:.3f}" for op in ops)
                                  + f"; seed 1 {ops[0]['turning_note']}"))
    ax.set_xlabel("coating time (s)"); ax.set_ylabel("Cv of C_m (eq. 19)"); ax.set_yscale("log")
    ax.set_title("Fig. 9: RFB 10 G, reduced slice" + (f" ({len(seeds)} seeds)" if len(seeds) > 1 else "")); ax.legend()
    ax2.set_xlabel("coating time (s)"); ax2.set_ylabel("Cv^2 t (s)"); ax2.set_title("renewal check: tends to a constant")
    fig.tight_layout(); pr.save_figure(fig, f"{pr.out_dir(a.quick)}/fig09.png", dpi=120)
    sys.exit(pr.write_result("fig09", items, rows, ["u0_over_umf", "seed", "time", "cv", "never_coated"], a.quick,
                             sys.argv, {f"{m}umf" + (f"-seed{k}" if k > 1 else ""): f for (m, k), f in runs.items()}))


if __name__ == "__main__":
    main()
