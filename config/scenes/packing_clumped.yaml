# Isotropic compaction of a random gas of two-sphere clumps and single spheres (paper
# 3.3.4; hydem pack --clump-fraction 0.88). As packing.yaml plus the clumps effect.
materials:
  sand: {shear_modulus: 3.0e10, poisson: 0.27, density: 2600, friction: 0.75}
groups:
  sand: {material: sand}
effects:
  neighbor_list:    {skin: 0.5}
  contact_forces:   {}
  coulomb_friction: {}
  rotation:         {}
  local_damping:    {coefficient: 0.7}
  translation:      {}
  clumps:           {}
  servo_control:    {stress: {x: 1.0e6, y: 1.0e6, z: 1.0e6}, gain: 0.2, max_strain_rate: 100.0}
  cell_deformation: {}
timestep: {method: rayleigh, safety: 0.3}
