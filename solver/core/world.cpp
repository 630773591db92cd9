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
  parallel::for_particles(p.size(), [&](std::size_t b, std::size_t e) {
    for (std::size_t k = b; k < e; ++k) {
      Vec3 f = Vec3::Zero();
      Vec3 t = Vec3::Zero();
      for (Index s = c.offset[k]; s < c.offset[k + 1]; ++s) {
        const Index entry = c.incident[s];
        const Index q = entry & ~Pairs::j_side;
        // Separated pairs carry exactly zero force and torque (fn = 0 implies both): skip
        // their 24-byte force reads, most of the gather's traffic in hydrate scenes.
        if (c.fn[q] == 0) continue;
        if (entry & Pairs::j_side) {
          f -= c.force[q];
          if (torques) t += c.torque_j[q];
        } else {
          f += c.force[q];
          if (torques) t += c.torque_i[q];
        }
      }
      p.f[k] = f;
      if (torques) p.torque[k] = t;
    }
  });
}

}  // namespace hydem
