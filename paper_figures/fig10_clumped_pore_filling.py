"""Fig. 10: the Fig. 8 comparison (50 % participation with and without pore-filling
hydrates) on clumped sand (88 % of spheres in two-sphere clumps, n = 0.45), clean
clumped sand for reference."""
import sys

sys.path.insert(0, snakemake.scriptdir)  # noqa: F821  (shared style.py beside this script)
import matplotlib.pyplot as plt  # noqa: E402
from style import COLORS, panel_letters, run_label, save, stress_strain_panels  # noqa: E402

sm = snakemake  # noqa: F821
sys.stderr = open(sm.log[0], "w", buffering=1)  # warnings and tracebacks go to the rule's log
styles = []
for i, label in enumerate(sm.params.labels):
    if label.endswith("/clean"):
        styles.append({"color": "k"})
    else:
        styles.append({"color": COLORS[2 * ((i - 1) // 2)], "linestyle": "--" if label.endswith("_pf0") else "-"})
fig, (a, b) = plt.subplots(1, 2, figsize=(8, 3.4))
stress_strain_panels(a, b, sm.input.series, [run_label(l) for l in sm.params.labels], styles)
panel_letters((a, b))
save(fig, sm.output.png, sm.output.pdf,
     f"Fig. 10 ({sm.params.preset}): clumped sand, with and without pore-filling hydrates")
