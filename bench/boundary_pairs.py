"""How many listed pairs of a sample cross the boundary between two threads' halves.

hydem stores each pair once, with i < j, and a thread's pairs are those whose i is in its
contiguous range of particles (solver/core/parallel.hpp), so every crossing pair is read
by the lower thread: it reads the positions (and, touching, the velocities and spins) of
the upper thread's particles at its end, and the upper thread reads the forces the lower
one wrote on them. This counts, for a state file, the listed pairs (gap below the skin)
across the per-particle loops' cut, the upper particles they reach and the 64-byte lines
of the upper thread's position array those sit on.

    /usr/bin/python3 bench/boundary_pairs.py STATE.h5 SKIN [THREADS]

SKIN in metres (the bench prints it: 1e-5 for the seeded k = 0.2 sample). The cell must be
orthogonal (the bench's samples are). The pairs are found anew with a periodic k-d tree
(scipy), not read from the file.
"""
import sys

import h5py
import numpy as np
from scipy.spatial import cKDTree

PARTICLE_UNIT = 64  # parallel::particle_unit: per-particle chunks start at its multiples
VEC3_BYTES, LINE_BYTES = 24, 64


def even_cuts(n, threads):
    """The per-particle loops' cuts (parallel::for_particles): even over units of 64."""
    units = (n + PARTICLE_UNIT - 1) // PARTICLE_UNIT
    return [min(n, units * t // threads * PARTICLE_UNIT) for t in range(threads + 1)]


def main():
    if len(sys.argv) not in (3, 4):
        sys.exit(__doc__)
    path, skin = sys.argv[1], float(sys.argv[2])
    threads = int(sys.argv[3]) if len(sys.argv) == 4 else 2
    with h5py.File(path, "r") as f:
        x = f["particles/x"][:]
        r = f["particles/radius"][:]
        H = f["cell/H"][:]
    if np.count_nonzero(H - np.diag(np.diag(H))):
        sys.exit(f"{path}: /cell/H is not diagonal; this count handles orthogonal cells only")
    box = np.diag(H)
    xs = np.mod(x, box)
    pairs = cKDTree(xs, boxsize=box).query_pairs(2 * r.max() + skin, output_type="ndarray")
    lo, hi = pairs.min(axis=1), pairs.max(axis=1)
    d = xs[hi] - xs[lo]
    d -= box * np.round(d / box)
    listed = np.linalg.norm(d, axis=1) < r[lo] + r[hi] + skin
    lo, hi = lo[listed], hi[listed]
    print(f"{path}: {len(x)} particles, {len(lo)} listed pairs (skin {skin:g} m)")
    cuts = even_cuts(len(x), threads)
    for t in range(1, threads):
        cut = cuts[t]
        crossing = (lo < cut) & (hi >= cut)
        reached = np.unique(hi[crossing])
        lines = np.unique(reached * VEC3_BYTES // LINE_BYTES)
        upper = cuts[t + 1] - cut
        print(f"  cut at particle {cut}: {crossing.sum()} listed pairs cross it; they reach "
              f"{len(reached)} of the {upper} particles above it, on {len(lines)} of the "
              f"{upper * VEC3_BYTES // LINE_BYTES} lines of their positions")


if __name__ == "__main__":
    main()
