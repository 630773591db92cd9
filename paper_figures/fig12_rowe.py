"""Fig. 12: Rowe stress-dilatancy of the 50 % participation clumped samples, (a) with and
(b) without pore-filling hydrates: sigma1/sigma3 against D = 1 - d eps_v / d eps_a over
the hardening part (up to peak q), every realization's points (a colour per k); one
least-squares line per realization through its runs' points, the mean line drawn, slope
K, phi_cs = 2 atan(sqrt(K)) - 90 deg and the intercept as mean [95 % CI] (a line through
the origin means no true cohesion)."""
import sys
from pathlib import Path

sys.path.insert(0, snakemake.scriptdir)  # noqa: F821  (shared style.py beside this script)
sys.path.insert(0, str(Path(snakemake.scriptdir).parent / "workflow" / "scripts"))  # noqa: F821  (the analyses)
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from ensemble_stats import estimate  # noqa: E402
from style import k_color, panel_letters, read_series, run_label, save, title, variant_k  # noqa: E402
from triaxial_metrics import fit_rowe, rowe_points  # noqa: E402

sm = snakemake  # noqa: F821
sys.stderr = open(sm.log[0], "w", buffering=1)  # warnings and tracebacks go to the rule's log
fig, axes = plt.subplots(1, 2, figsize=(9, 3.8))
groups = {False: axes[0], True: axes[1]}
for ax in axes:
    ax.set_xlabel(r"$1 - d\varepsilon_v/d\varepsilon_a$ [-]")
    ax.set_ylabel(r"$\sigma_1/\sigma_3$ [-]")
points = {False: {}, True: {}}  # pf0 -> realization -> (D, R)
labelled = set()
for path, label, r in zip(sm.input.series, sm.params.labels, sm.params.realization_of):
    pf0 = label.endswith("_pf0")
    D, R = rowe_points(read_series(path))
    name = run_label(label)
    groups[pf0].plot(D, R, "o", ms=2.5, alpha=0.7, color=k_color(variant_k(label)),
                     label=name if name not in labelled else None)
    labelled.add(name)
    g = points[pf0].setdefault(r, ([], []))
    g[0].extend(D)
    g[1].extend(R)
for pf0, ax in groups.items():
    fits = [fit_rowe(D, R) for D, R in points[pf0].values() if len(D) >= 2]
    if fits:
        K = estimate([f[0] for f in fits])
        b = estimate([f[1] for f in fits])
        phi = estimate([f[2] for f in fits])
        xmax = max(max(D) for D, _ in points[pf0].values()) * 1.05
        x = np.linspace(0, xmax, 10)
        ax.plot(x, K.mean * x + b.mean, "k--", lw=1,
                label=f"fit: K = {K.text()}\n$\\phi_{{cs}}$ = {phi.text(1, 3, '°')}, intercept = {b.text()}")
    ax.set_xlim(left=0)
    ax.set_ylim(bottom=0)
    ax.legend(loc="upper left", fontsize=7)
panel_letters(axes)
save(fig, sm.output.png, sm.output.pdf,
     title(12, "Rowe stress-dilatancy, clumped sand, P = 50 %", sm.params.preset, sm.params.realizations))
