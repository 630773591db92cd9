"""Fig. 8: the Fig. 7 samples with (solid) and without (dashed) pore-filling hydrates;
mean over realizations with a +-1 sd band."""
import sys

sys.path.insert(0, snakemake.scriptdir)  # noqa: F821  (shared style.py beside this script)
import matplotlib.pyplot as plt  # noqa: E402
from style import groups_of, k_color, panel_letters, run_label, save, stress_strain_panels, title, variant_k  # noqa: E402

sm = snakemake  # noqa: F821
sys.stderr = open(sm.log[0], "w", buffering=1)  # warnings and tracebacks go to the rule's log
runs = [label for label, _ in groups_of(sm.input.series, sm.params.labels)]
styles = [{"color": k_color(variant_k(l)), "linestyle": "--" if l.endswith("_pf0") else "-"} for l in runs]
fig, (a, b) = plt.subplots(1, 2, figsize=(9, 3.6))
stress_strain_panels(a, b, sm.input.series, sm.params.labels, styles, [run_label(l) for l in runs])
panel_letters((a, b))
save(fig, sm.output.png, sm.output.pdf,
     title(8, "with (solid) and without (dashed) pore-filling hydrates", sm.params.preset, sm.params.realizations))
