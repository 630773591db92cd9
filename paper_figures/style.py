"""Shared figure style and helpers for the paper figures (run by Snakemake's script:).

Byte-stable output: Agg backend, fixed hash salt, no creation dates in PDF/PNG metadata.
"""
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pandas as pd  # noqa: E402

plt.rcParams.update({
    "figure.dpi": 110,
    "savefig.dpi": 150,
    "font.size": 9,
    "axes.grid": True,
    "grid.alpha": 0.3,
    "legend.fontsize": 7,
    "legend.frameon": False,
    "lines.linewidth": 1.3,
    "svg.hashsalt": "hydem",
})

COLORS = plt.cm.viridis(np.linspace(0.0, 0.9, 8))
# A k keeps its colour in every figure (Figs. 4, 6-10, 12); the Okabe-Ito colours, which
# stay apart for colour-blind readers, in place of neighbouring viridis shades.
K_COLORS = {0.15: "#0072B2", 0.2: "#E69F00", 0.25: "#009E73", 0.3: "#CC79A7", 0.35: "#D55E00"}
# The hydrate friction delta of Fig. 5, ordered light to dark through distinct hues.
DELTA_COLORS = ["#56B4E9", "#009E73", "#F0C000", "#E69F00", "#D55E00", "#7F2704", "#882255", "#332288"]
BAND_ALPHA = 0.2


def k_color(k):
    k = round(float(k), 6)
    if k in K_COLORS:
        return K_COLORS[k]
    extra = plt.cm.tab10(np.linspace(0, 1, 10))
    return extra[int(round(k * 100)) % 10]


def variant_k(label):
    """k of a 'sample/k0.2_...' label (None for clean sand)."""
    v = label.split("/")[-1]
    return float(v.split("_")[0][1:]) if v.startswith("k") else None


def title(number, what, preset, realizations):
    """Says whose figure it is: hydem's, after the paper's figure, with its preset and R."""
    return (f"hydem ({preset} preset, R = {realizations} realization{'s' if realizations != 1 else ''}), "
            f"after the paper's Fig. {number}: {what}")


def mean_with_band(ax, frames, x, y, color, style="-", label=None):
    """The mean of column y over realizations' frames that share their x grid (the tan
    alpha bins of `hydem alpha`), with a +-1 sd band where there are several."""
    ys = np.array([f[y].to_numpy() for f in frames])
    mean = ys.mean(axis=0)
    if len(frames) > 1:
        sd = ys.std(axis=0, ddof=1)
        ax.fill_between(frames[0][x], mean - sd, mean + sd, color=color, alpha=BAND_ALPHA, lw=0)
    ax.plot(frames[0][x], mean, style, color=color, label=label)


def groups_of(series, labels):
    """[(label, [paths of its realizations])] in first-seen order (fig_runs lists each run's
    realizations together)."""
    out = {}
    for path, label in zip(series, labels):
        out.setdefault(label, []).append(path)
    return list(out.items())


def mean_of_metric(metric_files, labels, column):
    """label -> mean of one column of the runs' metric rows over realizations."""
    vals = {}
    for path, label in zip(metric_files, labels):
        vals.setdefault(label, []).append(float(pd.read_csv(path)[column].iloc[0]))
    return {k: float(np.mean(v)) for k, v in vals.items()}


def read_series(path):
    d = pd.read_csv(path)
    d["eps_a_pct"] = 100 * d["eps_a"]
    d["eps_v_pct"] = 100 * d["eps_v"]
    d["q_mpa"] = d["q"] / 1e6
    return d


def stress_strain_panels(ax_q, ax_v, series, labels, styles=None, shown_labels=None):
    """(a) q vs axial strain, (b) volumetric vs axial strain (compression positive). Each
    run is the mean curve over its realizations with a band of +-1 sd, realization 1
    drawn thin beneath it. `labels` has one entry per series (its run); `styles` and
    `shown_labels` one per run."""
    sys_path_for_stats()
    from ensemble_stats import mean_curve

    runs = groups_of(series, labels)
    palette = plt.cm.viridis(np.linspace(0.0, 0.85, max(2, len(runs))))
    banded = False
    for k, (label, paths) in enumerate(runs):
        curves = [read_series(p) for p in paths]
        st = dict(styles[k]) if styles else {}
        st.setdefault("color", "k" if "clean" in label else palette[k])
        name = shown_labels[k] if shown_labels else label
        m = mean_curve(curves, "eps_a_pct", ("q_mpa", "eps_v_pct"))
        for ax, col in ((ax_q, "q_mpa"), (ax_v, "eps_v_pct")):
            if len(curves) > 1:
                thin = curves[0]
                ax.plot(thin["eps_a_pct"], thin[col], color=st["color"], lw=0.5, alpha=0.6,
                        linestyle=st.get("linestyle", "-"))
                ax.fill_between(m["eps_a_pct"], m[col] - m[col + "_sd"], m[col] + m[col + "_sd"], color=st["color"],
                                alpha=BAND_ALPHA, lw=0)
                banded = True
            ax.plot(m["eps_a_pct"], m[col], label=name if ax is ax_v else None, **st)
    ax_q.set_xlabel(r"axial strain $\varepsilon_a$ [%]")
    ax_q.set_ylabel(r"deviatoric stress $q$ [MPa]")
    ax_v.set_xlabel(r"axial strain $\varepsilon_a$ [%]")
    ax_v.set_ylabel(r"$\varepsilon_v$ [%] (compression +)")
    if banded:
        ax_v.plot([], [], color="0.5", lw=6, alpha=BAND_ALPHA, label="band: ±1 sd over realizations")
        ax_v.plot([], [], color="0.5", lw=0.5, alpha=0.6, label="thin: realization 1")
    # One legend for both panels, right of (b): inside, "best" avoids the data's points but
    # not the lines between them, and at smoke scale (few records) it covered curves.
    legend_right(ax_v)


def sys_path_for_stats():
    """workflow/scripts (the statistics module) on the path."""
    import sys

    scripts = str(Path(__file__).resolve().parent.parent / "workflow" / "scripts")
    if scripts not in sys.path:
        sys.path.insert(0, scripts)


def legend_right(ax):
    """The axis' legend beside it, off the data (tight_layout makes room)."""
    ax.legend(loc="center left", bbox_to_anchor=(1.02, 0.5))


def peak_against_rate_axes(ax, rates, realizations):
    """The studies' peak-q-against-I axes: log I with the study's rates as ticks, slower
    loading to the left, and the legend below (inside, it would cover the curves)."""
    ax.set_xscale("log")
    rates = sorted(rates)
    ax.set_xticks(rates, [f"{x:g}" for x in rates])  # the study's rates, not decades
    ax.minorticks_off()
    ax.set_xlabel("inertial number I (slower loading to the left)")
    ax.set_ylabel(f"peak q [MPa], mean of R = {realizations}" + (" with its 95 % CI" if realizations > 1 else ""))
    ax.legend(ncol=2, fontsize="small", loc="upper center", bbox_to_anchor=(0.5, -0.16))


def panel_letters(axes):
    for letter, ax in zip("abcdefgh", axes):
        ax.set_title(f"({letter})", loc="left", fontsize=9)


def save(fig, png, pdf, title=None, bottom=0.0):
    """PNG and PDF without dates; `bottom`: the share of the height kept for a figure legend."""
    if title:
        fig.suptitle(title, fontsize=9)
    fig.tight_layout(rect=(0, bottom, 1, 1))
    Path(png).parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(png, metadata={"Software": None})
    fig.savefig(pdf, metadata={"CreationDate": None, "ModDate": None, "Producer": None, "Creator": None})
    plt.close(fig)


def run_label(label, metrics_like=None):
    """'loose_1MPa/k0.2_d0.3' -> 'k = 0.2, δ = 0.3'."""
    variant = label.split("/")[-1]
    if variant == "clean":
        return r"clean sand ($S_h$ = 0)"
    parts = variant.split("_")
    out = [f"k = {parts[0][1:]}"]
    for p in parts[1:]:
        if p == "pf0":
            out.append("0 % pore filling")
        elif p == "lock":
            out.append(r"hydrate rotation locked ($\omega$ = 0)")
        elif p.startswith("d"):
            out.append(rf"$\delta$ = {p[1:]}")
        elif p.startswith("p"):
            out.append(f"P = {float(p[1:]):.0%}")
    return ", ".join(out)


def delta_from(path):
    return float(Path(path).read_text().strip())

