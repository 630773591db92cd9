"""Fig. 10: the Fig. 8 comparison (50 % participation with and without pore-filling
hydrates) on clumped sand (88 % of spheres in two-sphere clumps, n = 0.45), clean
clumped sand for reference; mean over realizations with a +-1 sd band."""
import sys

sys.path.insert(0, snakemake.scriptdir)  # noqa: F821  (shared style.py beside this script)
import matplotlib.pyplot as plt  # noqa: E402
from style import groups_of, k_color, panel_letters, run_label, save, stress_strain_panels, title, variant_k  # noqa: E402

sm = snakemake  # noqa: F821
sys.stderr = open(sm.log[0], "w", buffering=1)  # warnings and tracebacks go to the rule's log
runs = [label for label, _ in groups_of(sm.input.series, sm.params.labels)]
styles = [{"color": "k"} if variant_k(l) is None else
          {"color": k_color(variant_k(l)), "linestyle": "--" if l.endswith("_pf0") else "-"} for l in runs]
fig, (a, b) = plt.subplots(1, 2, figsize=(9, 3.6))
stress_strain_panels(a, b, sm.input.series, sm.params.labels, styles, [run_label(l) for l in runs])
panel_letters((a, b))
save(fig, sm.output.png, sm.output.pdf,
     title(10, "clumped sand, with (solid) and without (dashed) pore-filling hydrates", sm.params.preset,
           sm.params.realizations))
