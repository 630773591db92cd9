// The pair loops after the contact kernel (loops/slot_loops.hpp). A loop whose forces act
// between spheres that are apart (a bond in tension) holds those slots: the gather sums
// them with the touching ones, in ascending slot order, at any thread count, and a held
// pair whose two spheres touch nothing else across the threads' cut gets exactly its pull
// (a gather that walked only touching slots, or skipped slots with no normal force, would
// give it zero). A slot the loop lets go carries no force at the next step.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>

#include "core/parallel.hpp"
#include "effects/contact_forces.hpp"
#include "loops/force_gather.hpp"
#include "loops/slot_loops.hpp"
#include "support/random_gas.hpp"
#include "support/same_bits.hpp"

namespace hydem {
namespace {

bool same_vec(const Vec3& a, const Vec3& b) { return std::memcmp(a.data(), b.data(), sizeof(Vec3)) == 0; }

// Pull of slot q on i, toward j (attractive), made up from the slot index.
Vec3 pull_of(std::size_t q, const Vec3& d) { return (1e-3 * double(1 + q % 7)) * d / d.norm(); }

// The test loop: every apart pair whose slot index is a multiple of `every` is pulled,
// and every touching one of those gets a small extra force and torque.
void pull_pairs(World& w, std::size_t every) {
  loops::for_slot_blocks_holding_apart(
      w, {.force = true, .torque = true}, [&](std::size_t b, std::size_t e, loops::SlotAdder& add) {
        for (std::size_t q = b; q < e; ++q) {
          if (q % every) continue;
          const Vec3 d = branch_of_slot(w, q);
          add.add(q, d, pull_of(q, d), Vec3(1e-9, 0, 0), Vec3(0, -2e-9, 0));
        }
      });
}

struct Gathered {
  Vec3Array f, torque;
  std::size_t held = 0, isolated_held_across = 0;
};

Gathered run_at(int threads) {
  parallel::set_threads(threads);
  Simulation s = test::gas_sim(3000, 0.4, 9);
  s.run_steps(40);
  World& w = s.world;
  const auto table = ContactForces::pair_table(w);
  parallel::RunBalance even;
  ContactForces::evaluate_pairs(w, contact_law_of(s.pipeline), table, even);
  const Pairs& c = w.pairs;
  const Vec3Array touched_force = w.pairs.force;
  pull_pairs(w, 3);
  gather_pair_forces(w);

  Gathered g;
  g.f = w.particles.f;
  g.torque = w.particles.torque;
  // The plain sum over each particle's incident slots, held ones included, ascending.
  std::vector<std::size_t> touching_slots_of(w.particles.size(), 0);
  for (std::size_t q = 0; q < c.size(); ++q)
    if (c.fn[q] > 0) ++touching_slots_of[c.i[q]], ++touching_slots_of[c.j[q]];
  std::vector<std::size_t> cuts;
  parallel::particle_cuts(w.particles.size(), cuts);
  const auto chunk_of = [&](Index k) { return std::upper_bound(cuts.begin(), cuts.end(), k) - cuts.begin(); };
  for (std::size_t k = 0; k < w.particles.size(); ++k) {
    Vec3 f = Vec3::Zero(), t = Vec3::Zero();
    for (Index e = c.offset[k]; e < c.offset[k + 1]; ++e) {
      const Index q = c.incident[e] & ~Pairs::j_side;
      if (c.fn[q] == 0 && !held_apart(c, q)) continue;
      if (c.incident[e] & Pairs::j_side) {
        f -= c.force[q];
        t += c.torque_j[q];
      } else {
        f += c.force[q];
        t += c.torque_i[q];
      }
    }
    for (int a = 0; a < 3; ++a) {
      EXPECT_EQ(g.f[k][a], f[a]) << "particle " << k << " threads " << threads;
      EXPECT_EQ(g.torque[k][a], t[a]) << "particle " << k << " threads " << threads;
    }
  }
  for (std::size_t q = 0; q < c.size(); ++q) {
    if (!held_apart(c, q)) continue;
    ++g.held;
    EXPECT_EQ(q % 3, 0u);
    EXPECT_FALSE(c.fn[q] > 0);
    EXPECT_TRUE(touched_force[q].isZero());
    const Index i = c.i[q], j = c.j[q];
    if (touching_slots_of[i] || touching_slots_of[j]) continue;
    // Held pairs sharing a sphere: its force is the sum of their pulls.
    std::size_t held_at_i = 0, held_at_j = 0;
    for (Index e = c.offset[i]; e < c.offset[i + 1]; ++e) held_at_i += held_apart(c, c.incident[e] & ~Pairs::j_side);
    for (Index e = c.offset[j]; e < c.offset[j + 1]; ++e) held_at_j += held_apart(c, c.incident[e] & ~Pairs::j_side);
    if (held_at_i != 1 || held_at_j != 1) continue;
    const Vec3 pull = pull_of(q, branch_of_slot(w, q));
    EXPECT_TRUE(same_vec(g.f[i], pull)) << "pair " << q;
    EXPECT_TRUE(same_vec(g.f[j], Vec3(-pull))) << "pair " << q;
    if (chunk_of(j) > chunk_of(i)) ++g.isolated_held_across;
  }
  // The next step lets every held slot go: none keeps its pull.
  ++w.step;
  ContactForces::evaluate_pairs(w, contact_law_of(s.pipeline), table, even);
  loops::for_slot_blocks_holding_apart(w, {.force = true}, [](std::size_t, std::size_t, loops::SlotAdder&) {});
  for (std::size_t q = 0; q < c.size(); ++q)
    if (!(c.fn[q] > 0)) EXPECT_TRUE(c.force[q].isZero()) << "slot " << q << " kept a force it was let go of";
  return g;
}

TEST(SlotLoops, HeldApartSlotsAreGatheredInSlotOrderAtAnyThreadCount) {
  const Gathered one = run_at(1), two = run_at(2), three = run_at(3);
  parallel::set_threads(0);
  EXPECT_GT(one.held, 100u);
  EXPECT_GT(two.isolated_held_across, 5u) << "too few held pairs across the cut: the test would prove little";
  EXPECT_TRUE(test::same_bits(one.f, two.f));
  EXPECT_TRUE(test::same_bits(one.torque, two.torque));
  EXPECT_TRUE(test::same_bits(one.f, three.f));
  EXPECT_TRUE(test::same_bits(one.torque, three.torque));
}

}  // namespace
}  // namespace hydem
