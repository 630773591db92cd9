// Love–Weber stress and sample measures on hand-computed configurations.
#include <gtest/gtest.h>

#include <numbers>

#include "effects/contact_forces.hpp"
#include "loops/force_gather.hpp"
#include "observables/sample_state.hpp"
#include "core/parallel.hpp"
#include "observables/stress.hpp"
#include "support/random_gas.hpp"
#include "support/test_world.hpp"

namespace hydem {
namespace {

using test::cube_world;
using test::make_sim;
using test::scene_yaml;

TEST(Stress, LoveWeberOfAHandComputedPair) {
  // One pair along x with overlap u; with friction off the only contact force is F n.
  const double edge = 1e-3, R = 1e-4, u = 2e-6;
  World w = cube_world(edge, {Vec3(5e-4, 5e-4, 5e-4), Vec3(5e-4 + 2 * R - u, 5e-4, 5e-4)}, {R, R});
  Simulation s = make_sim(std::move(w), scene_yaml("  neighbor_list: {}\n  contact_forces: {}\n"));
  ContactForces::evaluate(s.world, contact_law_of(s.pipeline), ContactForces::pair_table(s.world));
  const double F = s.world.pairs.fn[0];
  const double d = (s.world.particles.x[1] - s.world.particles.x[0]).norm();
  const StressState st = love_weber_stress(s.world);
  EXPECT_NEAR(st.sigma(0, 0), F * d / (edge * edge * edge), 1e-9 * F * d / 1e-9);
  EXPECT_GT(st.sigma(0, 0), 0);  // compression positive
  EXPECT_EQ(st.sigma(1, 1), 0);
  EXPECT_EQ(st.sigma(0, 1), 0);
  // Stiffness estimate: k_n d_x^4 / |d|^2 / V = k_n d^2 / V.
  EXPECT_NEAR(st.stiffness[0], s.world.pairs.kn[0] * d * d / 1e-9, 1e-6 * s.world.pairs.kn[0] * d * d / 1e-9);
}

TEST(Stress, LoveWeberWithTangentialForceAcrossAFace) {
  // An oblique pair across the x face with a tangential force: sigma = -(1/V) f_i (x) d.
  const double edge = 1e-3, R = 1e-4;
  const Vec3 a(9.6e-4, 5e-4, 5e-4);
  const Vec3 dir = Vec3(1, 0.5, 0.2).normalized();
  World w = cube_world(edge, {a, a + (2 * R - 3e-6) * dir}, {R, R});
  w.particles.v[1] = Vec3(0, 0.01, -0.02);
  Simulation s = make_sim(std::move(w), scene_yaml("  neighbor_list: {}\n  contact_forces: {}\n  coulomb_friction: {}\n"));
  ContactForces::evaluate(s.world, contact_law_of(s.pipeline), ContactForces::pair_table(s.world));
  const Vec3 fi = s.world.pairs.force[0];
  const Vec3 d = s.world.pairs.branch[0];
  ASSERT_NEAR(d.norm(), 2 * R - 3e-6, 1e-12);
  ASSERT_GT(s.world.pairs.ft[0].norm(), 0);
  const Mat3 expected = -(fi * d.transpose()) / (edge * edge * edge);
  const StressState st = love_weber_stress(s.world);
  EXPECT_LT((st.sigma - expected).norm(), 1e-12 * expected.norm());
}

// The stress servo takes its stress from block sums the contact kernel forms on the way
// (core/pair_stress.hpp); it must equal the full pass bit for bit, at any thread count,
// after friction history, rebuilds and wrapping.
TEST(Stress, KernelBlockSumsEqualTheFullPassBitForBit) {
  for (int threads : {1, 2}) {
    parallel::set_threads(threads);
    // The gas scene declares the servo; skin 0.5 lists pairs for several reduction blocks.
    Simulation s = make_sim(test::random_gas(3000, 0.4, 5), test::gas_scene(), {"effects.neighbor_list.skin=0.5"});
    const auto* contacts = dynamic_cast<const ContactForces*>(s.pipeline.find("contact_forces"));
    ASSERT_TRUE(contacts && contacts->forms_stress_sums()) << "assembly asks the kernel for the servo's sums";
    const auto table = ContactForces::pair_table(s.world);
    KernelStress sums;
    for (int round = 0; round < 4; ++round) {
      s.run_steps(60);
      ContactForces::evaluate(s.world, contact_law_of(s.pipeline), table, &sums);
      ASSERT_TRUE(kernel_stress_current(s.world, &sums));
      ASSERT_GT(sums.blocks.size(), 4u) << "want several reduction blocks";
      const StressState fused = stress_of_this_step(s.world, &sums);
      const StressState full = love_weber_stress(s.world);
      ASSERT_GT(full.sigma.norm(), 0);
      for (int k = 0; k < 9; ++k) EXPECT_EQ(fused.sigma(k), full.sigma(k)) << "threads " << threads << " round " << round;
      for (int k = 0; k < 3; ++k) EXPECT_EQ(fused.stiffness[k], full.stiffness[k]);
    }
    // The sums belong to the step they were formed in: a later step takes the full pass.
    ++s.world.step;
    EXPECT_FALSE(kernel_stress_current(s.world, &sums));
  }
  parallel::set_threads(0);
}

// The kernel's threads take runs of whole 512-pair reduction blocks, cut where the learnt
// shares say. Every cut and thread count must give the one-thread bits: slots, history,
// stress and overlap block sums.
TEST(Stress, KernelGivesTheSameBitsForAnyCut) {
  parallel::set_threads(1);
  Simulation s = make_sim(test::random_gas(3000, 0.4, 7), test::gas_scene(), {"effects.neighbor_list.skin=0.5"});
  s.run_steps(80);
  World& w = s.world;
  const auto table = ContactForces::pair_table(w);
  const Pairs before = w.pairs;
  ASSERT_GT(before.size(), 6 * parallel::reduction_block) << "want several reduction blocks";
  KernelStress sums;
  const auto evaluate = [&](int threads, std::vector<double> share) {
    parallel::set_threads(threads);
    w.pairs = before;
    parallel::RunBalance balance;
    balance.share = std::move(share);
    w.kernel_overlap.wanted_step = w.step;
    ContactForces::evaluate_pairs(w, contact_law_of(s.pipeline), table, balance, &sums);
    gather_pair_forces(w);
    EXPECT_TRUE(kernel_stress_current(w, &sums));
    EXPECT_TRUE(w.kernel_overlap.stamp.is_for(w.step, w.pairs.size()));
  };
  evaluate(1, {});
  const Pairs one = w.pairs;
  const std::vector<PairStressSum> one_stress = sums.blocks;
  const std::vector<KernelOverlap::Block> one_overlap = w.kernel_overlap.blocks;
  const Vec3Array one_f = w.particles.f;
  // Even, uneven, nearly all on one thread, an empty run, more threads than CPUs.
  const std::vector<std::pair<int, std::vector<double>>> cuts = {
      {2, {0.5, 0.5}}, {2, {0.31, 0.69}}, {2, {0.003, 0.997}}, {2, {1.0, 0.0}},
      {3, {0.45, 0.01, 0.54}}, {4, {0.2, 0.3, 0.1, 0.4}}};
  for (const auto& [threads, share] : cuts) {
    evaluate(threads, share);
    const std::string at = "threads " + std::to_string(threads) + " first share " + std::to_string(share[0]);
    EXPECT_EQ(w.pairs.force, one.force) << at;
    EXPECT_EQ(w.pairs.ft, one.ft) << at;
    EXPECT_EQ(w.pairs.fn, one.fn) << at;
    EXPECT_EQ(w.particles.f, one_f) << at;
    ASSERT_EQ(sums.blocks.size(), one_stress.size());
    for (std::size_t b = 0; b < one_stress.size(); ++b) {
      for (int k = 0; k < 9; ++k) EXPECT_EQ(sums.blocks[b].s(k), one_stress[b].s(k)) << at << " block " << b;
      for (int k = 0; k < 3; ++k) EXPECT_EQ(sums.blocks[b].k[k], one_stress[b].k[k]) << at << " block " << b;
      EXPECT_EQ(w.kernel_overlap.blocks[b].ratio, one_overlap[b].ratio) << at << " block " << b;
      EXPECT_EQ(w.kernel_overlap.blocks[b].pair, one_overlap[b].pair) << at << " block " << b;
    }
  }
  parallel::set_threads(0);
}

TEST(Stress, KernelFormsNoSumsUnlessTheServoIsDeclared) {
  Simulation s = make_sim(test::random_gas(200, 0.35, 5), test::scene_yaml(test::all_effects));
  auto* contacts = dynamic_cast<ContactForces*>(s.pipeline.find("contact_forces"));
  ASSERT_TRUE(contacts);
  contacts->run(s.world);
  EXPECT_FALSE(contacts->forms_stress_sums());
  EXPECT_FALSE(kernel_stress_current(s.world, &contacts->stress_sums()));
  EXPECT_TRUE(contacts->stress_sums().blocks.empty());
}

TEST(SampleState, PorosityCoordinationAndEnergy) {
  const double edge = 1e-3, R = 1e-4;
  World w = cube_world(edge, {Vec3(2e-4, 2e-4, 2e-4), Vec3(2e-4 + 2 * R - 1e-6, 2e-4, 2e-4), Vec3(7e-4, 7e-4, 7e-4)},
                       {R, R, R});
  w.particles.v[2] = Vec3(0.1, 0, 0);
  Simulation s = make_sim(std::move(w), scene_yaml("  neighbor_list: {}\n  contact_forces: {}\n"));
  ContactForces::evaluate(s.world, contact_law_of(s.pipeline), ContactForces::pair_table(s.world));
  EXPECT_NEAR(porosity(s.world), 1 - 3 * 4.0 / 3.0 * std::numbers::pi * R * R * R / 1e-9, 1e-15);
  const ContactCounts cc = count_contacts(s.world);
  EXPECT_EQ(cc.contacts, 1u);
  EXPECT_EQ(cc.by_group_pair[0], 1u);
  const double m = 2600 * 4.0 / 3.0 * std::numbers::pi * R * R * R;
  EXPECT_NEAR(kinetic_energy(s.world), 0.5 * m * 0.01, 1e-25);
  // Two touching spheres: each carries the full contact force unbalanced => ratio 1.
  EXPECT_NEAR(unbalanced_force_ratio(s.world), 1.0, 1e-12);
}

}  // namespace
}  // namespace hydem
