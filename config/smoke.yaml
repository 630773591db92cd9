# The paper's DAG at tiny scale for CI (2 cores, well under 10 minutes): 200 grains,
# 1.5 % axial strain, fewer k and delta values. Numbers are not meant to match the paper.
preset: smoke
threads: 1                 # two jobs side by side on the 2 CI cores
build_dir: build
sand: {count: 200, d_min: 1.5e-4, d_max: 2.5e-4, seed: 3}   # realizations pack with seeds 3 and 4
realizations: 2
packing: {initial_porosity: 0.7}
densities: {loose: 0.42, dense: 0.37, clumped: 0.45}
clump_fraction: {clumped: 0.88}
triaxial:
  strain_rate: 100.0
  end_strain: 0.015
  record_every: 0.001
  checkpoint_every: 0.005
  timestep: {method: stiffness, safety: 1.0}   # the paper preset's step rule
  damping: 0.7
  hydrate_mass_scaling: 1
extra_runs: []
figures:
  fig04: {densities: [loose, dense], stress_mpa: 1, k: [0.2, 0.3]}
  fig05: {density: loose, stress_mpa: 1, k: 0.2, delta: [0.0, 0.75]}
  fig06: {density: loose, stress_mpa: 1, delta: 0.75, k: [0.2, 0.3]}
  fig07: {density: loose, stress_mpa: 1, participation: 0.5, k: [0.2, 0.3], paper_delta: [0.63]}
  fig08: {density: loose, stress_mpa: 1, participation: 0.5, k: [0.2, 0.3]}
  fig09: {density: loose, stress_mpa: [0.5, 1, 2], delta: 0.75, k: [0.2], stop_after_peak: 0.004}
  fig10:                   # Fig. 8 on clumped sand, plus clean clumped sand
    {density: clumped, stress_mpa: 1, participation: 0.5, k: [0.2, 0.3]}
  fig11:                   # rotation free vs locked; the paper finds relaxation largest for
                           # small hydrates at large strain, so the smallest k at delta 0.75
    {density: loose, stress_mpa: 1, k: 0.2, delta: 0.75}
  fig12:                   # Rowe plots of the Fig. 10 hydrate runs (50 % and 0 % pore filling)
    {density: clumped, stress_mpa: 1, participation: 0.5}
rolling_study:             # the study's rules end to end at smoke scale (two rates, one mu_r)
  sample: loose_1MPa
  variant: k0.2_d0.63
  end_strain: 0.006
  stop_after_peak: 0.002   # below the end strain (paper.yaml's 0.02, merged in, is past it)
  record_every: 0.001
  checkpoint_every: 0.003
  inertial: [3.0e-3, 1.0e-3]
  rolling_friction: [0, 0.1]
  damping: [0.2, 0.7]
  lock: true
quasi_static:              # the study's rules end to end at smoke scale (two rates; the laws are
  realizations: 2          # paper.yaml's, merged in: a mapping's keys add up)
  sample: loose_1MPa
  variant: k0.2_d0.63
  end_strain: 0.006
  stop_after_peak: 0.002
  record_every: 0.001
  checkpoint_every: 0.003
  inertial: [3.0e-3, 1.0e-3]
  mass_scaling: 1
  mass_study: {mass_scaling: [10], laws: [local0.7], inertial: [1.0e-3]}
accuracy_cost:             # two-point mini sweeps so CI runs the study's rules end to end
  sample: loose_1MPa
  end_strain: 0.006
  record_every: 0.001
  checkpoint_every: 0.003
  reserve_cores: 1
  cases:
    clean: {variant: clean}
    hydrate: {variant: k0.2_d0.63}
  defaults: {safety: 0.3, mass_scaling: 1, inertial: 1.0e-3, damping: 0.7, skin: 0.5, grains: 200, threads: 1}
  sweeps:                  # every knob named: this file is merged over config/paper.yaml
    safety: [0.15, 0.3]
    stiffness: []
    mass_scaling: [1, 10]
    inertial: []
    damping: []
    skin: [0.5, 1.0]
    grains: [100, 200]
    threads: []
  reference: {safety: 0.15, mass_scaling: 1, skin: 0.5, grains: 200}
