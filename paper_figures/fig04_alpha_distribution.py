"""Fig. 4: PDF (a) and CDF (b) of the critical friction tan(alpha) for several k, loose
(solid) and dense (dashed) sand; mean over realizations (the grid is fixed) with a +-1 sd
band."""
import re
import sys

sys.path.insert(0, snakemake.scriptdir)  # noqa: F821  (shared style.py beside this script)
import matplotlib.pyplot as plt  # noqa: E402
import pandas as pd  # noqa: E402
from style import BAND_ALPHA, k_color, mean_with_band, panel_letters, save, title  # noqa: E402

sm = snakemake  # noqa: F821
sys.stderr = open(sm.log[0], "w", buffering=1)  # warnings and tracebacks go to the rule's log
fig, (a, b) = plt.subplots(1, 2, figsize=(9, 3.6))
groups = {}
for path in sm.input.alpha:
    m = re.search(r"/seeding/([a-z]+)_[^/]+/k([0-9.]+)\.alpha\.csv$", path)
    groups.setdefault((m.group(1), m.group(2)), []).append(pd.read_csv(path))
for (dens, k), frames in groups.items():
    color = k_color(k)
    ls = "-" if dens == "loose" else "--"
    for ax, x, y in ((a, "tan_alpha_mid", "pdf"), (b, "tan_alpha_hi", "cdf")):
        mean_with_band(ax, frames, x, y, color, ls, label=f"k = {k}, {dens}")
for ax in (a, b):
    ax.set_xlabel(r"critical friction $\delta_{crit} = \tan\alpha$ [-]")
    ax.set_xlim(0, 1.2)
a.set_ylabel("probability density [-]")
b.set_ylabel("cumulative fraction = participation factor P [-]")
if sm.params.realizations > 1:
    b.plot([], [], color="0.5", lw=6, alpha=BAND_ALPHA, label="band: ±1 sd over realizations")
# The CDFs stay low left of tan(alpha) = 0.3: the legend sits there, off the curves.
b.legend(loc="upper left", ncol=1)
panel_letters((a, b))
save(fig, sm.output.png, sm.output.pdf,
     title(4, "critical friction of seeded hydrates", sm.params.preset, sm.params.realizations))
