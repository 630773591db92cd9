#include "loops/force_gather.hpp"

#include <algorithm>

#include "core/error.hpp"
#include "core/parallel.hpp"
#include "core/world.hpp"

namespace hydem {

namespace {

// Particle k's force is the sum of its touching pairs' forces in ascending pair order,
// whatever the thread count. Slots are sorted by i, with i < j, so the pairs with i in
// the thread's particles [b, e) are the slots [q_lo, q_hi), and its particles appear in
// no slot after q_hi. The thread first adds the slots before q_lo (where its particle is
// j, with fn != 0), then walks the touching slots of [q_lo, q_hi) in order, as the
// contact kernel listed them, and adds the sides in its range: each particle gets its
// terms in ascending slot order. At one thread that is one walk over all touching slots
// in order. Separated pairs have exactly zero force and torque, so leaving them out
// changes no sum.
//
// The slots before q_lo come from the kernel's crossing list when it holds them (b is a
// chunk start of the particle loops the kernel listed for, and no later pair loop changed
// the slots): a few lines read in order, where the particles' incidence lists reach into
// slots all over the earlier threads' range, written by the other core this step.
template <bool Torques>
void add_crossing(Particles& p, const Pairs& c, Index lo, Index hi, Index q_lo) {
  constexpr std::size_t block = parallel::reduction_block;
  for (std::size_t k = lo; k < hi; ++k) {
    p.f[k] = Vec3::Zero();
    if constexpr (Torques) p.torque[k] = Vec3::Zero();
  }
  for (std::size_t blk = 0; blk * block < q_lo; ++blk) {
    const std::size_t base = blk * block;
    const Index n = c.n_crossing[blk];
    for (std::size_t r = base; r < base + n; ++r) {
      if (c.crossing[r] >= q_lo) break;
      const Index j = c.crossing_j[r];
      if (j < lo || j >= hi) continue;
      p.f[j] -= c.crossing_force[r];
      if constexpr (Torques) p.torque[j] += c.crossing_torque_j[r];
    }
  }
}

template <bool Torques, bool Held>
void add_from_incidence(Particles& p, const Pairs& c, std::size_t b, std::size_t e, Index q_lo) {
  for (std::size_t k = b; k < e; ++k) {
    Vec3 f = Vec3::Zero(), t = Vec3::Zero();
    for (Index s = c.offset[k]; s < c.offset[k + 1]; ++s) {
      const Index q = c.incident[s] & ~Pairs::j_side;
      if (q >= q_lo) break;  // ascending: the rest are in the walk below
      if (c.fn[q] == 0 && !(Held && c.held[q])) continue;
      f -= c.force[q];
      if constexpr (Torques) t += c.torque_j[q];
    }
    p.f[k] = f;
    if constexpr (Torques) p.torque[k] = t;
  }
}

// Adds slot q, whose i is in [lo, hi), to its sides in that range.
template <bool Torques>
inline void add_own_slot(Particles& p, const Pairs& c, Index q, Index hi) {
  const Index i = c.i[q], j = c.j[q];
  p.f[i] += c.force[q];
  if constexpr (Torques) p.torque[i] += c.torque_i[q];
  if (j < hi) {
    p.f[j] -= c.force[q];
    if constexpr (Torques) p.torque[j] += c.torque_j[q];
  }
}

// Held: a later pair loop held slots apart this step (Pairs::held); each block's held
// slots are merged into its touching ones in ascending order (a slot in both once).
template <bool Torques, bool Held>
void gather_range(Particles& p, const Pairs& c, std::size_t b, std::size_t e, bool crossing_listed) {
  const Index lo = static_cast<Index>(b), hi = static_cast<Index>(e);
  const auto q_lo = static_cast<Index>(std::lower_bound(c.i.begin(), c.i.end(), lo) - c.i.begin());
  const auto q_hi = static_cast<std::size_t>(std::lower_bound(c.i.begin() + q_lo, c.i.end(), hi) - c.i.begin());
  if (crossing_listed)
    add_crossing<Torques>(p, c, lo, hi, q_lo);
  else
    add_from_incidence<Torques, Held>(p, c, b, e, q_lo);
  constexpr std::size_t block = parallel::reduction_block;
  for (std::size_t blk = q_lo / block; blk * block < q_hi; ++blk) {
    const Index* const touching = c.touching.data() + blk * block;
    const Index n = c.n_touching[blk];
    if constexpr (Held) {
      const Index* const held = c.held_slots.data() + blk * block;
      const Index n_held = c.n_held[blk];
      Index s = 0, h = 0;
      while (s < n || h < n_held) {
        Index q;
        if (h == n_held || (s < n && touching[s] < held[h])) {
          q = touching[s++];
        } else {
          q = held[h++];
          if (s < n && touching[s] == q) ++s;
        }
        if (q < q_lo) continue;
        if (q >= q_hi) break;
        add_own_slot<Torques>(p, c, q, hi);
      }
    } else {
      for (Index s = 0; s < n; ++s) {
        const Index q = touching[s];
        if (q < q_lo) continue;
        if (q >= q_hi) break;
        add_own_slot<Torques>(p, c, q, hi);
      }
    }
  }
}

}  // namespace

void check_touching_listed(const World& w) {
  const Pairs& c = w.pairs;
  if (!c.touching_stamp.is_for(w.step, c.size()))
    throw Error(ExitCode::runtime, "force gather at step " + std::to_string(w.step) +
                                       " without that step's contact kernel (internal error)");
}

void gather_pair_forces_of(World& w, std::size_t b, std::size_t e) {
  const Pairs& c = w.pairs;
  const bool crossing_listed = c.crossing_stamp.is_for(w.step, c.size()) &&
                               parallel::are_particle_cuts(c.crossing_cuts, w.particles.size()) &&
                               std::binary_search(c.crossing_cuts.begin(), c.crossing_cuts.end(), b);
  const bool torques = w.particles.has_rotation() && !c.torque_i.empty();
  if (c.held_stamp.is_for(w.step, c.size())) {
    if (torques)
      gather_range<true, true>(w.particles, c, b, e, crossing_listed);
    else
      gather_range<false, true>(w.particles, c, b, e, crossing_listed);
  } else if (torques) {
    gather_range<true, false>(w.particles, c, b, e, crossing_listed);
  } else {
    gather_range<false, false>(w.particles, c, b, e, crossing_listed);
  }
}

void gather_pair_forces(World& w) {
  check_touching_listed(w);
  parallel::for_particles(w.particles.size(), [&](std::size_t b, std::size_t e) { gather_pair_forces_of(w, b, e); });
}

}  // namespace hydem
