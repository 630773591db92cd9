"""The quasi-static study's figure (not a paper figure): peak q (mean over the
realizations, with its 95 % CI) against the inertial number, one colour per damping law
and one marker and line style per hydrate mass scaling, with each group's fit q0 + a I^b drawn
through its mean and q0* as a band. Reads the table quasi_static.csv that
workflow/scripts/quasi_static.py writes."""
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
sys.path.insert(0, str(Path(__file__).resolve().parent.parent / "workflow" / "scripts"))
from style import peak_against_rate_axes, plt, save  # noqa: E402
import numpy as np  # noqa: E402
import pandas as pd  # noqa: E402
from ensemble_stats import estimate  # noqa: E402
from quasi_static import common_exponent, fits, limit  # noqa: E402

LINE_STYLES = ["-", "--", ":", "-."]
MARKERS = ["o", "s", "^", "D"]


def figure(df, png, pdf, preset, section):
    fig, ax = plt.subplots(figsize=(6.4, 5.4))
    laws = list(dict.fromkeys(df["law"]))
    masses = sorted(df["mass"].unique(), key=lambda m: (m != section["mass_scaling"], m))
    b = common_exponent(df)
    fitted = fits(df, b)
    for k, law in enumerate(laws):
        for m, ls, marker in zip(masses, LINE_STYLES, MARKERS):
            at = df[(df["law"] == law) & np.isclose(df["mass"], m)].groupby("inertial")["peak_q_MPa"]
            if not len(at):
                continue
            rates = sorted(at.groups)
            est = [estimate(at.get_group(i)) for i in rates]
            half = [e.half_width if e.resolved else 0.0 for e in est]
            ax.errorbar(rates, [e.mean for e in est], yerr=half, fmt=marker, capsize=2, color=f"C{k}",
                        label=f"{law}, hydrate mass x{m:g}")
            f = fitted.get((law, m))
            if f is not None and len(f):
                grid = np.geomspace(min(rates), max(rates), 40)
                ax.plot(grid, f["q0"].mean() + f["a"].mean() * grid ** b, ls, color=f"C{k}", lw=1)
    q0 = limit(fitted)
    if len(q0):
        e = estimate(q0.to_numpy())
        lo, hi = (e.lo, e.hi) if e.resolved else (e.mean, e.mean)
        ax.axhspan(lo, hi, color="0.85", zorder=0, label=f"q0* (fit's limit, b = {b:g})")
        ax.axhline(e.mean, color="0.5", lw=0.8, zorder=0)
    peak_against_rate_axes(ax, df["inertial"].unique(), int(df["realization"].nunique()))
    save(fig, png, pdf, title=f"The hydrate answer against the loading rate ({preset} preset)")


if __name__ == "__main__" and "snakemake" in globals():
    sm = snakemake  # noqa: F821
    figure(pd.read_csv(sm.input.table), sm.output.png, sm.output.pdf, sm.params.preset, sm.params.section)
