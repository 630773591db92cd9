# Triaxial scene for hydrate-bearing sand (paper Table 1). The hydrate friction delta is
# a study parameter: --set materials.hydrate.friction=DELTA (a contact uses the smaller
# of the two frictions, so delta > 0.75 behaves as 0.75). Hydrate mass scaling is off;
# declare it with the mass_scaling effect (e.g. `mass_scaling: {hydrate: 100}`) to trade
# accuracy for time (issue 7 measures what it costs).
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
  servo_control:    {stress: {x: 1.0e6, y: 1.0e6}, gain: 0.2, max_strain_rate: 10.0}
  cell_deformation: {velocity_gradient: [[0, 0, 0], [0, 0, 0], [0, 0, -10.0]]}
timestep: {method: rayleigh, safety: 0.3}
