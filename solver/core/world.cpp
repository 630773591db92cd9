#include "core/world.hpp"

#include <algorithm>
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
    const double scale = w.table.materials[m].mass_scale;
    p.mass[k] = mass;
    p.inv_mass[k] = 1.0 / (mass * scale);
    if (p.has_rotation()) p.inv_inertia[k] = 1.0 / (0.4 * mass * scale * r * r);
  }
}

void rebuild_neighbors(World& w) {
  w.neighbors.rebuild(w.particles, w.cell, w.pairs, w.particles.has_rotation(), w.has_clumps() ? &w.clump_of : nullptr);
  if (!w.clumps.empty()) w.clumps.rewrap(w.particles, w.cell);
}

}  // namespace hydem
