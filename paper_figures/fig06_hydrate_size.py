"""Fig. 6: (a) q vs axial strain, (b) volumetric vs axial strain, for the hydrate size k at
one delta, with clean sand; mean over realizations with a +-1 sd band."""
import sys

sys.path.insert(0, snakemake.scriptdir)  # noqa: F821  (shared style.py beside this script)
import matplotlib.pyplot as plt  # noqa: E402
from style import groups_of, k_color, mean_of_metric, panel_letters, run_label, save, stress_strain_panels, title, variant_k  # noqa: E402

sm = snakemake  # noqa: F821
sys.stderr = open(sm.log[0], "w", buffering=1)  # warnings and tracebacks go to the rule's log
runs = [label for label, _ in groups_of(sm.input.series, sm.params.labels)]
sh = mean_of_metric(sm.input.metrics, sm.params.labels, "S_h")
styles = [{"color": "k"} if variant_k(l) is None else {"color": k_color(variant_k(l))} for l in runs]
names = [run_label(l) if variant_k(l) is None else f"{run_label(l)}, $S_h$ = {100 * sh[l]:.1f} %" for l in runs]
fig, (a, b) = plt.subplots(1, 2, figsize=(9, 3.6))
stress_strain_panels(a, b, sm.input.series, sm.params.labels, styles, names)
panel_letters((a, b))
save(fig, sm.output.png, sm.output.pdf,
     title(6, f"the hydrate size k ($\\delta$ = {sm.params.spec['delta']})", sm.params.preset, sm.params.realizations))
