"""Small synthetic rfb-results/1 sets for the tests, built in the test (no committed data)."""
import numpy as np

from rfbcoating import circulation, coating, results

MANIFEST = {"solver": "synthetic", "case": "test", "G": 10.0, "u0": 4.0, "u0_over_umf": 1.8,
            "particles": 200, "coating_start": 0.5, "notes": "built by tests/python"}


def result_set(folder, seed=0, cv_scale=1.0, time_shift=0.0, pressure=True):
    """A run of 200 particles coated for 1 s after a 0.5 s spin-up, sampled every 10 ms: C_m
    grows by random visits of the spray, the drop bubbles at 12 Hz."""
    rng = np.random.default_rng(seed)
    times = np.round(np.arange(0.0, 1.5001, 0.01), 9)
    visits = (rng.random((len(times), 200)) < 0.08) & (times[:, None] > 0.5)
    cms = np.cumsum(visits, axis=0).astype(float)
    ids = np.arange(1, 201)
    rows = [(t + time_shift, cv * cv_scale, m, n) for t, cv, m, n in coating.coating_rows(times, cms)]
    t_dp = np.arange(0.0, 1.5, 0.001)
    write = dict(coating=rows,
                 particles_cm=[(t + time_shift, i, c) for t, i, c in coating.particles_rows(times, ids, cms)],
                 circulation=circulation.interval_rows(times, cms, ids, gap=0.0),
                 radial_profile=[(r, 0.6 if r > 0.048 else 0.0) for r in np.arange(0.00025, 0.06, 0.0005)],
                 bed_height=[(t + time_shift, 0.012 + 0.0005 * np.sin(20 * t)) for t in times])
    if pressure:
        write["pressure_drop"] = [(t + time_shift, 1000 + 50 * np.sin(2 * np.pi * 12 * t) + rng.normal(0, 5)) for t in t_dp]
    manifest = dict(MANIFEST, coating_start=0.5 + time_shift)
    return results.write(folder, manifest, **write)
