"""Fig. 5: (a) q vs axial strain, (b) volumetric vs axial strain, for the hydrate friction
delta at one k, with clean sand; mean over realizations with a +-1 sd band."""
import sys

sys.path.insert(0, snakemake.scriptdir)  # noqa: F821  (shared style.py beside this script)
import matplotlib.pyplot as plt  # noqa: E402
from style import DELTA_COLORS, groups_of, mean_of_metric, panel_letters, run_label, save, stress_strain_panels, title  # noqa: E402

sm = snakemake  # noqa: F821
sys.stderr = open(sm.log[0], "w", buffering=1)  # warnings and tracebacks go to the rule's log
runs = [label for label, _ in groups_of(sm.input.series, sm.params.labels)]
sh = mean_of_metric(sm.input.metrics, sm.params.labels, "S_h")
styles, names, i = [], [], 0
for label in runs:
    if label.endswith("/clean"):
        styles.append({"color": "k"})
        names.append(run_label(label))
    else:
        styles.append({"color": DELTA_COLORS[i % len(DELTA_COLORS)]})
        names.append(f"{run_label(label)}, $S_h$ = {100 * sh[label]:.1f} %")
        i += 1
fig, (a, b) = plt.subplots(1, 2, figsize=(9, 3.6))
stress_strain_panels(a, b, sm.input.series, sm.params.labels, styles, names)
panel_letters((a, b))
save(fig, sm.output.png, sm.output.pdf,
     title(5, f"the hydrate friction $\\delta$ (k = {sm.params.spec['k']})", sm.params.preset, sm.params.realizations))
