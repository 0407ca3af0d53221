"""The radial solid-fraction profile of a particle snapshot about the vessel axis (y) and the
inner bed radius (docs/design.md; used by cases/rfb-dem/postprocess.py, the coupled drivers and
rfb-results/1's radial_profile.csv).

Radial solid fraction: bins in r = sqrt(x^2 + z^2) (distance from the vessel axis, the same in
both frames); the solid volume of each sphere is split over the bins by a fixed set of 552
sample points filling the sphere evenly, so the profile is smooth and the bins sum to the
total particle volume exactly; solid fraction = solid volume / (pi (r2^2 - r1^2) depth).

Inner bed radius r_in: the plateau solid fraction phi_p is the median of the bins holding more
than half the largest bin value (the bed's interior, robust to the layering at the wall); r_in
is the smallest radius where the profile reaches phi_p / 2, interpolated linearly between bin
centres. Also reported: the equivalent radius r_eq of a uniform bed at phi_p holding the same
solid volume, R^2 - r_eq^2 = V_s / (pi depth phi_p).
"""
import math

import numpy as np

from .liggghts import read_dump


def sphere_samples(n=10):
    """Cell centres of an n^3 grid over [-1, 1]^3 that lie in the unit sphere (552 for n=10)."""
    g = (np.arange(n) + 0.5) / n * 2.0 - 1.0
    X, Y, Z = np.meshgrid(g, g, g, indexing="ij")
    pts = np.column_stack([X.ravel(), Y.ravel(), Z.ravel()])
    return pts[(pts ** 2).sum(axis=1) <= 1.0]


def divided_part_offsets():
    """The 24 part centroids of a unit sphere of the divided voidage (coupling/Voidage.cpp: 3
    equal-volume shells x 8 octants, each part 1/24 of the sphere), written out here from their
    definition, so that the checks in Python do not take them from the code they check."""
    offsets = []
    for shell in range(3):
        a, b = (shell / 3) ** (1 / 3), ((shell + 1) / 3) ** (1 / 3)
        s = 3 / 8 * (b ** 4 - a ** 4) / (b ** 3 - a ** 3)
        offsets += [(s if o & 1 else -s, s if o & 2 else -s, s if o & 4 else -s) for o in range(8)]
    return np.array(offsets)


def radial_profile(x, z, radius, depth, R, width):
    """Bin edges and solid fraction per annular bin from the axis to R."""
    edges = np.arange(0.0, R + 0.5 * width, width)
    if edges[-1] < R:
        edges = np.append(edges, R)
    edges[-1] = R
    samples = sphere_samples()
    solid = np.zeros(len(edges) - 1)
    volume = 4.0 / 3.0 * math.pi * radius ** 3
    for start in range(0, len(x), 2000):
        sl = slice(start, start + 2000)
        px = x[sl, None] + radius[sl, None] * samples[None, :, 0]
        pz = z[sl, None] + radius[sl, None] * samples[None, :, 2]
        r = np.hypot(px, pz).ravel()
        w = np.repeat(volume[sl] / len(samples), len(samples))
        idx = np.clip(np.searchsorted(edges, r, side="right") - 1, 0, len(solid) - 1)
        solid += np.bincount(idx, weights=w, minlength=len(solid))
    annulus = math.pi * (edges[1:] ** 2 - edges[:-1] ** 2) * depth
    return edges, solid / annulus, solid


def inner_radius(edges, phi):
    """(r_in, phi_plateau): first crossing of phi_plateau / 2 from the axis outward."""
    centres = 0.5 * (edges[1:] + edges[:-1])
    interior = phi > 0.5 * phi.max()
    plateau = float(np.median(phi[interior]))
    half = 0.5 * plateau
    above = np.nonzero(phi >= half)[0]
    k = int(above[0])
    if k == 0:
        return float(centres[0]), plateau
    r0, r1, p0, p1 = centres[k - 1], centres[k], phi[k - 1], phi[k]
    return float(r0 + (half - p0) / (p1 - p0) * (r1 - r0)), plateau


def analyse_bed(dump, depth, R, width):
    b = read_dump(dump)
    edges, phi, solid = radial_profile(b["x"], b["z"], b["radius"], depth, R, width)
    r_in, plateau = inner_radius(edges, phi)
    vs = float((4.0 / 3.0 * math.pi * b["radius"] ** 3).sum())
    r_eq = math.sqrt(max(R ** 2 - vs / (math.pi * depth * plateau), 0.0))
    return {"edges": edges, "phi": phi, "solid": solid, "r_in": r_in, "plateau": plateau,
            "r_eq": r_eq, "solid_volume": vs, "N": int(len(b["x"])),
            "r_centre_min": float(np.hypot(b["x"], b["z"]).min())}
