"""The rolling-resistance study's table and page (Snakemake script; the functions are tested
by tests/workflow/test_rolling_study.py; the figure is paper_figures/rolling_study.py).

For every run: peak q, the axial strain at the peak, q at the end, the maximum dilatancy
rate and the wall time. Then, per rolling friction (and for the rotation lock):
  damping gap   (peak q at the larger damping - at the smaller) / their mean, per rate:
                a quasi-static answer does not depend on the damping, so the gap should
                close as loading slows;
  rate trend    the change of peak q per 3x slower loading between consecutive rates,
                (q_slow / q_fast)^(ln 3 / ln(I_fast / I_slow)) - 1.
The sentences of the page are written from these numbers, whichever way they go.
"""
import math
import sys
from pathlib import Path

import pandas as pd

sys.path.insert(0, snakemake.scriptdir if "snakemake" in globals() else str(Path(__file__).parent))  # noqa: F821
import rolling_plan  # noqa: E402
import run_times  # noqa: E402
import triaxial_metrics  # noqa: E402


def label(row):
    return "rotation locked" if row["lock"] else f"mu_r = {row['mu_r']:g}"


def table(runs, series, times):
    """One row per run: its settings, metrics and wall time [s] (NaN without a benchmark)."""
    rows = []
    for run, csv, tsv in zip(runs, series, times):
        r = rolling_plan.parse(run)
        curve = pd.read_csv(csv)
        m = triaxial_metrics.curve_metrics(curve)
        wall = float("nan")
        if tsv and Path(tsv).is_file():
            wall = run_times.whole_run(tsv)[0]  # all sittings of a resumed run
        q = curve["q"]
        rows.append({"run": run, "inertial": r["inertial"], "damping": r["damping"],
                     "mu_r": float("nan") if r["lock"] else r["mu_r"], "lock": r["lock"],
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


def damping_gaps(g):
    """Per rate (fastest first): (I, gap) with gap = (peak at max damping - at min) / mean."""
    out = []
    for inertial in sorted(g["inertial"].unique(), reverse=True):
        at = g[g["inertial"] == inertial].set_index("damping")["peak_q_MPa"]
        lo, hi = at.index.min(), at.index.max()
        if lo == hi:
            continue
        out.append((inertial, (at[hi] - at[lo]) / (0.5 * (at[hi] + at[lo]))))
    return out


def rate_trends(g, damping):
    """Per pair of consecutive rates at one damping: (I_fast, I_slow, change per 3x slower)."""
    at = g[g["damping"] == damping].set_index("inertial")["peak_q_MPa"].sort_index(ascending=False)
    out = []
    for (i_fast, q_fast), (i_slow, q_slow) in zip(at.items(), list(at.items())[1:]):
        out.append((i_fast, i_slow, (q_slow / q_fast) ** (math.log(3) / math.log(i_fast / i_slow)) - 1))
    return out


def pct(x):
    return f"{100 * x:+.1f} %"


def findings(df):
    """Plain sentences from the numbers."""
    lines = []
    slowest = df["inertial"].min()
    dampings = sorted(df["damping"].unique())
    for name, g in groups(df):
        gaps = damping_gaps(g)
        if gaps:
            first, last = gaps[0], gaps[-1]
            change = abs(last[1]) - abs(first[1])  # by more than a percentage point, or not at all
            verdict = "narrows" if change < -0.01 else "widens" if change > 0.01 else "does not narrow"
            lines.append(f"- **{name}**: the damping gap (peak q at damping {dampings[-1]:g} against {dampings[0]:g}) is "
                         f"{pct(first[1])} at I = {first[0]:g} and {pct(last[1])} at I = {last[0]:g}: it "
                         f"{verdict} as loading slows.")
        for c in dampings:
            trends = rate_trends(g, c)
            if trends:
                last = trends[-1]
                stops = abs(last[2]) < 0.01
                lines.append(f"  At damping {c:g}, peak q changes by {pct(last[2])} per 3x slower loading between "
                             f"I = {last[0]:g} and {last[1]:g}" + (" (within 1 %: it has stopped falling)" if stops else
                                                                   " (it has not stopped moving)") + ".")
    at_end = df[df["strain_at_peak"] >= df["eps_a_end"] - 1e-9]
    if len(at_end):
        lines.append(f"- {len(at_end)} of {len(df)} runs still harden at the end of the run "
                     f"({', '.join(at_end['run'])}): their peak q is q at the end strain, a lower bound.")
    base = df[(~df["lock"]) & (df["mu_r"] == 0) & (df["inertial"] == slowest)]
    if len(base):
        ref = base.set_index("damping")["peak_q_MPa"]
        for name, g in groups(df):
            if name == "mu_r = 0":
                continue
            at = g[g["inertial"] == slowest].set_index("damping")["peak_q_MPa"]
            parts = [f"{pct(at[c] / ref[c] - 1)} at damping {c:g}" for c in dampings if c in at and c in ref]
            if parts:
                lines.append(f"- At the slowest rate (I = {slowest:g}), {name} moves peak q by {', '.join(parts)} "
                             f"against no rolling resistance.")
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
    out += ["", "## Every run", "", "| I | damping | rolling | peak q [MPa] | eps_a at peak | eps_a at end | q at end [MPa] | "
            "max dilatancy | wall [s] |", "|---|---|---|---|---|---|---|---|---|"]
    for _, r in df.sort_values(["inertial", "damping", "lock", "mu_r"], ascending=[False, True, True, True]).iterrows():
        wall = "" if math.isnan(r["wall_s"]) else f"{r['wall_s']:.0f}"
        out.append(f"| {r['inertial']:g} | {r['damping']:g} | {label(r)} | {r['peak_q_MPa']:.3f} | "
                   f"{r['strain_at_peak']:.4f} | {r['eps_a_end']:.4f} | {r['q_end_MPa']:.3f} | {r['max_dilatancy']:.3f} | {wall} |")
    out += ["", "![peak q against the loading rate](img/rolling_study.png)" if preset == "paper" else
            f"Figure: `results/{preset}/figures/rolling_study.png`.", ""]
    return "\n".join(out)


if __name__ == "__main__" and "snakemake" in globals():
    sm = snakemake  # noqa: F821
    df = table(sm.params.runs, list(sm.input.series), list(sm.input.times))
    df.to_csv(sm.output.csv, index=False)
    Path(sm.output.md).write_text(page(df, sm.params.preset, sm.params.section) + "\n")
