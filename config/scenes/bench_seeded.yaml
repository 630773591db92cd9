# Benchmark scene for the seeded samples `hydem bench` measures first: the paper preset's
# triaxial hydrate settings (config/paper.yaml): paper materials (Table 1), hydrate mass
# x10, local damping 0.7, lateral stress servo at 1 MPa, axial compression at 25 /s. The
# bench sets the hydrate friction to the delta giving 50 % participation of each seeding
# (the paper's Fig. 7 runs).
materials:
  sand:    {shear_modulus: 3.0e10, poisson: 0.27,  density: 2600, friction: 0.75}
  hydrate: {shear_modulus: 3.3e9,  poisson: 0.317, density: 900,  friction: 0.63}
groups:
  sand:    {material: sand}
  hydrate: {material: hydrate}
effects:
  neighbor_list:    {skin: 0.5}
  contact_forces:   {}
  coulomb_friction: {}
  rotation:         {}
  local_damping:    {coefficient: 0.7}
  translation:      {}
  mass_scaling:     {hydrate: 10}
  servo_control:    {stress: {x: 1.0e6, y: 1.0e6}, gain: 0.2, max_strain_rate: 250.0}
  cell_deformation: {velocity_gradient: [[0, 0, 0], [0, 0, 0], [0, 0, -25.0]]}
timestep: {method: rayleigh, safety: 0.3}
