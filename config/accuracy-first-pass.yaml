# The first paper-scale pass of the accuracy-cost study (2026-12-16), merged over
# config/paper.yaml: docs/accuracy-cost.md was generated with
#   snakemake --cores 2 --configfile config/paper.yaml config/accuracy-first-pass.yaml -- accuracy_cost
# (no sample-size sweep; hydrate: rate, mass-scaling and skin sweeps only).
accuracy_cost:
  cases:
    clean:
      variant: clean
      sweeps: {grains: []}
    hydrate:
      variant: k0.2_d0.63
      sweeps: {inertial: [1.0e-4, 2.5e-4, 1.0e-3, 1.0e-2], mass_scaling: [1, 10, 100], safety: [],
               damping: [], skin: [0.2, 0.5, 1.0], grains: [], threads: []}
      reference: {inertial: 1.0e-4}
