# The hydrate time-step and threads sweeps of the accuracy-cost study (issue 7), merged over
# config/paper.yaml; docs/accuracy-safety.md is generated with
#   snakemake --cores 2 --configfile config/paper.yaml config/accuracy-safety.yaml -- accuracy_cost
# The clean-sand safety sweep (docs/accuracy-cost.md) found E within 0.04 % for every safety
# up to 0.7; the hydrate case is the one the time step can hurt: a hydrate wedged between two
# grains spins against two tangential springs, and that mode's leapfrog limit is below the
# Rayleigh estimate (tests/stability/wedged_hydrate_spin_test.cpp, docs/robustness.md). By
# that analysis the paper preset's 0.3 sits at ~0.82 of the limit with local damping, which
# would put the limit near 0.36: 0.4 and 0.5 are here to see what crossing it does in the
# real sample. The reference is the smallest step, 0.05 (6x the default's steps, ~15 min).
# The threads sweep runs the default at 1 thread against the default's 2: results are
# bit-identical by construction, so it measures what a second thread buys in wall time.
# The skin sweep changes only when the list is rebuilt: a rounding-level change, whose paired
# error should contain zero.
accuracy_cost:
  study: accuracy_safety   # results/paper/accuracy_safety/, docs/accuracy-safety.md
  run_cases: [hydrate]     # the clean case of paper.yaml is not part of this study
  cases:
    hydrate:
      variant: k0.2_d0.63  # the issue's hydrate case; defaults of paper.yaml (mass x10, ...)
      sweeps: {safety: [0.05, 0.1, 0.2, 0.3, 0.4, 0.5], threads: [1, 2], skin: [0.2, 0.5, 1.0],
               inertial: [], mass_scaling: [], damping: [], grains: []}
      reference: {safety: 0.05, threads: 1}
