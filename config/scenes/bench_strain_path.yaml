# Benchmark scene for the side-by-side comparison with LIGGGHTS (bench/liggghts_side_by_side.sh):
# bench_triaxial.yaml without the lateral stress servo, which LIGGGHTS 3.8 has no counterpart
# for. The cell follows a prescribed strain path instead (isotropic compression at 20 /s plus
# 10 /s more along z), which both codes impose the same way. With the lateral sides merely
# fixed, LIGGGHTS' packing (damped only through its restitution coefficient) unjams within a
# few thousand steps and keeps 2-7 % of its ~2,400 contacts, so a rate measured then times
# mostly pairs that do not touch; on this path both codes keep ~2,300-3,000 contacts.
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
  cell_deformation: {velocity_gradient: [[-20.0, 0, 0], [0, -20.0, 0], [0, 0, -30.0]]}
timestep: {method: rayleigh, safety: 0.3}
