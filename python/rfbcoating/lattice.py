"""Ordered initial beds (cases/rfb-dem/make_initial_bed.py, cases/fb-paper/make_initial_bed.py):
the lattice's layers along y (the vessel's axis; periodic slice or between covers), the closest
centre distance of the sites (the no-overlap check) and the command-line options both share.
Lengths in m; d the particle diameter, a the lattice spacing."""
import math

import numpy as np


def layers_y(depth, d, a, clearance, periodic):
    """y of the lattice layers (numpy array): periodic, depth / n apart with n = floor(depth / a)
    (the lattice repeats across the period); else spacing a, centred, clearance from the covers."""
    if periodic:
        n = int(math.floor(depth / a + 1e-12))
        if n < 1:
            raise SystemExit("slice depth %.4g m is below one lattice spacing %.4g m" % (depth, a))
        s = depth / n
        return np.array([-0.5 * depth + (j + 0.5) * s for j in range(n)])
    span = depth - d - 2.0 * clearance
    if span < 0:
        raise SystemExit("depth %.4g m cannot hold one particle" % depth)
    n = int(math.floor(span / a + 1e-12)) + 1
    return (np.arange(n) - 0.5 * (n - 1)) * a


def min_distance(points, cutoff, period_y=None):
    """Smallest centre distance, exact for pairs closer than cutoff (cell list, vectorised);
    inf when no pair is closer. With period_y, images across y are included."""
    p = points
    if period_y is not None:
        # append the images of the points near either end, shifted by one period
        lo = p[:, 1] < p[:, 1].min() + cutoff
        hi = p[:, 1] > p[:, 1].max() - cutoff
        p = np.vstack([p, p[lo] + [0.0, period_y, 0.0], p[hi] - [0.0, period_y, 0.0]])
    cells = np.floor(p / cutoff).astype(np.int64)
    cells -= cells.min(axis=0)
    dims = cells.max(axis=0) + 3
    key = (cells[:, 0] + 1) * dims[1] * dims[2] + (cells[:, 1] + 1) * dims[2] + (cells[:, 2] + 1)
    order = np.argsort(key, kind="stable")
    skey = key[order]
    uniq, start, count = np.unique(skey, return_index=True, return_counts=True)
    K = int(count.max())
    table = np.full((len(uniq), K), -1, dtype=np.int64)
    slot = np.arange(len(skey)) - np.repeat(start, count)
    table[np.repeat(np.arange(len(uniq)), count), slot] = order
    best = np.inf
    n = len(points)  # distances are needed from the original points only
    for dx in (-1, 0, 1):
        for dy in (-1, 0, 1):
            for dz in (-1, 0, 1):
                nk = key[:n] + dx * dims[1] * dims[2] + dy * dims[2] + dz
                pos = np.searchsorted(uniq, nk)
                pos = np.clip(pos, 0, len(uniq) - 1)
                found = uniq[pos] == nk
                cand = table[pos[found]]                      # (m, K)
                src = np.nonzero(found)[0]
                valid = (cand >= 0) & (cand != src[:, None])
                diff = p[src][:, None, :] - p[np.where(valid, cand, 0)]
                dist = np.sqrt((diff ** 2).sum(axis=2))
                dist[~valid] = np.inf
                if dist.size:
                    best = min(best, float(dist.min()))
    return best


def add_lattice_arguments(ap, p):
    """The options every ordered initial bed takes (cases/rfb-dem's and cases/fb-paper's);
    p: the paper's parameters (rfbcoating.params.read(), for the default depth)."""
    ap.add_argument("--out", required=True, help="data file to write")
    ap.add_argument("--n", type=int, default=None,
                    help="number of particles (default: the paper's 30000 for the full depth, "
                         "30000 * depth / 0.051 for a slice)")
    ap.add_argument("--depth", type=float, default=p["depth0"], help="depth along y (the vessel's axis), m")
    ap.add_argument("--periodic", action="store_true", help="periodic slice along y (no covers)")
    ap.add_argument("--spacing", type=float, default=1.1, help="lattice spacing / d (> 1)")
    ap.add_argument("--clearance", type=float, default=0.05, help="wall clearance / d")
    ap.add_argument("--jitter", type=float, default=0.1,
                    help="standard deviation of the random initial velocity per component, m/s")
    ap.add_argument("--seed", type=int, default=20060315, help="random seed of the initial velocities")
    ap.add_argument("--margin", type=float, default=0.002, help="box margin beyond the walls, m")
