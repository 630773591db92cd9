#include "effects/force_gather.hpp"

#include "core/parallel.hpp"
#include "core/world.hpp"

namespace hydem {

namespace {

// The two loops of gather_pair_forces for one particle; both give the same bits.
constexpr double side_sign[2] = {1.0, -1.0};
static_assert(Pairs::j_side == Index(1) << 31, "j_side is the entry's top bit");
struct IncidentSum {
  Vec3 f = Vec3::Zero(), t = Vec3::Zero();
  Index touching = 0;
};

// Skips separated pairs (exactly zero force and torque: fn = 0 implies both) and their
// 24-byte reads, most of the gather's traffic in hydrate scenes, where few entries touch
// and the branch is well predicted.
template <bool Torques>
IncidentSum sum_with_branches(const Pairs& c, Index s0, Index s1) {
  IncidentSum r;
  for (Index s = s0; s < s1; ++s) {
    const Index entry = c.incident[s];
    const Index q = entry & ~Pairs::j_side;
    if (c.fn[q] == 0) continue;
    ++r.touching;
    if (entry & Pairs::j_side) {
      r.f -= c.force[q];
      if constexpr (Torques) r.t += c.torque_j[q];
    } else {
      r.f += c.force[q];
      if constexpr (Torques) r.t += c.torque_i[q];
    }
  }
  return r;
}

// Adds every entry, touching or not, for units whose entries touch often enough that the
// touching and side branches mispredict (the dense clean scene (a) at 1 thread; the
// measurements are in bench/log.md). A separated pair's slot holds exact zeros (fn = 0
// implies zero force and torque), and adding a zero changes no sum, which starts at +0 and so is never -0; the j
// side adds -1 * F, the same IEEE operation as subtracting F. So the bits are those of the
// other loop (tests/unit/gather_test.cpp). Tables, not ?: — the compiler turns a ?: back
// into a branch. Used at 1 thread only: at 2 threads many slots sit in the other core's
// cache, and the loop that skips separated pairs pulls fewer of those lines across (this
// one, or only its side select, ran (a) slower there).
template <bool Torques>
IncidentSum sum_without_branches(const Pairs& c, Index s0, Index s1) {
  IncidentSum r;
  for (Index s = s0; s < s1; ++s) {
    const Index entry = c.incident[s];
    const Index q = entry & ~Pairs::j_side;
    const unsigned j_side = entry >> 31;
    r.touching += c.fn[q] != 0;
    r.f += side_sign[j_side] * c.force[q];
    if constexpr (Torques) {
      const Vec3* const torque_of[2] = {&c.torque_i[q], &c.torque_j[q]};
      r.t += *torque_of[j_side];
    }
  }
  return r;
}

template <bool Torques>
void gather_unit(Particles& p, const Pairs& c, std::uint8_t& unit_dense, bool one_thread, std::size_t u0,
                 std::size_t u1) {
  std::size_t touching = 0;
  for (std::size_t k = u0; k < u1; ++k) {
    const IncidentSum r = unit_dense ? sum_without_branches<Torques>(c, c.offset[k], c.offset[k + 1])
                                     : sum_with_branches<Torques>(c, c.offset[k], c.offset[k + 1]);
    touching += r.touching;
    p.f[k] = r.f;
    if constexpr (Torques) p.torque[k] = r.t;
  }
  // Written only on a change: the flags of both threads' units share cache lines.
  const std::uint8_t now_dense = one_thread && 8 * touching > std::size_t(c.offset[u1] - c.offset[u0]);
  if (unit_dense != now_dense) unit_dense = now_dense;
}

}  // namespace

void prepare_gather(const World& w, std::vector<std::uint8_t>& dense) {
  dense.resize(w.particles.size() / parallel::particle_unit + 1, 0);
}

void gather_pair_forces_of(World& w, std::vector<std::uint8_t>& dense, std::size_t b, std::size_t e) {
  Particles& p = w.particles;
  const Pairs& c = w.pairs;
  const bool torques = w.rotation && !c.torque_i.empty();
  // Each unit runs on one thread, so each unit's flag has one writer. The
  // threshold (an eighth of the entries touching) was chosen, not tuned.
  const bool one_thread = parallel::threads() == 1;
  for (std::size_t u0 = b; u0 < e; u0 += parallel::particle_unit) {
    const std::size_t u1 = std::min(e, u0 + parallel::particle_unit);
    std::uint8_t& unit_dense = dense[u0 / parallel::particle_unit];
    if (torques)
      gather_unit<true>(p, c, unit_dense, one_thread, u0, u1);
    else
      gather_unit<false>(p, c, unit_dense, one_thread, u0, u1);
  }
}

void gather_pair_forces(World& w, std::vector<std::uint8_t>& dense) {
  prepare_gather(w, dense);
  parallel::for_particles(w.particles.size(), [&](std::size_t b, std::size_t e) { gather_pair_forces_of(w, dense, b, e); });
}

}  // namespace hydem
