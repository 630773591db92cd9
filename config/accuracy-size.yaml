# The hydrate sample-size sweep of the accuracy-cost study, merged over config/paper.yaml;
# docs/accuracy-size.md is generated with
#   snakemake --cores 2 --configfile config/paper.yaml config/accuracy-size.yaml -- accuracy_cost
# The issue's hydrate case at 650-5,200 grains: each size is packed in every realization
# with that realization's seed, seeded with k = 0.2 hydrates and tested at the defaults;
# the error of a size is its paired difference against the 5,200-grain sample of the same
# realization, with its CI. The 5,200-grain runs (~99,000 spheres) dominate the cost.
accuracy_cost:
  study: accuracy_size     # results/paper/accuracy_size/, docs/accuracy-size.md
  run_cases: [hydrate]
  cases:
    hydrate:
      variant: k0.2_d0.63
      sweeps: {grains: [650, 1300, 2600, 5200], safety: [], threads: [], skin: [], inertial: [],
               mass_scaling: [], damping: []}
