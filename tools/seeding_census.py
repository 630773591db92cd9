"""Census of seeded state files, computed from the states alone (independent of the
seeding code that made them): hydrates, hydrates on rho <= R_hyd rings (pins),
hydrates touching a sand grain besides their parents, hydrates with tan(alpha) < 0.5,
S_h and the delta for 50 % participation. Prints a Markdown table row per file, then
a second table: how many rings hold 1, 2, ... hydrates (a ring: the hydrates of one
parent pair).

usage: /usr/bin/python3 tools/seeding_census.py LABEL=STATE.h5 [LABEL=STATE.h5 ...]
"""
import sys

import h5py
import numpy as np
from scipy.spatial import cKDTree

TOUCH = 1e-9  # relative gap within which two spheres touch


def census(path):
    f = h5py.File(path, "r")
    H = f["cell/H"][()]
    if np.count_nonzero(H - np.diag(np.diag(H))):
        sys.exit(f"{path}: census needs a rectangular cell")
    box = np.diag(H)
    x = np.mod(f["particles/x"][()], box)
    r = f["particles/radius"][()]
    hyd = f["hydrates/particle"][()]
    pi, pj = f["hydrates/parent_i"][()], f["hydrates/parent_j"][()]
    ta = f["hydrates/tan_alpha"][()]
    is_h = np.zeros(len(r), bool)
    is_h[hyd] = True
    sand = np.flatnonzero(~is_h)
    Rh = r[hyd[0]]
    tree = cKDTree(x[sand], boxsize=box)
    # Pins: the parents' ring radius rho = sqrt((N^2 - dR^2)(G^2 - N^2)) / 2N <= R_hyd.
    d = x[pj] - x[pi]
    d -= box * np.round(d / box)
    N2 = (d * d).sum(1)
    dR, G = r[pi] - r[pj], r[pi] + r[pj] + 2 * Rh
    rho = np.sqrt(np.maximum(0, (N2 - dR**2) * (G**2 - N2))) / (2 * np.sqrt(N2))
    pins = int((rho <= Rh).sum())
    third = 0
    for k, h in enumerate(hyd):
        for s in tree.query_ball_point(x[h], r[sand].max() + Rh * (1 + TOUCH)):
            g = sand[s]
            if g in (pi[k], pj[k]):
                continue
            dd = x[g] - x[h]
            dd -= box * np.round(dd / box)
            if np.sqrt(dd @ dd) <= (r[g] + Rh) * (1 + TOUCH):
                third += 1
                break
    v = 4 / 3 * np.pi * r**3
    sh = v[is_h].sum() / (np.prod(box) - v[~is_h].sum())
    q = np.sort(ta)
    d50 = q[int(np.ceil(0.5 * len(q))) - 1]
    _, per_ring = np.unique(np.stack([pi, pj], axis=1), axis=0, return_counts=True)
    return len(hyd), pins, third, int((ta < 0.5).sum()), sh, d50, np.bincount(per_ring)


def main():
    print("| seeding | hydrates | on pins (ρ ≤ R_hyd) | touching a third grain | tan α < 0.5 | S_h | δ for 50 % |")
    print("|---|---|---|---|---|---|---|")
    rings = {}
    for arg in sys.argv[1:]:
        label, path = arg.split("=", 1)
        n, pins, third, low, sh, d50, rings[label] = census(path)
        print(f"| {label} | {n:,} | {pins} | {third:,} ({100 * third / n:.1f} %) | {low:,} | {100 * sh:.1f} % | {d50:.3f} |")
    most = max(len(c) for c in rings.values())
    print()
    print("| hydrates per ring | " + " | ".join(str(m) for m in range(1, most)) + " |")
    print("|---|" + "---|" * (most - 1))
    for label, counts in rings.items():
        cells = [f"{counts[m]:,}" if m < len(counts) else "0" for m in range(1, most)]
        print(f"| rings, {label} | " + " | ".join(cells) + " |")


if __name__ == "__main__":
    main()
