"""Fig. 9: Mohr circles of the peak states at several sigma3, one panel per series (clean
sand and each k): the circles of the mean peak state over realizations, the Mohr-Coulomb
envelope of each realization's peak states (phi and c as mean [95 % CI] in the panel's
title, the mean envelope drawn); a last panel puts every series' envelope near the origin,
with the CI of its intercept c, where the circles at low sigma3 crowd."""
import math
import sys
from pathlib import Path

sys.path.insert(0, snakemake.scriptdir)  # noqa: F821  (shared style.py beside this script)
sys.path.insert(0, str(Path(snakemake.scriptdir).parent / "workflow" / "scripts"))  # noqa: F821  (the analyses)
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from ensemble_stats import estimate  # noqa: E402
from paper_vs_ours import mohr_coulomb_fits  # noqa: E402
from style import read_series, run_label, save, title, variant_k, k_color  # noqa: E402
from triaxial_metrics import peak_principal_stresses  # noqa: E402

sm = snakemake  # noqa: F821
sys.stderr = open(sm.log[0], "w", buffering=1)  # warnings and tracebacks go to the rule's log
labels = [f"r{r}/{l}" for l, r in zip(sm.params.labels, sm.params.realization_of)]
frames = {path: read_series(path) for path in sm.input.series}  # each series read once
fits = mohr_coulomb_fits(sm.input.series, labels, read=frames.__getitem__)
peaks = {}  # variant -> sigma3 level -> [(s1, s3) per realization]
for path, label in zip(sm.input.series, sm.params.labels):
    sample, variant = label.split("/")
    peaks.setdefault(variant, {}).setdefault(sample, []).append(peak_principal_stresses(frames[path]))
variants = list(peaks)
n = len(variants) + 1
cols = min(3, n)
rows = math.ceil(n / cols)
fig, axes = plt.subplots(rows, cols, figsize=(3.8 * cols, 3.5 * rows), squeeze=False)
theta = np.linspace(0, math.pi, 100)
levels = sorted({s for v in peaks.values() for s in v}, key=lambda s: float(s.rsplit("_", 1)[1][:-3]))
circle_colors = plt.cm.cividis(np.linspace(0.0, 0.85, max(2, len(levels))))
envelope = {}
for i, variant in enumerate(variants):
    ax = axes[i // cols][i % cols]
    s1_max = 0.0
    for sample, states in peaks[variant].items():
        a1 = float(np.mean([s[0] for s in states])) / 1e6
        a3 = float(np.mean([s[1] for s in states])) / 1e6
        c, r = (a1 + a3) / 2, (a1 - a3) / 2
        ax.plot(c + r * np.cos(theta), r * np.sin(theta), color=circle_colors[levels.index(sample)],
                label=rf"$\sigma_3$ = {a3:.2g} MPa" if i == 0 else None)
        s1_max = max(s1_max, a1)
    phi = estimate([f[0] for f in fits[variant].values()])
    coh = estimate([f[1] for f in fits[variant].values()])
    envelope[variant] = (phi, coh)
    smax = s1_max * 1.05
    if math.isfinite(phi.mean):
        sig = np.linspace(0, smax, 10)
        ax.plot(sig, coh.mean / 1e6 + sig * math.tan(math.radians(phi.mean)), "k--", lw=1)
    ax.set_xlim(0, smax)
    ax.set_ylim(0, smax / 2)
    ax.set_aspect("equal")
    ax.set_xlabel(r"normal stress $\sigma$ [MPa]")
    ax.set_ylabel(r"shear stress $\tau$ [MPa]")
    ax.set_title(f"{run_label(variant)}\nφ = {phi.text(1, 3, '°')}, c = {coh.text(1e-3, 3, 'kPa')}", fontsize=8)
# The envelopes near the origin: where c shows, with the CI of each intercept at sigma = 0.
ax = axes[(n - 1) // cols][(n - 1) % cols]
zoom = 1.5
for j, (variant, (phi, coh)) in enumerate(envelope.items()):
    if not math.isfinite(phi.mean):
        continue
    k = variant_k(variant)
    color = "k" if k is None else k_color(k)
    sig = np.linspace(0, zoom, 10)
    ax.plot(sig, coh.mean / 1e6 + sig * math.tan(math.radians(phi.mean)), color=color, label=run_label(variant))
    if coh.resolved:
        x = 0.02 * (j + 1)
        ax.errorbar([x], [coh.mean / 1e6], yerr=[[coh.mean / 1e6 - coh.lo / 1e6], [coh.hi / 1e6 - coh.mean / 1e6]],
                    fmt="o", ms=3, color=color, capsize=2)
ax.axhline(0, color="0.5", lw=0.8)
ax.set_xlim(0, zoom)
ax.set_xlabel(r"normal stress $\sigma$ [MPa]")
ax.set_ylabel(r"shear stress $\tau$ [MPa]")
ax.set_title("envelopes near the origin\n(points: c with its 95 % CI)", fontsize=8)
ax.legend(loc="upper left", fontsize=7)
for j in range(n, rows * cols):
    axes[j // cols][j % cols].axis("off")
handles, names = axes[0][0].get_legend_handles_labels()  # the sigma3 levels: one colour each, in every panel
fig.legend(handles, names, loc="lower center", ncol=len(levels), fontsize=8, bbox_to_anchor=(0.5, 0.0))
save(fig, sm.output.png, sm.output.pdf,
     title(9, "Mohr–Coulomb analysis of peak states", sm.params.preset, sm.params.realizations), bottom=0.06)
