# Benchmark scene for the seeded samples side by side with LIGGGHTS
# (bench/liggghts_side_by_side.sh): bench_seeded.yaml (the paper preset's hydrate
# settings: materials, hydrate mass x10) without the two effects LIGGGHTS 3.8 has no
# counterpart for, so that both codes do about the same work:
#  * the lateral stress servo: the cell follows the prescribed strain path of
#    bench_strain_path.yaml instead (isotropic compression at 20 /s plus 10 /s more along
#    z), which both codes impose the same way;
#  * local damping: with it (0.7, the preset's) hydem's seeded k = 0.2 sample keeps about
#    22,600 contacts on this path, while LIGGGHTS' undamped one loses its hydrates'
#    contacts within a few hundred steps and keeps 4,700-5,200; undamped, hydem's keeps
#    4,300-4,800 (2026-12-22), so the two rates time about the same number of contacts.
# `hydem bench` sets the hydrate friction to each seeding's delta for 50 % participation;
# the side-by-side script reads it from the bench's output when it saves the sample
# (--write-seeded) and passes it to the LIGGGHTS deck.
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
  translation:      {}
  mass_scaling:     {hydrate: 10}
  cell_deformation: {velocity_gradient: [[-20.0, 0, 0], [0, -20.0, 0], [0, 0, -30.0]]}
timestep: {method: rayleigh, safety: 0.3}
