"""Fig. 11: hydrate rotation free vs locked (omega = 0), with clean sand for reference:
(a) q vs axial strain, (b) volumetric vs axial strain; mean over realizations with a
+-1 sd band."""
import sys

sys.path.insert(0, snakemake.scriptdir)  # noqa: F821  (shared style.py beside this script)
import matplotlib.pyplot as plt  # noqa: E402
from style import groups_of, k_color, panel_letters, run_label, save, stress_strain_panels, title  # noqa: E402

sm = snakemake  # noqa: F821
sys.stderr = open(sm.log[0], "w", buffering=1)  # warnings and tracebacks go to the rule's log
spec = sm.params.spec
runs = [label for label, _ in groups_of(sm.input.series, sm.params.labels)]
styles = [{"color": "k"}, {"color": k_color(spec["k"])}, {"color": "#882255", "linestyle": "--"}]
fig, (a, b) = plt.subplots(1, 2, figsize=(9, 3.6))
stress_strain_panels(a, b, sm.input.series, sm.params.labels, styles, [run_label(l) for l in runs])
panel_letters((a, b))
save(fig, sm.output.png, sm.output.pdf,
     title(11, f"hydrate rotation free vs locked (k = {spec['k']}, δ = {spec['delta']})", sm.params.preset,
           sm.params.realizations))
