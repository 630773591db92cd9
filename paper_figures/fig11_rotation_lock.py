"""Fig. 11: hydrate rotation free vs locked (omega = 0), with clean sand for reference:
(a) q vs axial strain, (b) volumetric vs axial strain."""
import sys

sys.path.insert(0, snakemake.scriptdir)  # noqa: F821  (shared style.py beside this script)
import matplotlib.pyplot as plt  # noqa: E402
from style import panel_letters, run_label, save, stress_strain_panels  # noqa: E402

sm = snakemake  # noqa: F821
sys.stderr = open(sm.log[0], "w", buffering=1)  # warnings and tracebacks go to the rule's log
styles = [{"color": "k"}, {"color": "C0"}, {"color": "C3", "linestyle": "--"}]
fig, (a, b) = plt.subplots(1, 2, figsize=(8, 3.4))
stress_strain_panels(a, b, sm.input.series, [run_label(l) for l in sm.params.labels], styles)
panel_letters((a, b))
spec = sm.params.spec
save(fig, sm.output.png, sm.output.pdf,
     f"Fig. 11 ({sm.params.preset}): hydrate rotation free vs locked (k = {spec['k']}, δ = {spec['delta']})")
