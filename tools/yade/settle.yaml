# The cross-code check's settling scene (tools/cross_check_yade.sh): an isotropic stress
# servo at 1 MPa on the seeded or clean sample, with the materials, damping and hydrate
# mass scaling of the shear that follows (config/scenes/triaxial_hydrate_massscaled.yaml).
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
  local_damping:    {coefficient: 0.2}
  translation:      {}
  mass_scaling:     {hydrate: 100}
  servo_control:    {stress: {x: 1.0e6, y: 1.0e6, z: 1.0e6}, gain: 0.2, max_strain_rate: 10.0}
  cell_deformation: {}
timestep: {method: rayleigh, safety: 0.3}
