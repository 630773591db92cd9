#include "effects/force_gather.hpp"

#include "core/parallel.hpp"
#include "core/world.hpp"

namespace hydem {

namespace {

// Particle k's force is the sum of its touching pairs' forces in ascending pair order,
// whatever the thread count: the thread that owns particles [b, e) walks every pair in
// order and adds the sides that fall in its range. The walk reads the pair arrays in
// order, where a walk through each particle's incidence list would read them at random;
// separated pairs (fn = 0: exactly zero force and torque) cost one read.
template <bool Torques>
void gather_range(Particles& p, const Pairs& c, std::size_t b, std::size_t e) {
  for (std::size_t k = b; k < e; ++k) p.f[k].setZero();
  if constexpr (Torques)
    for (std::size_t k = b; k < e; ++k) p.torque[k].setZero();
  const std::size_t n = c.size();
  const Index lo = static_cast<Index>(b), hi = static_cast<Index>(e);
  for (std::size_t q = 0; q < n; ++q) {
    if (c.fn[q] == 0) continue;
    const Index i = c.i[q], j = c.j[q];
    if (i >= lo && i < hi) {
      p.f[i] += c.force[q];
      if constexpr (Torques) p.torque[i] += c.torque_i[q];
    }
    if (j >= lo && j < hi) {
      p.f[j] -= c.force[q];
      if constexpr (Torques) p.torque[j] += c.torque_j[q];
    }
  }
}

}  // namespace

void gather_pair_forces_of(World& w, std::size_t b, std::size_t e) {
  if (w.particles.has_rotation() && !w.pairs.torque_i.empty())
    gather_range<true>(w.particles, w.pairs, b, e);
  else
    gather_range<false>(w.particles, w.pairs, b, e);
}

void gather_pair_forces(World& w) {
  parallel::for_particles(w.particles.size(), [&](std::size_t b, std::size_t e) { gather_pair_forces_of(w, b, e); });
}

}  // namespace hydem
