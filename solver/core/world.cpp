#include "core/world.hpp"

#include <numbers>

#include "core/parallel.hpp"

namespace hydem {

void assign_masses(World& w) {
  Particles& p = w.particles;
  const std::size_t n = p.size();
  for (std::size_t k = 0; k < n; ++k) {
    const int m = p.material[k];
    const double r = p.radius[k];
    const double mass = w.table.materials[m].density * 4.0 / 3.0 * std::numbers::pi * r * r * r;
    const double scale = m < static_cast<int>(w.mass_scale.size()) ? w.mass_scale[m] : 1.0;
    p.mass[k] = mass;
    p.inv_mass[k] = 1.0 / (mass * scale);
    if (p.has_rotation()) p.inv_inertia[k] = 1.0 / (0.4 * mass * scale * r * r);
  }
}

void rebuild_neighbors(World& w) {
  w.neighbors.rebuild(w.particles, w.cell, w.pairs, w.rotation, w.has_clumps() ? &w.clump_of : nullptr);
  if (!w.clumps.empty()) w.clumps.rewrap(w.particles, w.cell);
}

void gather_pair_forces(World& w) {
  Particles& p = w.particles;
  const Pairs& c = w.pairs;
  const bool torques = w.rotation && !c.torque_i.empty();
  parallel::for_range(p.size(), parallel::particle_grain, [&](std::size_t b, std::size_t e) {
    for (std::size_t k = b; k < e; ++k) {
      Vec3 f = Vec3::Zero();
      Vec3 t = Vec3::Zero();
      // Ascending slot order (contacts.hpp): the pairs where k is j, streamed from the j
      // entries (zero while apart: adding +-0 to a sum that starts at +0 changes no bit,
      // and f + (-force) is f - force exactly), then k's own block.
      const Index j_end = c.offset[k + 1] - c.i_begin[k + 1];
      for (Index s = c.offset[k] - c.i_begin[k]; s < j_end; ++s) {
        f += c.j_force[s];
        if (torques) t += c.j_torque[s];
      }
      for (Index q = c.i_begin[k]; q < c.i_begin[k + 1]; ++q) {
        // Separated pairs carry exactly zero force and torque (fn = 0 implies both): skip
        // their force reads.
        if (c.fn[q] == 0) continue;
        f += c.force[q];
        if (torques) t += c.torque_i[q];
      }
      p.f[k] = f;
      if (torques) p.torque[k] = t;
    }
  });
}

}  // namespace hydem
