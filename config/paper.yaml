# The full study at the paper's scale (Figs. 4-9 now; 10-12 need clumps, issue 6).
# Every value the paper does not give is chosen here, with the reason.
preset: paper
threads: 1                 # threads per hydem job (results do not depend on it); 1: see docs/performance.md
build_dir: build
sand:
  count: 1300              # paper 3.1
  d_min: 1.5e-4            # diameters uniform in [0.15, 0.25] mm (paper 3.1) [m]
  d_max: 2.5e-4
  seed: 1                  # not given by the paper; realization r packs with seed r
realizations: 5            # independent packings; every figure and claim carries their scatter
packing:
  initial_porosity: 0.7    # "high porosity" random gas (paper 3.1 gives no value)
densities:                 # name -> target porosity at the sample's stress (paper 3.1, 3.3.4)
  loose: 0.42
  dense: 0.37
  clumped: 0.45            # two-sphere clumps make looser stable samples (paper 3.3.4)
clump_fraction:            # density name -> fraction of spheres paired into clumps
  clumped: 0.88            # "the major fraction (88 %) of sand spheres were bonded"
triaxial:
  strain_rate: 25.0        # [1/s]; inertial number 2.6e-4. Not in the paper: chosen on clean
                           # sand (docs/clean-sand.md: 25 and 12.5 /s differ by < 3 % in peak q).
                           # The hydrate answer still moves with the rate and the damping
                           # (docs/accuracy-rate.md, docs/rolling-resistance.md); the quasi_static
                           # study below measures how far, and is where this and the damping
                           # are to be chosen from (docs/quasi-static.md)
  end_strain: 0.15         # paper figures run to 15 %
  record_every: 0.001      # 0.1 % axial strain
  checkpoint_every: 0.01
  timestep: {method: stiffness, safety: 1.0}   # the stiffness-based step (YADE's, PFC's):
                           # it follows the stiffest mode (the small hydrates' spin), is a
                           # little more accurate than the Rayleigh rule at 0.3 and costs the
                           # same over the paper (docs/accuracy-timestep.md, docs/performance.md)
  damping: 0.7             # local damping (PFC's default; the paper used PFC3D)
  hydrate_mass_scaling: 10 # from the accuracy-cost study of 2026-12-16 (one realization, the
                           # seeding before 2026-12-21): x10 halves the particle-steps (the step
                           # becomes the sand's); to be chosen again from the realizations
watchdog_overlap:          # triaxial overlap watchdog: measured deepest overlaps at 1 MPa, k = 0.15:
  {at_1mpa: 0.5, max: 0.9} # 0.30 (free), 0.42 (locked hydrates); x sigma^(2/3): 0.79 at 2 MPa, 0.9 at
                           # 4 MPa (docs/robustness.md). Outside `triaxial` so that it is not part
                           # of the runs' params (1 MPa runs, where it is the solver's default, keep theirs)
extra_runs:                # runs not in a figure but in the paper's text
  - [dense_1MPa, clean]    # phi ~ 32 deg for dense spheres (paper 3.3.4)
figures:
  fig04: {densities: [loose, dense], stress_mpa: 1, k: [0.15, 0.2, 0.25, 0.3, 0.35]}
  fig05:                   # the paper shows six delta values between 0 and 0.75
    {density: loose, stress_mpa: 1, k: 0.2, delta: [0.0, 0.15, 0.3, 0.45, 0.6, 0.75]}
  fig06:                   # five k values (paper: S_h 18-22 %); these are its Fig. 4 k
    {density: loose, stress_mpa: 1, delta: 0.75, k: [0.15, 0.2, 0.25, 0.3, 0.35]}
  fig07: {density: loose, stress_mpa: 1, participation: 0.5, k: [0.15, 0.2, 0.25],
          paper_delta: [0.54, 0.63, 0.72]}
  fig08: {density: loose, stress_mpa: 1, participation: 0.5, k: [0.15, 0.2, 0.25]}
  fig09:                   # sigma3 list not given by the paper: 0.5-4 MPa spans a decade.
                           # Fig. 9 draws peak states only: its hydrate runs at 0.5, 2 and 4 MPa
                           # stop 3 % past their peak (the 1 MPa runs also feed Figs. 5-6 and
                           # run to 15 %; bench/log.md, "Fig. 9's hydrate runs stop 3 % past their peak")
    {density: loose, stress_mpa: [0.5, 1, 2, 4], delta: 0.75, k: [0.15, 0.2, 0.25, 0.3, 0.35],
     stop_after_peak: 0.03}
  fig10:                   # Fig. 8 on clumped sand, plus clean clumped sand
    {density: clumped, stress_mpa: 1, participation: 0.5, k: [0.15, 0.2, 0.25]}
  fig11:                   # rotation free vs locked; the paper finds relaxation largest for
                           # small hydrates at large strain, so the smallest k at delta 0.75
    {density: loose, stress_mpa: 1, k: 0.15, delta: 0.75}
  fig12:                   # Rowe plots of the Fig. 10 hydrate runs (50 % and 0 % pore filling)
    {density: clumped, stress_mpa: 1, participation: 0.5}
rolling_study:             # `snakemake --cores 2 rolling_study` (docs/rolling-resistance.md); not in `all`
  timestep: {method: rayleigh, safety: 0.3}   # the step the study was run with (the
                           # preset's before it moved to the stiffness rule)
  sample: loose_1MPa       # the accuracy-rate study's hydrate case (docs/accuracy-rate.md)
  variant: k0.2_d0.63
  end_strain: 0.05         # past every peak of that study
  stop_after_peak: 0.02    # the page reads peak q only: each run stops 2 % past its highest q
                           # (docs/modelling-choices.md, stopping a run past its peak)
  record_every: 0.001
  checkpoint_every: 0.01
  inertial: [2.5e-4, 1.0e-4, 3.0e-5]
  rolling_friction: [0, 0.05, 0.1]   # mu_r of both materials; 0 = not declared (the paper's model)
  damping: [0.2, 0.7]
  lock: true               # the rotation lock of Fig. 11 at every rate and damping, beside them
quasi_static:              # `snakemake --cores 2 quasi_static` (docs/quasi-static.md); not in `all`
  sample: loose_1MPa       # the rolling study's hydrate case
  variant: k0.2_d0.63
  end_strain: 0.05
  stop_after_peak: 0.01    # the page reads peak q only
  record_every: 0.001
  checkpoint_every: 0.01
  realizations: 3          # issue 42 asks R >= 3
  inertial: [2.5e-4, 1.0e-4, 3.0e-5]
  laws:                    # the first is the preset's; contact dashpots at 0.2 of critical with
                           # no local damping (restitution 0.4-0.5 in a binary collision: a
                           # common choice for quasi-static DEM, not a measured one)
    local0.7: {local_damping: 0.7}
    local0.2: {local_damping: 0.2}
    translation0.7: {local_damping: 0.7, acts_on: translation}
    dashpot0.2: {local_damping: 0, dashpot: 0.2}
  mass_scaling: 10         # the preset's (triaxial.hydrate_mass_scaling)
  mass_study: {mass_scaling: [1, 100], laws: [local0.7, local0.2], inertial: [1.0e-4, 3.0e-5]}
  tolerance: 0.02          # a setting is quasi-static when its peak q is within 2 % of the limit
accuracy_cost:             # `snakemake --cores 2 accuracy_cost` (docs/accuracy-cost.md); not in `all`
  sample: loose_1MPa       # loose sand at 1 MPa, the sample of Figs. 5-8
  end_strain: 0.05         # the metrics need q up to 5 %; the paper's 15 % would triple every cost
  record_every: 0.001
  checkpoint_every: 0.01
  reserve_cores: 2         # one run at a time, so wall times are not shared with a neighbor job
  tolerance: {relative: 0.02, absolute: 0.002}   # "within tolerance" in the reading guide
  cases:
    clean: {variant: clean}
    hydrate: {variant: k0.2_d0.63}   # the issue's hydrate case (delta = the paper's 50 % value)
  defaults:                # the paper preset's triaxial settings when the studies ran, with the
                           # Rayleigh step at 0.3 the preset used until 2026-12-23 (the step study
                           # sweeps the stiffness rule around it); inertial 2.5e-4 = 24.5 /s,
                           # hydrate mass x10 = triaxial.hydrate_mass_scaling above
    {safety: 0.3, stiffness: 0, mass_scaling: 10, inertial: 2.5e-4, damping: 0.7, skin: 0.5, grains: 1300,
     threads: 2}             # stiffness 0: the Rayleigh rule (its sweep: config/accuracy-timestep.yaml)
  sweeps:
    safety: [0.05, 0.1, 0.2, 0.3, 0.5, 0.7]
    stiffness: []
    mass_scaling: [1, 3, 10, 30, 100]
    inertial: [1.0e-5, 3.0e-5, 1.0e-4, 2.5e-4, 1.0e-3, 3.0e-3, 1.0e-2]
    damping: [0.1, 0.3, 0.5, 0.7, 0.9]
    skin: [0.2, 0.5, 1.0, 2.0]
    grains: [650, 1300, 2600, 5200]
    threads: [1, 2]
                           # every run on each of the preset's realizations (key `realizations`
                           # here to set another R): errors are paired differences with CIs
  reference:               # the most accurate setting of each sweep
    safety: 0.05
    mass_scaling: 1        # true hydrate mass
    inertial: 1.0e-5       # slowest loading
    damping: inertial=1.0e-5   # no damping value is "right"; local damping vanishes in the
                               # quasi-static limit, so damping errors are measured against
                               # the slowest-rate run
    skin: 0.5              # skin only changes when the list is rebuilt (see docs)
    grains: 5200           # largest sample
    threads: 1
