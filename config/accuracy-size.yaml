# The hydrate sample-size sweep of the accuracy-cost study (issue 7: "sample size ... several
# seeds each so that sample-to-sample scatter is visible"), merged over config/paper.yaml;
# docs/accuracy-size.md is generated with
#   snakemake --cores 2 --configfile config/paper.yaml config/accuracy-size.yaml -- accuracy_cost
# The clean-sand sweep (docs/accuracy-cost.md) gave a seed-to-seed scatter of peak q of
# 9.1 / 5.3 / 1.9 / 2.0 % at 650 / 1300 / 2600 / 5200 grains. This is the same for the
# issue's hydrate case: each sized, seeded packing (paper.yaml's seeds 1-3) seeded with
# k = 0.2 hydrates, tested at the defaults; the reference is the 5,200-grain mean.
# 11 packings, 12 seedings, 12 runs, most of the time the three 5,200-grain runs of
# ~99,000 spheres each (800-940 s each at 2 threads on an idle machine). Run 2026-12-17
# in two passes: first without them (config/accuracy-size-to2600.yaml), then this whole
# study, which reused those runs (docs/accuracy-size.md).
accuracy_cost:
  study: accuracy_size     # results/paper/accuracy_size/, docs/accuracy-size.md
  run_cases: [hydrate]
  cases:
    hydrate:
      variant: k0.2_d0.63
      sweeps: {grains: [650, 1300, 2600, 5200], safety: [], threads: [], skin: [], inertial: [],
               mass_scaling: [], damping: []}
