# As triaxial_hydrate.yaml, for samples of rigid two-sphere clumps (paper 3.3.4): adds the clumps effect.
materials:
  sand:    {shear_modulus: 3.0e10, poisson: 0.27,  density: 2600, friction: 0.75}
  hydrate: {shear_modulus: 3.3e9,  poisson: 0.317, density: 900,  friction: 0.75}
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
  clumps:           {}
  servo_control:    {stress: {x: 1.0e6, y: 1.0e6}, gain: 0.2, max_strain_rate: 10.0}
  cell_deformation: {velocity_gradient: [[0, 0, 0], [0, 0, 0], [0, 0, -10.0]]}
timestep: {method: rayleigh, safety: 0.3}
