"""Accuracy-cost figures (not a paper figure; issue 7): (1) error against wall time, one
panel per metric, one line per knob, log axes, one marker and line style per case; (2) the
per-stage wall-time breakdown of each case's default run."""
import math
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
sys.path.insert(0, str(Path(__file__).resolve().parent.parent / "workflow" / "scripts"))
from style import plt, save  # noqa: E402
import numpy as np  # noqa: E402
import pandas as pd  # noqa: E402
from accuracy_cost import LABEL, METRICS, RELATIVE, read_timing  # noqa: E402
from accuracy_plan import KNOBS  # noqa: E402

KNOB_COLORS = dict(zip(KNOBS, plt.cm.tab10(np.arange(len(KNOBS)))))
CASE_MARKERS = ["o", "s", "^", "D"]
CASE_LINES = ["-", "--", ":", "-."]
LINEAR = 1e-3  # the symmetric-log axis is linear inside +-LINEAR (errors of exactly 0 sit on the axis)


def error_panels(table, cases, png, pdf, preset):
    """Signed paired error (mean, with its 95 % CI as a bar) against mean wall time."""
    fig, axes = plt.subplots(2, 3, figsize=(11, 6.5))
    for ax, m in zip(axes.flat, METRICS):
        for ci, case in enumerate(cases):
            for knob, g in table[table["case"] == case].groupby("knob", sort=False):
                g = g.sort_values("wall_s")
                e = g[f"err_{m}"].to_numpy(dtype=float)
                lo = np.nan_to_num(e - g[f"err_{m}_lo"].to_numpy(dtype=float))
                hi = np.nan_to_num(g[f"err_{m}_hi"].to_numpy(dtype=float) - e)
                ax.errorbar(g["wall_s"], e, yerr=[lo, hi], marker=CASE_MARKERS[ci % 4], ms=4, capsize=2,
                            color=KNOB_COLORS[knob], ls=CASE_LINES[ci % 4], label=f"{knob} ({case})")
        ax.set_xscale("log")
        ax.set_yscale("symlog", linthresh=LINEAR)
        ax.axhline(0, color="0.6", lw=0.6)
        ax.set_xlabel("wall time [s] (mean over realizations)")
        ax.set_ylabel(("relative" if m in RELATIVE else "absolute") + " error, paired")
        ax.set_title(LABEL[m])
    axes.flat[0].legend(ncol=2, fontsize=6)
    fig.suptitle(f"What accuracy costs in time ({preset}): paired error against each sweep's reference, "
                 f"95 % CI over realizations (linear within ±{LINEAR:g})")
    fig.tight_layout()
    save(fig, png, pdf)


def stage_panel(timings, cases, png, pdf, preset):
    fig, ax = plt.subplots(figsize=(7, 3.2))
    for ci, (case, path) in enumerate(zip(cases, timings)):
        stages, info = read_timing(path)
        total = stages.pop("total")
        left = 0.0
        for k, (name, sec) in enumerate(stages.items()):
            ax.barh(ci, sec / total, left=left, color=plt.cm.tab20(k % 20), edgecolor="w",
                    label=name if ci == 0 else None)
            if sec / total > 0.06:
                ax.text(left + 0.5 * sec / total, ci, f"{100 * sec / total:.0f}%", ha="center", va="center", fontsize=7)
            left += sec / total
        ax.text(1.01, ci, f"{total:.3g} s, {info['particles']:.0f} particles,\n{info['steps']:.3g} steps, "
                f"{info['threads']:.0f} thr", va="center", fontsize=7)
    ax.set_yticks(range(len(cases)), [f"{c}\n(default)" for c in cases])
    ax.set_xlim(0, 1)
    ax.set_xlabel("share of wall time")
    ax.legend(ncol=4, fontsize=6, loc="upper center", bbox_to_anchor=(0.5, -0.3))
    ax.set_title(f"Per-stage wall time of the default runs ({preset})")
    fig.tight_layout()
    save(fig, png, pdf)


if "snakemake" in globals():
    sm = snakemake  # noqa: F821
    sys.stderr = open(sm.log[0], "w", buffering=1)  # warnings and tracebacks go to the rule's log
    table = pd.read_csv(sm.input.table)
    error_panels(table, sm.params.cases, sm.output.png, sm.output.pdf, sm.params.preset)
    stage_panel(sm.input.timing, sm.params.cases, sm.output.stages_png, sm.output.stages_pdf, sm.params.preset)
