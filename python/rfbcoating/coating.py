"""Coating statistics of per-particle coating masses C_m, the definitions of the LIGGGHTS fix
spray/coating (coupling/CoatingStatistics.cpp, CoatingMoments): the population standard
deviation, Cv = std / mean (paper eq. 19; 0 while nothing is coated), and the fraction of
particles whose C_m is exactly 0 (never in the spray zone)."""
import numpy as np


def mean(cm):
    return float(np.mean(np.asarray(cm, dtype=float)))


def std(cm):
    """Population standard deviation (divided by N, as CoatingMoments::variance)."""
    return float(np.std(np.asarray(cm, dtype=float)))


def cv(cm):
    """Coefficient of variation of C_m, std / mean (paper eq. 19); 0 when the mean is 0."""
    m = mean(cm)
    return std(cm) / m if m != 0.0 else 0.0


def never_coated(cm):
    """Fraction of the particles with C_m == 0."""
    cm = np.asarray(cm, dtype=float)
    return float(np.count_nonzero(cm == 0.0)) / len(cm)


def statistics(cm):
    """(cv, mean_cm, never_coated) of one sample of the particles: a row of coating.csv after its time."""
    return cv(cm), mean(cm), never_coated(cm)


def coating_rows(times, cms):
    """Rows (time, cv, mean_cm, never_coated) of rfb-results/1's coating.csv from C_m sampled at
    `times` (cms: samples x particles)."""
    cms = np.asarray(cms, dtype=float)
    return [(float(t),) + statistics(cms[k]) for k, t in enumerate(times)]


def particles_rows(times, ids, cms):
    """Rows (time, id, cm) of particles_cm.csv (cms: samples x particles, columns in ids' order)."""
    cms = np.asarray(cms, dtype=float)
    return [(float(t), int(i), float(cms[k, j])) for k, t in enumerate(times) for j, i in enumerate(ids)]


def samples_by_time(particles_cm):
    """From particles_cm columns (time, id, cm) to (times, {time index: cm array}) keyed by the
    distinct sampled times in increasing order."""
    t = np.asarray(particles_cm["time"], dtype=float)
    times = np.unique(t)
    return times, [np.asarray(particles_cm["cm"])[t == s] for s in times]
