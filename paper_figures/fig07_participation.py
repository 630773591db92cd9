"""Fig. 7: 50 % participation with different (k, delta): (a) q, (b) volumetric strain,
(c) the CDFs with the delta giving P = 50 % for each k, (d) that delta against k, ours
beside the paper's (a panel of its own: an inset in (c) covered the CDFs)."""
import sys

sys.path.insert(0, snakemake.scriptdir)  # noqa: F821  (shared style.py beside this script)
import matplotlib.pyplot as plt  # noqa: E402
import pandas as pd  # noqa: E402
from style import COLORS, delta_from, legend_right, panel_letters, run_label, save, stress_strain_panels  # noqa: E402

sm = snakemake  # noqa: F821
sys.stderr = open(sm.log[0], "w", buffering=1)  # warnings and tracebacks go to the rule's log
spec = sm.params.spec
ks = [float(k) for k in spec["k"]]
deltas = [delta_from(p) for p in sm.input.deltas]
labels = [f"{run_label(l)}, δ = {d:.3f}" for l, d in zip(sm.params.labels, deltas)]
fig, (a, b, c, dk) = plt.subplots(1, 4, figsize=(16, 3.6))
stress_strain_panels(a, b, sm.input.series, labels)
P = float(spec["participation"])
for i, (path, k) in enumerate(zip(sm.input.alpha, ks)):
    d = pd.read_csv(path)
    c.plot(d["tan_alpha_hi"], d["cdf"], color=COLORS[2 * i], label=f"CDF, k = {k:g}")
c.axhline(P, color="0.5", lw=0.8)
c.plot(deltas, [P] * len(deltas), "o", color="k", label=f"ours: δ for P = {P:.0%}")
paper = spec.get("paper_delta", [])
if paper:
    c.plot(paper, [P] * len(paper), "x", color="r", ms=7, label="paper: δ for P = 50 %")
dk.plot(ks, deltas, "o-", color="k", label="ours")
if paper:
    dk.plot(ks[: len(paper)], paper, "x--", color="r", label="paper")
dk.set_xlabel("hydrate size k [-]")
dk.set_ylabel(f"δ giving P = {P:.0%} [-]")
dk.legend(loc="upper left")
c.set_xlim(0, 1.2)
c.set_xlabel(r"$\delta$ = tan α [-]")
c.set_ylabel("participation factor P [-]")
legend_right(c)  # inside it covered the steepest CDF
panel_letters((a, b, c, dk))
save(fig, sm.output.png, sm.output.pdf, f"Fig. 7 ({sm.params.preset}): participation factor {P:.0%}")
