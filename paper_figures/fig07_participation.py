"""Fig. 7: 50 % participation with different (k, delta), on a 2 x 2 grid: (a) q, (b)
volumetric strain, (c) the CDFs with the delta giving P = 50 % for each k, (d) that delta
against k, ours (mean with its 95 % CI over realizations) beside the paper's."""
import re
import sys

sys.path.insert(0, snakemake.scriptdir)  # noqa: F821  (shared style.py beside this script)
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pandas as pd  # noqa: E402
from style import delta_from, groups_of, k_color, mean_with_band, panel_letters, run_label, save, stress_strain_panels, sys_path_for_stats, title, variant_k  # noqa: E402

sys_path_for_stats()
from ensemble_stats import estimate  # noqa: E402

sm = snakemake  # noqa: F821
sys.stderr = open(sm.log[0], "w", buffering=1)  # warnings and tracebacks go to the rule's log
spec = sm.params.spec
P = float(spec["participation"])
ks = [float(k) for k in spec["k"]]
deltas = {}
for path in sm.input.deltas:
    k = float(re.search(r"/k([0-9.]+)_p", path).group(1))
    deltas.setdefault(k, []).append(delta_from(path))
est = {k: estimate(v) for k, v in deltas.items()}
runs = [label for label, _ in groups_of(sm.input.series, sm.params.labels)]
names = [f"{run_label(l)}, δ = {est[variant_k(l)].mean:.3f}" for l in runs]
styles = [{"color": k_color(variant_k(l))} for l in runs]
fig, axes = plt.subplots(2, 2, figsize=(9, 6.8))
(a, b), (c, dk) = axes
stress_strain_panels(a, b, sm.input.series, sm.params.labels, styles, names)
b.legend(loc="upper left", fontsize=7)  # a 2 x 2 grid has no room right of (b)
cdfs = {}
for path in sm.input.alpha:
    k = float(re.search(r"/k([0-9.]+)\.alpha", path).group(1))
    cdfs.setdefault(k, []).append(pd.read_csv(path))
for k, frames in cdfs.items():
    mean_with_band(c, frames, "tan_alpha_hi", "cdf", k_color(k), label=f"CDF, k = {k:g}")
c.axhline(P, color="0.5", lw=0.8)
c.plot([est[k].mean for k in ks], [P] * len(ks), "o", color="k", label=f"ours: δ for P = {P:.0%}")
paper = spec.get("paper_delta", [])
if paper:
    c.plot(paper, [P] * len(paper), "x", color="r", ms=7, label=f"paper: δ for P = {P:.0%}")
c.set_xlim(0, 1.2)
c.set_xlabel(r"$\delta$ = tan α [-]")
c.set_ylabel("participation factor P [-]")
c.legend(loc="lower right", fontsize=7)
means = np.array([est[k].mean for k in ks])
half = np.array([est[k].half_width if est[k].resolved else 0.0 for k in ks])
dk.errorbar(ks, means, yerr=half, fmt="o-", color="k", capsize=3,
            label="ours (95 % CI)" if sm.params.realizations > 1 else "ours")
if paper:
    dk.plot(ks[: len(paper)], paper, "x--", color="r", label="paper")
dk.set_xlabel("hydrate size k [-]")
dk.set_ylabel(f"δ giving P = {P:.0%} [-]")
dk.legend(loc="upper left", fontsize=7)
panel_letters((a, b, c, dk))
save(fig, sm.output.png, sm.output.pdf,
     title(7, f"participation factor {P:.0%}", sm.params.preset, sm.params.realizations))
