"""A trend across operating points, asserted against the seed-to-seed spread.

A fluidized bed is chaotic, so one run per operating point shows an ordering, not a trend: the
figure scripts of validation/paper/ run several beds (seeds of the initial velocities) per point
and call a step of the trend real only when it exceeds twice the standard error of the
difference of the seed means."""
import math

import numpy as np


def falls(labels, samples):
    """The values fall along `labels` (each with its per-seed values, samples[k]): with one
    seed the ordering of the values; with several, each step down must exceed twice the standard
    error of the difference of the seed means, sqrt(s_a^2 / n_a + s_b^2 / n_b) (s: the seeds'
    standard deviation). Returns (value text, holds, note)."""
    means = [float(np.mean(v)) for v in samples]
    if min(len(v) for v in samples) < 2:
        return (" > ".join(f"{m:.3f}" for m in means), all(a > b for a, b in zip(means, means[1:])),
                "one seed: ordering only, no seed-to-seed spread")
    stds = [float(np.std(v, ddof=1)) for v in samples]
    errors = [math.sqrt(stds[k] ** 2 / len(samples[k]) + stds[k + 1] ** 2 / len(samples[k + 1]))
              for k in range(len(samples) - 1)]
    holds = all(means[k] - means[k + 1] > 2 * errors[k] for k in range(len(errors)))
    every = all(all(a > b for a, b in zip(seed, seed[1:])) for seed in zip(*samples))
    value = " > ".join(f"{m:.3f} +- {s:.3f}" for m, s in zip(means, stds))
    steps = ", ".join(f"{labels[k]}->{labels[k + 1]}: {means[k] - means[k + 1]:.3f} vs 2 x {errors[k]:.3f}"
                      for k in range(len(errors)))
    return (value, holds, f"mean +- std of {len(samples[0])} seeds; each step against twice its standard error "
                          f"({steps}); ordered in every seed: {'yes' if every else 'no'}")
