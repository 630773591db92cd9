"""What `hydem triaxial --stop-after-peak D` would keep of full-length runs.

A run stopped D past its peak is, bit for bit, the prefix of the full run up to the first
record at least D past the highest q seen so far (the stop only ends the loop; the
records before it are the same). So for each full series this replays the stop rule on
its records and prints, per D: where the run would stop, the share of its strain it
would skip, and whether the peak (q, and sigma_1, sigma_3 at it: what Fig. 9 draws) is
the full run's.

Run under Debian's interpreter:
  /usr/bin/python3 tools/stop_after_peak_check.py results/reference/paper/series/*/*.csv
"""
import argparse
import sys

import pandas as pd


def stop_index(ea, q, distance):
    """Index of the record the rule stops at, or the last record."""
    best = 0
    for k in range(len(q)):
        if q[k] > q[best]:
            best = k
        if ea[k] >= ea[best] + distance - 1e-12:
            return k
    return len(q) - 1


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("series", nargs="+")
    ap.add_argument("--distances", default="0.01,0.02,0.03,0.05")
    args = ap.parse_args()
    distances = [float(x) for x in args.distances.split(",")]
    print("| series | full peak q [MPa] at eps_a | " + " | ".join(f"D = {d:g}: stop / peak kept" for d in distances) + " |")
    print("|---|---|" + "---|" * len(distances))
    worst = {d: 0.0 for d in distances}
    saved = {d: [] for d in distances}
    for path in args.series:
        df = pd.read_csv(path)
        ea, q = df["eps_a"].to_numpy(), df["q"].to_numpy()
        full = int(q.argmax())
        cells = []
        for d in distances:
            k = stop_index(ea, q, d)
            kept = int(q[: k + 1].argmax())
            err = (q[kept] - q[full]) / q[full]
            worst[d] = min(worst[d], err)
            saved[d].append(1 - ea[k] / ea[-1])
            cells.append(f"{100 * ea[k]:.1f} % / {'yes' if kept == full else f'{100 * err:+.2f} %'}")
        name = "/".join(path.split("/")[-2:])
        print(f"| {name} | {q[full] / 1e6:.4g} at {100 * ea[full]:.1f} % | " + " | ".join(cells) + " |")
    print()
    for d in distances:
        mean_saved = sum(saved[d]) / len(saved[d])
        print(f"D = {d:g}: worst peak q {100 * worst[d]:+.2f} %, mean share of strain skipped {100 * mean_saved:.0f} %")


if __name__ == "__main__":
    sys.exit(main())
