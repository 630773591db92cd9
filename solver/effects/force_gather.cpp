#include "effects/force_gather.hpp"

#include "core/parallel.hpp"
#include "core/world.hpp"

namespace hydem {

namespace {

// Skips separated pairs (exactly zero force and torque: fn = 0 implies both) and their
// 24-byte reads, most of the gather's traffic in hydrate scenes, where few entries touch.
template <bool Torques>
void gather_range(Particles& p, const Pairs& c, std::size_t b, std::size_t e) {
  for (std::size_t k = b; k < e; ++k) {
    Vec3 f = Vec3::Zero(), t = Vec3::Zero();
    for (Index s = c.offset[k]; s < c.offset[k + 1]; ++s) {
      const Index entry = c.incident[s];
      const Index q = entry & ~Pairs::j_side;
      if (c.fn[q] == 0) continue;
      if (entry & Pairs::j_side) {
        f -= c.force[q];
        if constexpr (Torques) t += c.torque_j[q];
      } else {
        f += c.force[q];
        if constexpr (Torques) t += c.torque_i[q];
      }
    }
    p.f[k] = f;
    if constexpr (Torques) p.torque[k] = t;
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
