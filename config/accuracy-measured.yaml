# The part of the accuracy-cost study measured so far at paper scale, merged over
# config/paper.yaml: docs/accuracy-cost.md is generated with
#   snakemake --cores 2 --configfile config/paper.yaml config/accuracy-measured.yaml -- accuracy_cost
# First pass (2026-12-16): every clean sweep but sample size; hydrate rate, mass-scaling and
# skin sweeps around true hydrate mass (kept as the case `hydrate_true_mass`).
# Second pass (2026-12-16): sample size (clean, 3 seeds each); the hydrate rate and skin
# sweeps around the new default, hydrate mass x10, down to I = 3e-5.
# Measured since in config/accuracy-rate.yaml (docs/accuracy-rate.md): hydrate I = 1e-5 and the
# hydrate damping sweep; in config/accuracy-safety.yaml (docs/accuracy-safety.md) the hydrate
# safety and threads sweeps, with a skin sweep for that study's noise floor.
accuracy_cost:
  cases:
    clean:
      variant: clean
    hydrate:
      variant: k0.2_d0.63
      sweeps: {inertial: [3.0e-5, 1.0e-4, 2.5e-4, 1.0e-3, 1.0e-2], mass_scaling: [1, 10, 100], safety: [],
               damping: [], skin: [0.2, 0.5, 1.0], grains: [], threads: []}
      reference: {inertial: 3.0e-5}
    hydrate_true_mass:
      variant: k0.2_d0.63
      defaults: {mass_scaling: 1}
      sweeps: {inertial: [1.0e-4, 2.5e-4, 1.0e-3, 1.0e-2], mass_scaling: [], safety: [],
               damping: [], skin: [0.2, 0.5, 1.0], grains: [], threads: []}
      reference: {inertial: 1.0e-4}
