// The seeding rule's sentences, one test each (paper 2.1): every pair with N < Gamma
// gets its ring, theta0 as close as possible to a third grain (touching it where the
// nearest point is blocked), and each further hydrate in contact with the one before.
// Small built scenes for the closed forms; the shipped YADE packing for the counts.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>

#include "core/spatial_order.hpp"
#include "io/state_file.hpp"
#include "io/xyzr_text.hpp"
#include "protocols/hydrate_ring.hpp"
#include "protocols/seeding.hpp"
#include "support/test_world.hpp"

namespace hydem {
namespace {

constexpr double R = 1e-4;

struct Seeded {
  World w;
  StateData meta;
  SeedingStats st;
};

Seeded seed_world(World w, double k, HydrateFilling filling = HydrateFilling::chain) {
  Seeded s;
  s.w = std::move(w);
  s.meta.group_names = {"sand", "hydrate"};
  SeedingSettings set;
  set.k = k;
  set.filling = filling;
  s.st = seed_hydrates(s.w, s.meta, 0, 1, set);
  return s;
}

World spheres(const std::vector<Vec3>& x, const std::vector<double>& r, double edge = 2e-3) {
  World w;
  w.cell.H = Mat3::Identity() * edge;
  w.cell.H0 = w.cell.H;
  for (std::size_t k = 0; k < x.size(); ++k) w.particles.add(x[k], r[k], 0, 0);
  return w;
}

// The shipped packing as `hydem import` makes it (Morton order).
World yade_packing() {
  const TextPacking tp = read_xyzr(std::string(HYDEM_SOURCE_DIR) + "/data/sand1300_loose.txt");
  World w;
  w.cell.H = tp.cell.asDiagonal();
  w.cell.H0 = w.cell.H;
  for (std::size_t k = 0; k < tp.x.size(); ++k) w.particles.add(tp.x[k], tp.radius[k], 0, 0);
  apply_order(w.particles, morton_order(w.particles, w.cell));
  return w;
}

// Minimum image in a rectangular cell.
Vec3 min_image(const World& w, Vec3 d) {
  for (int a = 0; a < 3; ++a) d[a] -= w.cell.H(a, a) * std::round(d[a] / w.cell.H(a, a));
  return d;
}

double gap(const World& w, Index a, Index b) {
  return min_image(w, w.particles.x[b] - w.particles.x[a]).norm() - w.particles.radius[a] - w.particles.radius[b];
}

TEST(SeedingRule, APairJustInsideGammaGetsOnePinTouchingBothGrains) {
  const double Rh = 0.2 * R;
  for (double eps : {1e-2, 1e-6, 1e-12}) {
    const Vec3 c1(5e-4, 5e-4, 5e-4);
    const Vec3 c2 = c1 + (2 * R + 2 * Rh * (1 - eps)) * Vec3(1, 2, 2).normalized();
    Seeded s = seed_world(spheres({c1, c2}, {R, R}), 0.2);
    ASSERT_EQ(s.st.hydrates, 1u) << eps;
    EXPECT_EQ(s.st.single_rings, 1u);
    EXPECT_EQ(s.st.on_single_rings, 1u);
    const HydrateRecord& h = s.meta.hydrates[0];
    EXPECT_EQ(s.w.particles.group[h.particle], 1);
    EXPECT_NEAR(gap(s.w, h.particle, h.parent_i), 0.0, 1e-12 * R);
    EXPECT_NEAR(gap(s.w, h.particle, h.parent_j), 0.0, 1e-12 * R);
    EXPECT_LT(s.meta.hydrates[0].tan_alpha, 0.1);
  }
}

TEST(SeedingRule, AThirdGrainOverOurNearestPointGetsAHydrateTouchingIt) {
  const double Rh = 0.2 * R;
  const hydrate_ring::Ring ring = hydrate_ring::ring(Vec3::Zero(), R, Vec3(2 * R, 0, 0), R, Rh);
  const Vec3 base(5e-4, 5e-4, 5e-4);
  // A third grain of radius R whose surface reaches half a hydrate radius into the
  // ring's nearest point (in the +y direction of the pair's frame).
  const Vec3 c3 = base + Vec3(R, ring.radius + Rh + R - 0.5 * Rh, 0);
  Seeded s = seed_world(spheres({base, base + Vec3(2 * R, 0, 0), c3}, {R, R, R}), 0.2);
  ASSERT_GT(s.st.hydrates, 0u);
  const std::vector<Index> sand = test::ids_of_group(s.w, 0);
  const HydrateRecord& first = s.meta.hydrates.front();
  ASSERT_EQ(first.parent_i, sand[0]);
  ASSERT_EQ(first.parent_j, sand[1]);
  EXPECT_NEAR(gap(s.w, first.particle, sand[0]), 0.0, 1e-12 * R);
  EXPECT_NEAR(gap(s.w, first.particle, sand[1]), 0.0, 1e-12 * R);
  EXPECT_NEAR(gap(s.w, first.particle, sand[2]), 0.0, 1e-12 * R) << "the first hydrate touches the third grain";
  EXPECT_GE(s.st.touching_third, 1u);
  // Nothing overlaps, and the chain fills the rest of the ring.
  for (Index h = 0; h < s.w.particles.size(); ++h)
    for (Index o = 0; o < s.w.particles.size(); ++o)
      if (o != h && s.w.particles.group[h] == 1) {
        EXPECT_GT(gap(s.w, h, o), -1e-9 * Rh) << h << " " << o;
      }
  EXPECT_GE(s.st.hydrates, static_cast<std::size_t>(ring.slots) - 2);
}

TEST(SeedingRule, NoThirdGrainNearStartsAtThetaZeroAndFillsTheRing) {
  const hydrate_ring::Ring ring = hydrate_ring::ring(Vec3::Zero(), R, Vec3(2 * R, 0, 0), R, 0.2 * R);
  const Vec3 base(5e-4, 5e-4, 5e-4);
  Seeded s = seed_world(spheres({base, base + Vec3(2 * R, 0, 0)}, {R, R}), 0.2);
  EXPECT_EQ(s.st.hydrates, static_cast<std::size_t>(ring.slots));
  EXPECT_EQ(s.meta.hydrates.front().theta, 0.0);
  EXPECT_EQ(s.st.touching_third, 0u);
}

// Every hydrate after a ring's first touches a hydrate of its ring placed before it.
std::size_t hydrates_touching_no_earlier_ringmate(const Seeded& s, double Rh) {
  std::map<std::pair<Index, Index>, std::vector<Index>> placed;
  std::size_t loose = 0;
  for (const auto& h : s.meta.hydrates) {
    auto& ring = placed[{h.parent_i, h.parent_j}];
    if (!ring.empty() &&
        std::none_of(ring.begin(), ring.end(), [&](Index o) { return std::abs(gap(s.w, h.particle, o)) < 1e-9 * Rh; }))
      ++loose;
    ring.push_back(h.particle);
  }
  return loose;
}

TEST(SeedingRule, OnARingEveryHydrateTouchesAnEarlierOneAndLatticeFillingDoesNot) {
  const Seeded chain = seed_world(yade_packing(), 0.2);
  EXPECT_EQ(hydrates_touching_no_earlier_ringmate(chain, 0.2 * R), 0u);
  const Seeded lattice = seed_world(yade_packing(), 0.2, HydrateFilling::lattice);
  EXPECT_GT(hydrates_touching_no_earlier_ringmate(lattice, 0.2 * R), 100u)
      << "the check must see what skipping blocked slots does";
  EXPECT_GT(lattice.st.hydrates, chain.st.hydrates);
}

// Brute force over the finished sample: the rings whose chain stopped beside a slot that
// is clear of every particle (sand and hydrates, periodic images) by more than `clear`.
// A chain ends where its next slot is blocked or the ring is full, so a slot next to a
// ring's hydrate is either a ring-mate, or blocked by something placed before it.
std::size_t rings_stopped_at_a_free_slot(const Seeded& s, double Rh, double clear = 1e-6) {
  const Particles& p = s.w.particles;
  std::map<std::pair<Index, Index>, std::vector<double>> thetas;
  for (const auto& h : s.meta.hydrates) thetas[{h.parent_i, h.parent_j}].push_back(h.theta);
  std::size_t stopped_free = 0;
  for (const auto& [pair, ring_thetas] : thetas) {
    const auto [a, b] = pair;
    const Vec3 d = min_image(s.w, p.x[b] - p.x[a]);
    const hydrate_ring::Ring ring = hydrate_ring::ring(p.x[a], p.radius[a], p.x[a] + d, p.radius[b], Rh);
    if (ring.single) continue;
    std::vector<Index> near;  // every particle that can reach a point of the ring
    for (Index o = 0; o < p.size(); ++o)
      if (min_image(s.w, p.x[o] - ring.centre).norm() < ring.radius + Rh + p.radius[o]) near.push_back(o);
    bool free = false;
    for (double theta : ring_thetas)
      for (double side : {-1.0, 1.0}) {
        const Vec3 x = hydrate_ring::point(ring, theta + side * ring.dtheta);
        free = free || std::none_of(near.begin(), near.end(), [&](Index o) {
          return min_image(s.w, p.x[o] - x).norm() < (p.radius[o] + Rh) * (1 - clear);
        });
      }
    stopped_free += free;
  }
  return stopped_free;
}

TEST(SeedingRule, NoChainOnTheYadePackingStopsAtAFreeSlot) {
  for (double k : {0.15, 0.2}) {
    const Seeded s = seed_world(yade_packing(), k);
    EXPECT_EQ(rings_stopped_at_a_free_slot(s, k * R), 0u) << "k = " << k;
  }
}

TEST(SeedingRule, ARingBlockedOnOneSideFillsAroundTheOther) {
  // A third grain reaching half a hydrate radius into the ring's nearest point: the first
  // hydrate touches it, so one direction is blocked at once and the other goes round.
  const double Rh = 0.2 * R;
  const hydrate_ring::Ring ring = hydrate_ring::ring(Vec3::Zero(), R, Vec3(2 * R, 0, 0), R, Rh);
  const Vec3 base(5e-4, 5e-4, 5e-4);
  const Vec3 c3 = base + Vec3(R, ring.radius + Rh + R - 0.5 * Rh, 0);
  const Seeded s = seed_world(spheres({base, base + Vec3(2 * R, 0, 0), c3}, {R, R, R}), 0.2);
  EXPECT_EQ(rings_stopped_at_a_free_slot(s, Rh), 0u);
  EXPECT_GT(s.st.hydrates, static_cast<std::size_t>(ring.slots) / 2 + 1) << "the chain went past half a ring";
}

TEST(SeedingRule, SingleRingCountMatchesABruteForceCountOnTheYadePacking) {
  const World sand = yade_packing();
  const Particles& p = sand.particles;
  for (double k : {0.15, 0.2, 0.25}) {
    const double Rh = k * R;
    std::size_t rings = 0, singles = 0;
    for (Index a = 0; a < p.size(); ++a)
      for (Index b = a + 1; b < p.size(); ++b) {
        const double N = min_image(sand, p.x[b] - p.x[a]).norm();
        const double G = p.radius[a] + p.radius[b] + 2 * Rh, dR = p.radius[a] - p.radius[b];
        if (!(N < G) || !(N > std::abs(dR))) continue;
        ++rings;
        singles += std::sqrt((N * N - dR * dR) * (G * G - N * N)) / (2 * N) <= Rh;
      }
    const Seeded s = seed_world(sand, k);
    EXPECT_EQ(s.st.qualifying_pairs, rings) << k;
    EXPECT_EQ(s.st.single_rings, singles) << k;
    EXPECT_GT(singles, 50u) << k;
  }
}

TEST(SeedingRule, OnTheYadePackingAtK02HydratesTouchThirdGrainsAndNoFreePinIsLeftEmpty) {
  const double Rh = 0.2 * R;
  const Seeded s = seed_world(yade_packing(), 0.2);
  const Particles& p = s.w.particles;
  const std::vector<Index> sand = test::ids_of_group(s.w, 0);
  ASSERT_EQ(sand.size(), 1300u);
  EXPECT_GT(static_cast<double>(s.st.touching_third), 0.05 * static_cast<double>(s.st.hydrates));
  // Brute force: each hydrate touches both parents and overlaps nothing.
  std::size_t third = 0;
  for (const auto& h : s.meta.hydrates) {
    ASSERT_NEAR(gap(s.w, h.particle, h.parent_i), 0.0, 1e-9 * R);
    ASSERT_NEAR(gap(s.w, h.particle, h.parent_j), 0.0, 1e-9 * R);
    bool touches = false;
    for (Index o = 0; o < p.size(); ++o) {
      if (o == h.particle) continue;
      const double g = gap(s.w, h.particle, o);
      ASSERT_GT(g, -1e-9 * Rh) << h.particle << " overlaps " << o;
      if (p.group[o] == 0 && o != h.parent_i && o != h.parent_j && g < 1e-9 * (p.radius[o] + Rh)) touches = true;
    }
    third += touches;
  }
  EXPECT_EQ(third, s.st.touching_third);
  // Every single ring left empty has no admissible angle: sampled at 0.1 degree.
  std::map<std::pair<Index, Index>, int> seeded;
  for (const auto& h : s.meta.hydrates) ++seeded[{h.parent_i, h.parent_j}];
  std::size_t empty = 0;
  for (std::size_t ka = 0; ka < sand.size(); ++ka)
    for (std::size_t kb = ka + 1; kb < sand.size(); ++kb) {
      const Index a = sand[ka], b = sand[kb];
      const Vec3 d = min_image(s.w, p.x[b] - p.x[a]);
      const hydrate_ring::Ring ring = hydrate_ring::ring(p.x[a], p.radius[a], p.x[a] + d, p.radius[b], Rh);
      if (!ring.exists || !ring.single || seeded.count({a, b})) continue;
      ++empty;
      std::vector<Index> near;
      for (Index o = 0; o < p.size(); ++o)
        if (o != a && o != b && min_image(s.w, p.x[o] - ring.centre).norm() < ring.radius + Rh + p.radius[o]) near.push_back(o);
      for (int t = 0; t < 3600; ++t) {
        const Vec3 x = hydrate_ring::point(ring, t * (2 * std::numbers::pi / 3600));
        const bool blocked = std::any_of(near.begin(), near.end(), [&](Index o) {
          return min_image(s.w, p.x[o] - x).norm() < (p.radius[o] + Rh) * (1 - 1e-6);
        });
        ASSERT_TRUE(blocked) << "pin of pair (" << a << ", " << b << ") left empty with a free angle";
      }
    }
  EXPECT_EQ(empty + s.st.on_single_rings, s.st.single_rings);
}

// The seeded sample is in Morton order, as every sample hydem makes: the hydrates are
// merged in among the (Morton-ordered) grains, not appended after them.
TEST(SeedingRule, TheSeededSampleIsInMortonOrder) {
  const Seeded s = seed_world(yade_packing(), 0.2);
  const std::vector<std::uint64_t> code = morton_codes(s.w.particles, s.w.cell);
  EXPECT_TRUE(std::is_sorted(code.begin(), code.end()));
  std::size_t hydrates_in_first_half = 0;
  for (Index k = 0; k < s.w.particles.size() / 2; ++k) hydrates_in_first_half += s.w.particles.group[k] == 1;
  EXPECT_GT(hydrates_in_first_half, s.st.hydrates / 3);
  for (std::size_t k = 0; k < s.meta.hydrates.size(); ++k)
    EXPECT_EQ(s.w.particles.group[s.meta.hydrates[k].particle], 1) << k;
}

}  // namespace
}  // namespace hydem
