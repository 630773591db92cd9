"""Fig. 4: PDF (a) and CDF (b) of the critical friction tan(alpha) for several k, loose and dense."""
import re

import sys

sys.path.insert(0, snakemake.scriptdir)  # noqa: F821  (shared style.py beside this script)
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np
import pandas as pd
from style import panel_letters, save

sm = snakemake  # noqa: F821
sys.stderr = open(sm.log[0], "w", buffering=1)  # warnings and tracebacks go to the rule's log
fig, (a, b) = plt.subplots(1, 2, figsize=(8, 3.4))
ks = sorted({re.search(r"/k([0-9.]+)\.alpha", p).group(1) for p in sm.input.alpha}, key=float)
palette = plt.cm.viridis(np.linspace(0.0, 0.9, max(2, len(ks))))  # a colour per k
for path in sm.input.alpha:
    k = re.search(r"/k([0-9.]+)\.alpha", path).group(1)
    dens = "dense" if "/dense_" in path else "loose"
    d = pd.read_csv(path)
    color = palette[ks.index(k)]
    ls = "-" if dens == "loose" else "--"
    a.plot(d["tan_alpha_mid"], d["pdf"], ls, color=color, label=f"k = {k}, {dens}")
    b.plot(d["tan_alpha_hi"], d["cdf"], ls, color=color, label=f"k = {k}, {dens}")
for ax in (a, b):
    ax.set_xlabel(r"critical friction $\delta_{crit} = \tan\alpha$ [-]")
    ax.set_xlim(0, 1.2)
a.set_ylabel("probability density [-]")
b.set_ylabel("cumulative fraction = participation factor P [-]")
# The CDFs stay low left of tan(alpha) = 0.3: the legend sits there, off the curves.
b.legend(loc="upper left", ncol=1)
panel_letters((a, b))
save(fig, sm.output.png, sm.output.pdf, f"Fig. 4 ({sm.params.preset}): critical friction of seeded hydrates")
