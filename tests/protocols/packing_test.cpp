// Packing protocol: determinism, target stress and porosity, bad input.
#include <gtest/gtest.h>

#include <cstring>

#include "core/error.hpp"
#include "core/parallel.hpp"
#include "observables/sample_state.hpp"
#include "observables/stress.hpp"
#include "protocols/packing.hpp"

namespace hydem {
namespace {

const std::string scene = std::string(HYDEM_SOURCE_DIR) + "/config/scenes/packing.yaml";

PackingSettings small(std::uint64_t seed) {
  PackingSettings s;
  s.count = 200;
  s.seed = seed;
  return s;
}

PackingResult pack(const PackingSettings& s, int threads) {
  parallel::set_threads(threads);
  PackingResult r = run_packing(scene, {}, s, {}, true);
  parallel::set_threads(0);
  return r;
}

bool same_positions(const World& a, const World& b) {
  return a.particles.size() == b.particles.size() &&
         std::memcmp(a.particles.x.data(), b.particles.x.data(), sizeof(Vec3) * a.particles.size()) == 0 &&
         std::memcmp(a.cell.H.data(), b.cell.H.data(), sizeof(double) * 9) == 0;
}

TEST(Packing, SameSeedIsBitIdenticalAtOneAndTwoThreadsAndSeedsDiffer) {
  const PackingResult a = pack(small(5), 1);
  const PackingResult b = pack(small(5), 2);
  EXPECT_TRUE(same_positions(a.sim.world, b.sim.world));
  EXPECT_EQ(a.final_steps, b.final_steps);
  const PackingResult c = pack(small(6), 2);
  EXPECT_FALSE(same_positions(a.sim.world, c.sim.world));
}

TEST(Packing, SmallSampleReachesTargetStressAndPorosityBand) {
  PackingSettings s = small(3);
  s.has_target = true;
  s.target_porosity = 0.42;
  const PackingResult r = pack(s, 2);
  EXPECT_NEAR(r.porosity, 0.42, 0.005);
  EXPECT_NEAR(porosity(r.sim.world), r.porosity, 1e-15);
  const Mat3 sig = love_weber_stress(r.sim.world).sigma;
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(sig(k, k) / 1e6, 1.0, 0.005) << "axis " << k;
  EXPECT_LT(unbalanced_force_ratio(r.sim.world), 1e-3);
  // Friction restored to the material's value after the search.
  EXPECT_EQ(r.sim.world.table.materials[0].friction, 0.75);
  EXPECT_LT(r.compaction_friction, 0.75);
  EXPECT_EQ(r.sim.world.particles.size(), 200u);
}

TEST(Packing, ClumpedSampleHasTheRequestedPairingAndPorosity) {
  PackingSettings s = small(3);
  s.clump_fraction = 0.88;
  s.has_target = true;
  s.target_porosity = 0.45;
  parallel::set_threads(2);
  const PackingResult r = run_packing(std::string(HYDEM_SOURCE_DIR) + "/config/scenes/packing_clumped.yaml", {}, s, {}, true);
  parallel::set_threads(0);
  const World& w = r.sim.world;
  EXPECT_EQ(w.clumps.size(), 88u);  // 176 of 200 spheres paired
  EXPECT_NEAR(r.porosity, 0.45, 0.005);
  std::size_t members = 0;
  for (std::size_t c = 0; c < w.clumps.size(); ++c) {
    ASSERT_EQ(w.clumps.start[c + 1] - w.clumps.start[c], 2u);
    const Index a = w.clumps.member[w.clumps.start[c]], b = w.clumps.member[w.clumps.start[c] + 1];
    EXPECT_LT(a, b);
    // Members still touch (rigid body): distance = sum of radii, up to round-off.
    Vec3 d = w.particles.x[b] - w.particles.x[a];
    const Vec3 s3 = w.cell.inverse() * d;
    d = w.cell.H * (s3 - s3.array().round().matrix());
    EXPECT_NEAR(d.norm(), w.particles.radius[a] + w.particles.radius[b], 1e-12);
    members += 2;
  }
  EXPECT_EQ(members, 176u);
  EXPECT_LT(unbalanced_force_ratio(w), 1e-3);
}

TEST(Packing, DiametersAreUniformInTheRequestedRange) {
  const World gas = random_sand_gas(small(9), 0);
  double lo = 1, hi = 0, mean = 0;
  for (double r : gas.particles.radius) {
    lo = std::min(lo, 2 * r);
    hi = std::max(hi, 2 * r);
    mean += 2 * r;
  }
  mean /= gas.particles.size();
  EXPECT_GE(lo, 0.15e-3);
  EXPECT_LE(hi, 0.25e-3);
  EXPECT_NEAR(mean, 0.2e-3, 0.01e-3);  // 200 draws: standard error ~0.002 mm
  EXPECT_NEAR(porosity(gas), 0.7, 1e-12);
}

TEST(Packing, BadInputIsRejectedClearly) {
  PackingSettings s = small(1);
  s.has_target = true;
  s.target_porosity = 1.5;
  try {
    run_packing(scene, {}, s, {}, true);
    FAIL() << "accepted porosity 1.5";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ExitCode::bad_input);
    EXPECT_NE(std::string(e.what()).find("(0, 1)"), std::string::npos) << e.what();
  }
  s = small(1);
  s.stress = -1;
  EXPECT_THROW(run_packing(scene, {}, s, {}, true), Error);
}

TEST(Packing, UnreachablePorosityReportsTheMeasuredLimit) {
  PackingSettings s = small(3);
  s.has_target = true;
  s.target_porosity = 0.30;  // far denser than frictionless compaction reaches
  try {
    run_packing(scene, {}, s, {}, true);
    FAIL() << "accepted an unreachable porosity";
  } catch (const Error& e) {
    const std::string m = e.what();
    EXPECT_EQ(e.code(), ExitCode::bad_input) << m;
    EXPECT_NE(m.find("not reachable"), std::string::npos) << m;
    EXPECT_NE(m.find("densest"), std::string::npos) << m;
  }
}

}  // namespace
}  // namespace hydem
