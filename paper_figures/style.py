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


def read_series(path):
    d = pd.read_csv(path)
    d["eps_a_pct"] = 100 * d["eps_a"]
    d["eps_v_pct"] = 100 * d["eps_v"]
    d["q_mpa"] = d["q"] / 1e6
    return d


def stress_strain_panels(ax_q, ax_v, series, labels, styles=None):
    """(a) q vs axial strain, (b) volumetric vs axial strain (compression positive)."""
    palette = plt.cm.viridis(np.linspace(0.0, 0.85, max(2, len(series))))
    for k, (path, label) in enumerate(zip(series, labels)):
        d = read_series(path)
        st = dict(styles[k]) if styles else {}
        st.setdefault("color", "k" if "clean" in label else palette[k])
        ax_q.plot(d["eps_a_pct"], d["q_mpa"], label=label, **st)
        ax_v.plot(d["eps_a_pct"], d["eps_v_pct"], label=label, **st)
    ax_q.set_xlabel(r"axial strain $\varepsilon_a$ [%]")
    ax_q.set_ylabel(r"deviatoric stress $q$ [MPa]")
    ax_v.set_xlabel(r"axial strain $\varepsilon_a$ [%]")
    ax_v.set_ylabel(r"$\varepsilon_v$ [%] (compression +)")
    # One legend for both panels, right of (b): inside, "best" avoids the data's points but
    # not the lines between them, and at smoke scale (few records) it covered curves.
    legend_right(ax_v)


def legend_right(ax):
    """The axis' legend beside it, off the data (tight_layout makes room)."""
    ax.legend(loc="center left", bbox_to_anchor=(1.02, 0.5))


def panel_letters(axes):
    for letter, ax in zip("abcdefgh", axes):
        ax.set_title(f"({letter})", loc="left", fontsize=9)


def save(fig, png, pdf, title=None):
    if title:
        fig.suptitle(title, fontsize=9)
    fig.tight_layout()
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

