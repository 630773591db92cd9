"""Fig. 9: Mohr circles of the peak states at several sigma3, per series (clean sand and
each k), with the least-squares Mohr-Coulomb envelope; phi and c printed."""
import math
import sys
from pathlib import Path

sys.path.insert(0, snakemake.scriptdir)  # noqa: F821  (shared style.py beside this script)
sys.path.insert(0, str(Path(snakemake.scriptdir).parent / "workflow" / "scripts"))  # noqa: F821  (the analyses)
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from style import COLORS, read_series, run_label, save  # noqa: E402
from triaxial_metrics import fit_mohr_coulomb, peak_principal_stresses  # noqa: E402

sm = snakemake  # noqa: F821
sys.stderr = open(sm.log[0], "w", buffering=1)  # warnings and tracebacks go to the rule's log
groups = {}
for path, label in zip(sm.input.series, sm.params.labels):
    variant = label.split("/")[-1]
    s1, s3 = peak_principal_stresses(read_series(path))
    groups.setdefault(variant, []).append((s1 / 1e6, s3 / 1e6))
n = len(groups)
cols = min(3, n)
rows = math.ceil(n / cols)
fig, axes = plt.subplots(rows, cols, figsize=(3.6 * cols, 3.6 * rows), squeeze=False)  # room for the legends below
theta = np.linspace(0, math.pi, 100)
for i, (variant, peaks) in enumerate(groups.items()):
    ax = axes[i // cols][i % cols]
    s1 = np.array([p[0] for p in peaks])
    s3 = np.array([p[1] for p in peaks])
    for j, (a1, a3) in enumerate(peaks):
        c, r = (a1 + a3) / 2, (a1 - a3) / 2
        ax.plot(c + r * np.cos(theta), r * np.sin(theta), color=COLORS[(2 * j) % len(COLORS)],
                label=rf"$\sigma_3$ = {a3:.2g} MPa")
    phi, coh = fit_mohr_coulomb(s1, s3)
    smax = float(np.max(s1)) * 1.05
    if not math.isnan(phi):
        sig = np.linspace(0, smax, 10)
        ax.plot(sig, coh + sig * math.tan(math.radians(phi)), "k--", lw=1,
                label=rf"envelope: $\phi$ = {phi:.1f}°, c = {coh * 1e3:.0f} kPa")
    ax.set_xlim(0, smax)
    ax.set_ylim(0, smax / 2)
    ax.set_aspect("equal")
    ax.set_xlabel(r"normal stress $\sigma$ [MPa]")
    ax.set_ylabel(r"shear stress $\tau$ [MPa]")
    ax.set_title(run_label(variant), fontsize=8)
    ax.legend(loc="upper center", bbox_to_anchor=(0.5, -0.3), fontsize=6, ncol=2)  # below, off the circles
for j in range(n, rows * cols):
    axes[j // cols][j % cols].axis("off")
save(fig, sm.output.png, sm.output.pdf, f"Fig. 9 ({sm.params.preset}): Mohr-Coulomb analysis of peak states")
