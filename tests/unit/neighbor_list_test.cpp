// The multi-class Verlet list finds exactly the pairs a brute-force search finds.
#include <gtest/gtest.h>

#include <set>
#include <tuple>

#include "core/error.hpp"
#include "core/spatial_order.hpp"
#include "protocols/random_insertion.hpp"
#include "support/test_world.hpp"

namespace hydem {
namespace {

TEST(NeighborList, MatchesBruteForceForAGrainsAndHydratesMixture) {
  World w;
  w.cell.H = Vec3(1.2e-3, 1.0e-3, 1.1e-3).asDiagonal();
  insert_random_spheres(w, 150, 0.75e-4, 1.25e-4, 0, 3, 100000);
  insert_random_spheres(w, 3000, 1.5e-5, 3.5e-5, 1, 4, 1000000);
  ASSERT_GT(w.particles.size(), 2500u);
  NeighborList nl;
  nl.skin = 1e-5;
  Pairs pairs;
  nl.rebuild(w.particles, w.cell, pairs, false);
  EXPECT_GE(nl.stats.classes, 3u);
  std::set<std::tuple<Index, Index>> found;
  for (std::size_t q = 0; q < pairs.size(); ++q) {
    ASSERT_LT(pairs.i[q], pairs.j[q]);
    if (q) {
      ASSERT_TRUE(std::make_pair(pairs.i[q - 1], pairs.j[q - 1]) < std::make_pair(pairs.i[q], pairs.j[q]));
    }
    found.insert({pairs.i[q], pairs.j[q]});
  }
  std::size_t expected = 0;
  const Particles& p = w.particles;
  const Vec3 len = w.cell.H.diagonal();
  for (Index i = 0; i < p.size(); ++i)
    for (Index j = i + 1; j < p.size(); ++j) {
      Vec3 d = p.x[j] - p.x[i];
      for (int a = 0; a < 3; ++a) d[a] -= len[a] * std::round(d[a] / len[a]);
      const double cut = p.radius[i] + p.radius[j] + nl.skin;
      if (d.squaredNorm() < cut * cut) {
        ++expected;
        EXPECT_TRUE(found.count({i, j})) << i << " " << j;
      }
    }
  EXPECT_EQ(found.size(), expected);
  // Incidence list: every slot appears once from each side.
  EXPECT_EQ(pairs.incident.size(), 2 * pairs.size());
}

TEST(NeighborList, RebuildCriterionIncludesCellDeformation) {
  World w = test::cube_world(1e-3, {Vec3(2e-4, 2e-4, 2e-4), Vec3(7e-4, 7e-4, 7e-4)}, {1e-4, 1e-4});
  NeighborList nl;
  nl.skin = 1e-5;
  Pairs pairs;
  nl.rebuild(w.particles, w.cell, pairs, false);
  EXPECT_FALSE(nl.needs_rebuild(w.particles, w.cell));
  // Pure affine compression: no fluctuating displacement, but pair distances shrink.
  // 1 %: pairs within the cutoff move by < skin; 10 %: they may come into contact.
  const PeriodicCell start = w.cell;
  const Vec3Array x0 = w.particles.x;
  w.cell.H = start.H * 0.99;
  for (std::size_t k = 0; k < x0.size(); ++k) w.particles.x[k] = 0.99 * x0[k];
  EXPECT_FALSE(nl.needs_rebuild(w.particles, w.cell));
  w.cell.H = start.H * 0.9;
  for (std::size_t k = 0; k < x0.size(); ++k) w.particles.x[k] = 0.9 * x0[k];
  EXPECT_TRUE(nl.needs_rebuild(w.particles, w.cell));
  // A fluctuating displacement of half the skin alone triggers it too.
  w.cell = start;
  w.particles.x = x0;
  w.particles.x[1].x() += 0.5 * nl.skin;
  EXPECT_TRUE(nl.needs_rebuild(w.particles, w.cell));
}

// Reordering a world renames its stored pairs (slot and history kept) when the order keeps
// each pair's i < j, and refuses one that would turn a pair round.
TEST(PairStore, ReorderingAWorldRenamesItsPairsAndRefusesToTurnOne) {
  World w;
  w.cell.H = Mat3::Identity() * 1e-2;
  for (int k = 0; k < 4; ++k) w.particles.add(Vec3(1e-3 * (1 + 2 * k), 5e-3, 5e-3), 1e-4, 0, 0);
  w.pairs.i = {0};
  w.pairs.j = {1};
  w.pairs.shift = {Vec3i::Zero()};
  NeighborList::finish_pairs(4, w.pairs, false);
  w.pairs.ft[0] = Vec3(1, 2, 3);
  w.neighbors.built = true;
  apply_order(w, {2, 0, 3, 1});  // 0 -> 1, 1 -> 3: still i < j
  ASSERT_EQ(w.pairs.size(), 1u);
  EXPECT_EQ(w.pairs.i[0], 1u);
  EXPECT_EQ(w.pairs.j[0], 3u);
  EXPECT_EQ(w.pairs.ft[0], Vec3(1, 2, 3));
  EXPECT_EQ(w.pairs.offset[2], w.pairs.offset[1] + 1) << "the incidence list names the new ids";
  EXPECT_FALSE(w.neighbors.built);
  EXPECT_THROW(apply_order(w, {0, 3, 2, 1}), Error);  // 1 -> 3, 3 -> 1: the pair would turn
}

}  // namespace
}  // namespace hydem
