"""Fig. 12: Rowe stress-dilatancy of the 50 % participation clumped samples, (a) with and
(b) without pore-filling hydrates: sigma1/sigma3 against D = 1 - d eps_v / d eps_a over
the hardening part (up to peak q), with the least-squares line; slope K, phi_cs =
2 atan(sqrt(K)) - 90 deg and the intercept printed (a line through the origin means no
true cohesion)."""
import sys
from pathlib import Path

sys.path.insert(0, snakemake.scriptdir)  # noqa: F821  (shared style.py beside this script)
sys.path.insert(0, str(Path(snakemake.scriptdir).parent / "workflow" / "scripts"))  # noqa: F821  (the analyses)
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from style import COLORS, panel_letters, read_series, run_label, save  # noqa: E402
from triaxial_metrics import fit_rowe, rowe_points  # noqa: E402

sm = snakemake  # noqa: F821
sys.stderr = open(sm.log[0], "w", buffering=1)  # warnings and tracebacks go to the rule's log
fig, axes = plt.subplots(1, 2, figsize=(8, 3.6))
groups = {False: axes[0], True: axes[1]}
for ax in axes:
    ax.set_xlabel(r"$1 - d\varepsilon_v/d\varepsilon_a$ [-]")
    ax.set_ylabel(r"$\sigma_1/\sigma_3$ [-]")
xs = {False: [], True: []}
ys = {False: [], True: []}
for i, (path, label) in enumerate(zip(sm.input.series, sm.params.labels)):
    pf0 = label.endswith("_pf0")
    D, R = rowe_points(read_series(path))
    groups[pf0].plot(D, R, "o", ms=3, color=COLORS[2 * (i // 2)], label=run_label(label))
    xs[pf0] += list(D)
    ys[pf0] += list(R)
for pf0, ax in groups.items():
    if len(xs[pf0]) >= 2:
        K, c, phi = fit_rowe(xs[pf0], ys[pf0])
        x = np.linspace(0, max(xs[pf0]) * 1.05, 10)
        ax.plot(x, K * x + c, "k--", lw=1, label=rf"fit: K = {K:.2f}, $\phi_{{cs}}$ = {phi:.1f}°, intercept = {c:.2f}")
    ax.set_xlim(left=0)
    ax.set_ylim(bottom=0)
    ax.legend(loc="upper left", fontsize=6)
panel_letters(axes)
save(fig, sm.output.png, sm.output.pdf, f"Fig. 12 ({sm.params.preset}): Rowe stress-dilatancy, clumped sand, P = 50 %")
