# The hydrate rate-convergence study (issue 7: "find where the hydrate results converge"),
# merged over config/paper.yaml; docs/accuracy-rate.md is generated with
#   snakemake --cores 2 --configfile config/paper.yaml config/accuracy-rate.yaml -- accuracy_cost
# The accuracy-cost study (docs/accuracy-cost.md) found the hydrate case's peak q falling
# with every slower rate down to I = 3e-5; this study adds I = 1e-5 (25x the default's
# steps, ~1.2 h on 2 threads here) as the reference, with I = 1e-4 and the default rerun
# by the same build. I = 3e-5 (another ~30 min) is not rerun: the default's series
# reproduces the accuracy-cost study's byte for byte when the physics code is unchanged
# (docs/accuracy-rate.md says whether it did), so that study's I = 3e-5 row stands.
# Added the same night: the hydrate damping sweep, measured against the same slowest-rate
# run (as paper.yaml's clean-sand damping sweep is), 4 runs of ~3 min.
accuracy_cost:
  study: accuracy_rate     # results/paper/accuracy_rate/, docs/accuracy-rate.md
  run_cases: [hydrate]     # the clean case of paper.yaml is not part of this study
  cases:
    hydrate:
      variant: k0.2_d0.63  # the issue's hydrate case; defaults of paper.yaml (mass x10, ...)
      sweeps: {inertial: [1.0e-5, 1.0e-4, 2.5e-4], mass_scaling: [], safety: [],
               damping: [0.1, 0.3, 0.5, 0.7, 0.9], skin: [], grains: [], threads: []}
      reference: {inertial: 1.0e-5, damping: "inertial=1.0e-5"}  # damping: against the slowest rate
