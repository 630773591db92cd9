"""How far two runs of the same study differ, run by run: joins two summary.csv files
(the workflow's postprocess/summary.csv) on sample, variant and realization and prints, for clean and
hydrate runs apart, the median and largest relative difference of each headline
quantity (absolute for the strains and the dilatancy). Made for two runs of the same
physics that differ only at the rounding level (e.g. another particle order): their
differences are the noise floor that the figures' trends have to clear.

usage: /usr/bin/python3 tools/compare_summaries.py OLD.csv NEW.csv [--markdown]
"""
import argparse
import sys

import pandas as pd

KEY = ["sample", "variant"]
RELATIVE = ["peak_q", "stiffness_E01"]                     # |new / old - 1|
ABSOLUTE = ["phi_peak_deg", "strain_at_peak", "max_dilatancy", "eps_v_end"]  # |new - old|


def key_of(*frames):
    """Runs are (sample, variant), and the realization where both summaries have one."""
    return KEY + (["realization"] if all("realization" in f.columns for f in frames) else [])


def differences(old, new):
    """One row per run (and realization) present in both, with each quantity's difference."""
    key = key_of(old, new)
    both = old.merge(new, on=key, suffixes=("_old", "_new"))
    if both.empty:
        raise ValueError("the two summaries share no (sample, variant)")
    out = both[key].copy()
    out["kind"] = ["clean" if v == "clean" else "hydrate" for v in both["variant"]]
    for q in RELATIVE:
        out[q] = (both[f"{q}_new"] / both[f"{q}_old"] - 1).abs()
    for q in ABSOLUTE:
        out[q] = (both[f"{q}_new"] - both[f"{q}_old"]).abs()
    return out


def table(d):
    """Median and largest difference per kind of run and quantity."""
    rows = []
    for kind, g in d.groupby("kind"):
        for q in RELATIVE + ABSOLUTE:
            unit = " (relative)" if q in RELATIVE else ""
            worst = g.loc[g[q].idxmax()]
            rows.append({"runs": kind, "n": len(g), "quantity": q + unit, "median": g[q].median(),
                         "largest": g[q].max(), "where": f"{worst['sample']}/{worst['variant']}"
                         + (f" r{worst['realization']}" if "realization" in g.columns else "")})
    return pd.DataFrame(rows)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("old")
    ap.add_argument("new")
    ap.add_argument("--markdown", action="store_true", help="print a Markdown table")
    a = ap.parse_args(argv)
    frames = []
    for path in (a.old, a.new):
        try:
            f = pd.read_csv(path)
        except (OSError, pd.errors.ParserError) as e:
            sys.exit(f"compare_summaries: {path}: cannot read ({e})")
        missing = [c for c in KEY + RELATIVE + ABSOLUTE if c not in f.columns]
        if missing:
            sys.exit(f"compare_summaries: {path}: missing columns {', '.join(missing)}")
        frames.append(f)
    try:
        t = table(differences(*frames))
    except ValueError as e:
        sys.exit(f"compare_summaries: {e}")
    if a.markdown:
        print("| runs | n | quantity | median | largest | largest in |")
        print("|---|---|---|---|---|---|")
        for r in t.itertuples():
            print(f"| {r.runs} | {r.n} | {r.quantity} | {r.median:.3g} | {r.largest:.3g} | {r.where} |")
    else:
        print(t.to_string(index=False, float_format=lambda v: f"{v:.3g}"))


if __name__ == "__main__":
    main()
