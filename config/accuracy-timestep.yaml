# The time-step study: the stiffness-based step (timestep.method: stiffness, its safety x
# the contacts' estimate) against the Rayleigh rule, on the clean and the hydrate case of
# the accuracy-cost study, merged over config/paper.yaml; docs/accuracy-timestep.md is
# generated with
#   snakemake --cores 2 --configfile config/paper.yaml config/accuracy-timestep.yaml -- accuracy_cost
# The reference is the smallest Rayleigh step of the safety study (0.05); the default run
# (Rayleigh, 0.3) is the preset's rule; the skin sweep shows what a rounding-level change does.
# At paper scale to 2 % (docs/performance.md) the stiffness rule at 1.0 took 16 % fewer
# steps than the Rayleigh rule and 1.4 showed the wedged-hydrate spin-up: 0.7, 1.0 and 1.4
# bracket it. The preset's rule follows what this study measures.
accuracy_cost:
  study: accuracy_timestep   # results/paper/accuracy_timestep/, docs/accuracy-timestep.md
  cases:
    clean:
      variant: clean
      sweeps: {safety: [0.05, 0.3], stiffness: [0.7, 1.0, 1.4], skin: [0.2, 0.5, 1.0], mass_scaling: [],
               inertial: [], damping: [], grains: [], threads: []}
      reference: {safety: 0.05, stiffness: "safety=0.05", skin: 0.5}
    hydrate:
      variant: k0.2_d0.63
      sweeps: {safety: [0.05, 0.3], stiffness: [0.7, 1.0, 1.4], skin: [0.2, 0.5, 1.0], mass_scaling: [],
               inertial: [], damping: [], grains: [], threads: []}
      reference: {safety: 0.05, stiffness: "safety=0.05", skin: 0.5}
