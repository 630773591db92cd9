"""The rolling-resistance study's figure (not a paper figure): peak q (mean over the
realizations, with its 95 % CI) against the inertial number, one colour per rolling
friction (and the rotation lock), one line style per local damping. Reads the table rolling_study.csv that workflow/scripts/rolling_study.py
writes."""
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
sys.path.insert(0, str(Path(__file__).resolve().parent.parent / "workflow" / "scripts"))
from style import peak_against_rate_axes, plt, save  # noqa: E402
import pandas as pd  # noqa: E402
from ensemble_stats import estimate  # noqa: E402
from rolling_study import groups  # noqa: E402

LINE_STYLES = ["--", "-", ":", "-."]


def figure(df, png, pdf, preset):
    fig, ax = plt.subplots(figsize=(6.4, 5.2))
    dampings = sorted(df["damping"].unique())
    for k, (name, g) in enumerate(groups(df)):
        for c, ls in zip(dampings, LINE_STYLES):
            at = g[g["damping"] == c].groupby("inertial")["peak_q_MPa"]
            rates = sorted(at.groups)
            est = [estimate(at.get_group(i)) for i in rates]
            half = [e.half_width if e.resolved else 0.0 for e in est]
            ax.errorbar(rates, [e.mean for e in est], yerr=half, fmt=ls, marker="o", capsize=2, color=f"C{k}",
                        label=f"{name}, damping {c:g}")
    peak_against_rate_axes(ax, df["inertial"].unique(), int(df["realization"].nunique()))
    save(fig, png, pdf, title=f"Rolling resistance and the loading rate ({preset} preset)")


if __name__ == "__main__" and "snakemake" in globals():
    sm = snakemake  # noqa: F821
    figure(pd.read_csv(sm.input.table), sm.output.png, sm.output.pdf, sm.params.preset)
