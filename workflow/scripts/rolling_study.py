"""The rolling-resistance study's table and page (Snakemake script; the functions are tested
by tests/workflow/test_rolling_study.py; the figure is paper_figures/rolling_study.py).

Every run is made on each of the study's realizations. For every run and realization:
peak q, the axial strain at the peak, q at the end, the maximum dilatancy rate and the
wall time. Then, per rolling friction (and for the rotation lock), each per realization
and given as mean [95 % CI] over them (workflow/scripts/ensemble_stats.py):
  damping gap   (peak q at the larger damping - at the smaller) / their mean, per rate:
                a quasi-static answer does not depend on the damping, so the gap should
                close as loading slows; whether it narrows is the paired difference of
                |gap| at the slowest rate against the fastest;
  rate trend    the change of peak q per 3x slower loading between consecutive rates,
                (q_slow / q_fast)^(ln 3 / ln(I_fast / I_slow)) - 1.
The sentences of the page are written from these numbers, whichever way they go.
"""
import math
import sys
from pathlib import Path

import numpy as np
import pandas as pd

sys.path.insert(0, snakemake.scriptdir if "snakemake" in globals() else str(Path(__file__).parent))  # noqa: F821
import rolling_plan  # noqa: E402
import run_times  # noqa: E402
import study_page  # noqa: E402
import triaxial_metrics  # noqa: E402
from ensemble_stats import estimate, paired_difference  # noqa: E402
from study_page import figure_line, pct, still_hardening  # noqa: E402


def label(row):
    return "rotation locked" if row["lock"] else f"mu_r = {row['mu_r']:g}"


def table(runs, series, times, realizations=None):
    """One row per run and realization: its settings, metrics and wall time [s] (NaN
    without a benchmark). `realizations` pairs with `runs` (default: all realization 1)."""
    rows = []
    for run, r, csv, tsv in zip(runs, realizations or [1] * len(runs), series, times):
        s = rolling_plan.parse(run)
        curve = pd.read_csv(csv)
        m = triaxial_metrics.curve_metrics(curve)
        wall = float("nan")
        if tsv and Path(tsv).is_file():
            wall = run_times.whole_run(tsv)[0]  # all sittings of a resumed run
        q = curve["q"]
        rows.append({"run": run, "realization": int(r), "inertial": s["inertial"], "damping": s["damping"],
                     "mu_r": float("nan") if s["lock"] else s["mu_r"], "lock": s["lock"],
                     "peak_q_MPa": m["peak_q"] / 1e6, "strain_at_peak": m["strain_at_peak"],
                     "q_end_MPa": float(q.iloc[-1]) / 1e6, "max_dilatancy": m["max_dilatancy"],
                     "eps_a_end": m["eps_a_end"], "wall_s": wall})
    return pd.DataFrame(rows)


def groups(df):
    """(label, rows of one rolling friction or the lock), in the table's order."""
    out = []
    for mu in sorted(df.loc[~df["lock"], "mu_r"].unique()):
        out.append((f"mu_r = {mu:g}", df[(~df["lock"]) & (df["mu_r"] == mu)]))
    if df["lock"].any():
        out.append(("rotation locked", df[df["lock"]]))
    return out


def peaks(g, **where):
    """Peak q [MPa] per realization (a Series indexed by realization) of the rows matching."""
    sel = g
    for k, v in where.items():
        sel = sel[np.isclose(sel[k], v)]
    return sel.set_index("realization")["peak_q_MPa"].sort_index()


def damping_gaps(g):
    """Per rate (fastest first): (I, per-realization gaps as a Series) with gap = (peak at
    the largest damping - at the smallest) / their mean."""
    out = []
    lo, hi = g["damping"].min(), g["damping"].max()
    if lo == hi:
        return out
    for inertial in sorted(g["inertial"].unique(), reverse=True):
        a, b = peaks(g, inertial=inertial, damping=hi), peaks(g, inertial=inertial, damping=lo)
        out.append((inertial, (a - b) / (0.5 * (a + b))))
    return out


def rate_trends(g, damping):
    """Per pair of consecutive rates at one damping: (I_fast, I_slow, per-realization
    change of peak q per 3x slower loading, a Series)."""
    rates = sorted(g["inertial"].unique(), reverse=True)
    out = []
    for i_fast, i_slow in zip(rates, rates[1:]):
        q_fast, q_slow = peaks(g, inertial=i_fast, damping=damping), peaks(g, inertial=i_slow, damping=damping)
        out.append((i_fast, i_slow, (q_slow / q_fast) ** (math.log(3) / math.log(i_fast / i_slow)) - 1))
    return out


def findings(df):
    """Plain sentences from the numbers, each with its CI over the realizations."""
    lines = []
    slowest = df["inertial"].min()
    dampings = sorted(df["damping"].unique())
    for name, g in groups(df):
        gaps = damping_gaps(g)
        if gaps:
            (i_first, first), (i_last, last) = gaps[0], gaps[-1]
            change = paired_difference(last.abs().to_numpy(), first.abs().to_numpy())
            verdict = ("narrows" if change.resolved and change.hi < 0 else "widens" if change.resolved and change.lo > 0
                       else "cannot be told to narrow or widen at this R")
            lines.append(f"- **{name}**: the damping gap (peak q at damping {dampings[-1]:g} against {dampings[0]:g}) is "
                         f"{pct(estimate(first))} at I = {i_first:g} and {pct(estimate(last))} at I = {i_last:g}: it "
                         f"{verdict} as loading slows (|gap| slowest − fastest, paired: {pct(change)}).")
        for c in dampings:
            trends = rate_trends(g, c)
            if trends:
                i_fast, i_slow, t = trends[-1]
                e = estimate(t)
                moving = e.resolved and not (e.lo <= 0 <= e.hi)
                lines.append(f"  At damping {c:g}, peak q changes by {pct(e)} per 3x slower loading between "
                             f"I = {i_fast:g} and {i_slow:g}" + (" (it is still moving)" if moving else
                                                                  " (no change resolved)") + ".")
    hardening = still_hardening(df)
    if hardening:
        lines.append(f"- {hardening}")
    base = df[(~df["lock"]) & (df["mu_r"] == 0)]
    if len(base):
        for name, g in groups(df):
            if name == "mu_r = 0":
                continue
            parts = []
            for c in dampings:
                a, b = peaks(g, inertial=slowest, damping=c), peaks(base, inertial=slowest, damping=c)
                if len(a) and len(b):
                    both = a.index.intersection(b.index)
                    parts.append(f"{pct(paired_difference(a[both].to_numpy(), b[both].to_numpy(), relative=True))} "
                                 f"at damping {c:g}")
            if parts:
                lines.append(f"- At the slowest rate (I = {slowest:g}), {name} moves peak q by {', '.join(parts)} "
                             f"against no rolling resistance (paired).")
    return lines


def page(df, preset, section):
    out = [f"# Rolling resistance and the hydrates' rate dependence ({preset} preset)", "",
           "*Generated by the workflow (`snakemake --cores 2 rolling_study`, rules rolling_table and rolling_figure); do not edit.*", "",
           f"The hydrate case {section['variant']} on {section['sample']}, loaded to {section['end_strain']:g} axial "
           + (f"strain (each run stops {section['stop_after_peak']:g} past its highest q: the page reads peak q, and a "
              "stopped run is the full run's prefix bit for bit) " if section.get("stop_after_peak") else "strain ")
           + f"at inertial numbers {', '.join(f'{x:g}' for x in sorted(section['inertial'], reverse=True))}, "
           f"with rolling friction mu_r = {', '.join(f'{x:g}' for x in section['rolling_friction'])} on every contact "
           "(both materials; a contact uses the smaller coefficient, so a value on the hydrates alone would not act "
           "on their contacts with sand) and local damping "
           f"{', '.join(f'{x:g}' for x in section['damping'])}"
           + (", beside the rotation lock of Fig. 11 (hydrates translate only) at the same rates and damping." if
              section.get("lock") else "."), "",
           "The rolling spring is the EPSD type (effect `rolling_resistance`, docs/modelling-choices.md): "
           "k_r = 2.25 k_n mu_r^2 R*^2 (its default stiffness), moment capped at mu_r R* F_n, no viscous part.", "",
           "## What the numbers show", ""]
    out += findings(df)
    R = int(df["realization"].nunique())
    out += ["", f"## Every run (mean over R = {R} realization{'s' if R != 1 else ''}, ± the 95 % CI's half-width)", "",
            "| I | damping | rolling | peak q [MPa] | eps_a at peak | eps_a at end | q at end [MPa] | max dilatancy | "
            "wall [s] |", "|---|---|---|---|---|---|---|---|---|"]
    keys = ["inertial", "damping", "lock", "mu_r"]
    runs = df.groupby("run", sort=False)
    order = df.drop_duplicates("run").sort_values(keys, ascending=[False, True, True, True])["run"]
    for run in order:
        g = runs.get_group(run)
        r = g.iloc[0]
        wall = "" if g["wall_s"].isna().all() else f"{g['wall_s'].mean():.0f}"
        out.append(f"| {r['inertial']:g} | {r['damping']:g} | {label(r)} | {estimate(g['peak_q_MPa']).pm(1, 4)} | "
                   f"{g['strain_at_peak'].mean():.4f} | {g['eps_a_end'].mean():.4f} | {g['q_end_MPa'].mean():.3f} | "
                   f"{g['max_dilatancy'].mean():.3f} | {wall} |")
    out += ["", figure_line(preset, "rolling_study"), ""]
    return "\n".join(out)


if __name__ == "__main__" and "snakemake" in globals():
    study_page.write(snakemake, table, page)  # noqa: F821
