# The accuracy-cost study as docs/accuracy-cost.md shows it, merged over config/paper.yaml:
#   snakemake --cores 2 --configfile config/paper.yaml config/accuracy-measured.yaml -- accuracy_cost
# every clean sweep; the hydrate rate, mass-scaling and skin sweeps around the preset's
# hydrate mass x10, and around true hydrate mass as the case `hydrate_true_mass`. The
# hydrate I = 1e-5 run and damping sweep are config/accuracy-rate.yaml's, the hydrate
# safety and threads sweeps config/accuracy-safety.yaml's.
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
