# The first pass of the hydrate sample-size sweep (config/accuracy-size.yaml) without its
# 5,200-grain samples, which need ~1 h of the ~1.5-2 h alone; merged over both:
#   snakemake --cores 2 --configfile config/paper.yaml config/accuracy-size.yaml \
#             config/accuracy-size-to2600.yaml -- accuracy_cost
# The reference is then the 2,600-grain mean. Run 2026-12-17; the full study
# (config/accuracy-size.yaml, run the same day, docs/accuracy-size.md) reused these runs
# and added the 5,200-grain ones.
accuracy_cost:
  cases:
    hydrate:
      sweeps: {grains: [650, 1300, 2600]}
  reference:
    grains: 2600
