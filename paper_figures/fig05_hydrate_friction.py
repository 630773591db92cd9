"""Fig. 5: (a) q vs axial strain, (b) volumetric vs axial strain."""
import sys

sys.path.insert(0, snakemake.scriptdir)  # noqa: F821  (shared style.py beside this script)
import matplotlib.pyplot as plt  # noqa: E402
from style import panel_letters, run_label, save, stress_strain_panels

sm = snakemake  # noqa: F821
sys.stderr = open(sm.log[0], "w", buffering=1)  # warnings and tracebacks go to the rule's log
fig, (a, b) = plt.subplots(1, 2, figsize=(8, 3.4))
stress_strain_panels(a, b, sm.input.series, [run_label(l) for l in sm.params.labels])
panel_letters((a, b))
save(fig, sm.output.png, sm.output.pdf, "Fig. 5 (%s): influence of the hydrate friction $\\delta$ (k = %s)" % (sm.params.preset, sm.params.spec['k']))
