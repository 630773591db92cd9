// The per-particle gather: each particle's force and torque are its incident slots summed
// in ascending slot order, the torque on j being (r_j - u/2) n x F_t. Checked bit for bit
// against that sum written out plainly (torque on j formed from the pair's stored normal
// and tangential force), in a frictional, rotating gas after rebuilds and wrapping, at 1
// and 2 threads; the contact kernel's list of touching slots, which the gather walks, is
// exactly the slots with a force.
#include <gtest/gtest.h>

#include <algorithm>

#include "core/error.hpp"
#include "core/parallel.hpp"
#include "effects/contact_forces.hpp"
#include "loops/force_gather.hpp"
#include "support/random_gas.hpp"

namespace hydem {
namespace {

TEST(Gather, EqualsTheAscendingSlotSumBitForBit) {
  for (int threads : {1, 2}) {
    parallel::set_threads(threads);
    Simulation s = test::gas_sim(3000, 0.4, 9);
    const auto table = ContactForces::pair_table(s.world);
    for (int round = 0; round < 6; ++round) {
      s.run_steps(40);  // rebuilds, wrapping, contacts opening and closing
      ContactForces::evaluate(s.world, contact_law_of(s.pipeline), table);
      const Pairs& c = s.world.pairs;
      const Particles& p = s.world.particles;
      std::size_t touching = 0, loaded = 0;
      for (std::size_t k = 0; k < p.size(); ++k) {
        Vec3 f = Vec3::Zero(), t = Vec3::Zero();
        for (Index e = c.offset[k]; e < c.offset[k + 1]; ++e) {
          const Index q = c.incident[e] & ~Pairs::j_side;
          if (c.fn[q] == 0) continue;
          if (c.incident[e] & Pairs::j_side) {
            f -= c.force[q];
            // torque on j, as the kernel forms it: lever r_j - u/2 times n x F_t
            const double overlap = (p.radius[c.i[q]] + p.radius[c.j[q]]) - c.branch[q].norm();
            t += (p.radius[c.j[q]] - 0.5 * overlap) * c.normal[q].cross(c.ft[q]);
          } else {
            f += c.force[q];
            t += c.torque_i[q];
          }
        }
        for (int a = 0; a < 3; ++a) {
          ASSERT_EQ(p.f[k][a], f[a]) << "particle " << k << " threads " << threads;
          ASSERT_EQ(p.torque[k][a], t[a]) << "particle " << k << " threads " << threads;
        }
        loaded += p.f[k].squaredNorm() > 0;
      }
      for (std::size_t q = 0; q < c.size(); ++q) touching += c.fn[q] > 0;
      EXPECT_GT(touching, 80u);
      EXPECT_GT(loaded, 160u);
      // The kernel's list of touching slots, which the gather walks: ascending, each
      // block's own, and exactly the slots with a force.
      std::vector<Index> listed;
      for (std::size_t b = 0; b < c.n_touching.size(); ++b)
        for (Index s = 0; s < c.n_touching[b]; ++s) {
          const Index q = c.touching[b * parallel::reduction_block + s];
          EXPECT_EQ(q / parallel::reduction_block, b);
          listed.push_back(q);
        }
      std::vector<Index> loaded_slots;
      for (std::size_t q = 0; q < c.size(); ++q)
        if (c.fn[q] != 0) loaded_slots.push_back(Index(q));
      EXPECT_EQ(listed, loaded_slots) << "round " << round << " threads " << threads;
    }
  }
  parallel::set_threads(0);
}

// The kernel's crossing list, from which a later thread's gather takes the slots before its
// own: exactly the slots with a force whose j lies in a later chunk of the particle loops
// than i, ascending, each block's own, with copies of the slot's force and torque on j;
// the gather from the slots themselves (the list cleared, as rolling resistance clears
// it) gives the same bits.
TEST(Gather, TheCrossingListHoldsThePairsAcrossTheChunks) {
  parallel::set_threads(2);
  Simulation s = test::gas_sim(3000, 0.4, 9);
  const auto table = ContactForces::pair_table(s.world);
  std::size_t crossing_seen = 0;
  for (int round = 0; round < 4; ++round) {
    s.run_steps(40);
    World& w = s.world;
    ContactForces::evaluate(w, contact_law_of(s.pipeline), table);
    const Pairs& c = w.pairs;
    std::vector<std::size_t> cuts;
    parallel::particle_cuts(w.particles.size(), cuts);
    ASSERT_EQ(cuts.size(), 3u) << "the gas must split into two chunks at 2 threads";
    ASSERT_EQ(c.crossing_cuts, cuts);
    const auto chunk_of = [&](Index k) { return std::upper_bound(cuts.begin(), cuts.end(), k) - cuts.begin(); };
    std::vector<Index> expected, listed;
    for (std::size_t q = 0; q < c.size(); ++q)
      if (c.fn[q] != 0 && chunk_of(c.j[q]) > chunk_of(c.i[q])) expected.push_back(Index(q));
    for (std::size_t b = 0; b < c.n_crossing.size(); ++b)
      for (Index r = 0; r < c.n_crossing[b]; ++r) {
        const std::size_t at = b * parallel::reduction_block + r;
        const Index q = c.crossing[at];
        EXPECT_EQ(q / parallel::reduction_block, b);
        EXPECT_EQ(c.crossing_j[at], c.j[q]);
        for (int a = 0; a < 3; ++a) {
          EXPECT_EQ(c.crossing_force[at][a], c.force[q][a]);
          EXPECT_EQ(c.crossing_torque_j[at][a], c.torque_j[q][a]);
        }
        listed.push_back(q);
      }
    EXPECT_EQ(listed, expected) << "round " << round;
    crossing_seen += listed.size();
    const Vec3Array f = w.particles.f, t = w.particles.torque;
    w.pairs.crossing_stamp.clear();
    gather_pair_forces(w);
    for (std::size_t k = 0; k < f.size(); ++k)
      for (int a = 0; a < 3; ++a) {
        ASSERT_EQ(w.particles.f[k][a], f[k][a]) << "particle " << k;
        ASSERT_EQ(w.particles.torque[k][a], t[k][a]) << "particle " << k;
      }
  }
  EXPECT_GT(crossing_seen, 20u) << "too few crossing pairs: the test would prove little";
  parallel::set_threads(0);
}

// The gather reads the touching slots the contact kernel listed; it refuses a list from
// another step instead of summing stale forces.
TEST(Gather, RefusesATouchingListFromAnotherStep) {
  Simulation s = test::gas_sim(3000, 0.4, 9);
  s.run_steps(5);
  ContactForces::evaluate(s.world, contact_law_of(s.pipeline), ContactForces::pair_table(s.world));
  EXPECT_NO_THROW(gather_pair_forces(s.world));
  ++s.world.step;
  try {
    gather_pair_forces(s.world);
    ADD_FAILURE() << "a stale touching list was summed";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("without that step's contact kernel"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace hydem
