// Rolling resistance (effect rolling_resistance): the EPSD spring against closed forms,
// the smaller coefficient of two materials, torques equal and opposite, nothing changed
// when its coefficients are zero, thread invariance and an exact resume.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "core/parallel.hpp"
#include "effects/contact_forces.hpp"
#include "loops/force_gather.hpp"
#include "stepping/stiffness_time_step.hpp"
#include "support/random_gas.hpp"
#include "support/same_bits.hpp"
#include "support/save_and_resume.hpp"

namespace hydem {
namespace {

using test::cube_world;
using test::make_sim;
using test::scene_yaml;

constexpr double R = 1e-4;
constexpr double overlap = 1e-6;

std::string rolling(double mu_sand, double mu_hydrate, double damping_ratio = 0, const char* stiffness = "normal") {
  return "  rolling_resistance: {coefficient: {sand: " + std::to_string(mu_sand) + ", hydrate: " +
         std::to_string(mu_hydrate) + "}, damping_ratio: " + std::to_string(damping_ratio) +
         ", stiffness: " + stiffness + "}\n";
}

// Two spheres touching along x at a fixed overlap (no translation: they stay put); the
// second sphere's group is `group_j`.
Simulation touching_pair(const std::string& effect, std::uint16_t group_j = 0) {
  const Vec3 c(1e-3, 1e-3, 1e-3);
  World w = cube_world(2e-3, {c, c + Vec3(2 * R - overlap, 0, 0)}, {R, R}, {0, group_j});
  return make_sim(std::move(w), scene_yaml("  neighbor_list: {}\n  contact_forces: {}\n  coulomb_friction: {}\n"
                                           "  rotation: {}\n" + effect, 0.5));
}

// One step of the pair's force and gather phases with the spins held at the given values.
void force_step(Simulation& s, Stage& rolling_stage, const Vec3& omega_i, const Vec3& omega_j) {
  World& w = s.world;
  w.particles.omega[0] = omega_i;
  w.particles.omega[1] = omega_j;
  parallel::RunBalance even;
  ContactForces::evaluate_pairs(w, contact_law_of(s.pipeline), ContactForces::pair_table(w), even);
  rolling_stage.run(w);
  gather_pair_forces(w);
}

// k_r of the equal-sphere pair: 2.25 k_n mu_r^2 R*^2, or k_t R*^2 (stiffness: shear).
double rolling_stiffness(const World& w, std::size_t q, double mu_r, bool shear) {
  const auto pc = ContactForces::pair_table(w)[w.particles.material[w.pairs.i[q]] * w.table.materials.size() +
                                                w.particles.material[w.pairs.j[q]]];
  const double r_star = R / 2, a = std::sqrt(r_star * overlap);
  const double kn = 2.0 * pc.e_star * a, kt = 8.0 * pc.g_star * a;
  return (shear ? kt : 2.25 * mu_r * mu_r * kn) * r_star * r_star;
}

class RollingStiffness : public ::testing::TestWithParam<bool> {};

TEST_P(RollingStiffness, ElasticSpringHasTheDeclaredStiffness) {
  const bool shear = GetParam();
  const char* stiffness = shear ? "shear" : "normal";
  Simulation s = touching_pair(rolling(0.1, 0.1, 0, stiffness));
  Simulation none = touching_pair(rolling(0.0, 0.0));  // the same pair without rolling resistance
  Stage& stage = *s.pipeline.find("rolling_resistance");
  Stage& no_stage = *none.pipeline.find("rolling_resistance");
  const double w_z = 1e-3, dt = s.world.dt;
  const int n = 5;
  for (int k = 0; k < n; ++k) {
    force_step(s, stage, Vec3(0, 0, w_z), Vec3::Zero());
    force_step(none, no_stage, Vec3(0, 0, w_z), Vec3::Zero());
  }
  const Pairs& c = s.world.pairs;
  const double kr = rolling_stiffness(s.world, 0, 0.1, shear);
  const double expected = -kr * w_z * dt * n;  // resists i's rolling relative to j
  ASSERT_LT(std::abs(expected), 0.1 * (R / 2) * c.fn[0]) << "the test must stay below the cap";
  EXPECT_NEAR(c.rolling_spring[0][2] / expected, 1.0, 1e-12);
  EXPECT_EQ(c.rolling_spring[0][0], 0.0);
  EXPECT_EQ(c.rolling_spring[0][1], 0.0);
  EXPECT_NEAR(c.rolling_spring[0][3] / kr, 1.0, 1e-12);
  // Its moment on the spheres, on top of the friction's torques: +M on i, -M on j.
  const Particles& p = s.world.particles;
  const Particles& p0 = none.world.particles;
  EXPECT_NEAR((p.torque[0].z() - p0.torque[0].z()) / expected, 1.0, 1e-9);
  EXPECT_NEAR((p.torque[1].z() - p0.torque[1].z()) / -expected, 1.0, 1e-9);
}

INSTANTIATE_TEST_SUITE_P(RollingResistance, RollingStiffness, ::testing::Values(false, true),
                         [](const auto& info) { return info.param ? "Shear" : "Normal"; });

TEST(RollingResistance, TheStiffnessTimeStepCountsTheRollingSpring) {
  // One contact: the rotational estimate is sqrt(I / (k_t l^2 + k_r)), with the k_r the
  // spring was stored with (shear stiffness, the larger, so that the change is clear).
  Simulation s = touching_pair(rolling(0.1, 0.1, 0, "shear"));
  Simulation none = touching_pair(rolling(0.0, 0.0));
  Stage& stage = *s.pipeline.find("rolling_resistance");
  Stage& no_stage = *none.pipeline.find("rolling_resistance");
  force_step(s, stage, Vec3(0, 0, 1e-3), Vec3::Zero());
  force_step(none, no_stage, Vec3(0, 0, 1e-3), Vec3::Zero());
  const double kr = rolling_stiffness(s.world, 0, 0.1, true);
  const double I = 1.0 / s.world.particles.inv_inertia[0];
  const double without = stiffness_times(none.world, none.pipeline).rotational;
  const double ktl2 = I / (without * without);
  EXPECT_NEAR(stiffness_times(s.world, s.pipeline).rotational / std::sqrt(I / (ktl2 + kr)), 1.0, 1e-12);
  EXPECT_LT(stiffness_times(s.world, s.pipeline).rotational, without);
}

TEST(RollingResistance, TwistIsNotRolling) {
  Simulation s = touching_pair(rolling(0.1, 0.1));
  Stage& stage = *s.pipeline.find("rolling_resistance");
  for (int k = 0; k < 5; ++k) force_step(s, stage, Vec3(1.0, 0, 0), Vec3::Zero());  // spin about the normal
  EXPECT_EQ(s.world.pairs.rolling_spring[0].head<3>().norm(), 0.0);
}

TEST(RollingResistance, MomentIsCappedAtMuRTimesRStarTimesFn) {
  Simulation s = touching_pair(rolling(0.1, 0.1));
  Stage& stage = *s.pipeline.find("rolling_resistance");
  // Equal and opposite spins about y: pure rolling (the contact points move together).
  for (int k = 0; k < 2000; ++k) force_step(s, stage, Vec3(0, 2000.0, 0), Vec3(0, -2000.0, 0));
  const Pairs& c = s.world.pairs;
  EXPECT_NEAR(c.rolling_spring[0].head<3>().norm() / (0.1 * (R / 2) * c.fn[0]), 1.0, 1e-12);
  EXPECT_LT(c.rolling_spring[0][1], 0.0);
}

TEST(RollingResistance, AContactUsesTheSmallerCoefficient) {
  Simulation s = touching_pair(rolling(0.2, 0.05), 1);  // sand on hydrate
  Stage& stage = *s.pipeline.find("rolling_resistance");
  for (int k = 0; k < 2000; ++k) force_step(s, stage, Vec3(0, 2000.0, 0), Vec3(0, -2000.0, 0));
  const Pairs& c = s.world.pairs;
  const double r_star = R * R / (2 * R);
  EXPECT_NEAR(c.rolling_spring[0].head<3>().norm() / (0.05 * r_star * c.fn[0]), 1.0, 1e-12);
}

TEST(RollingResistance, TheSpringGoesWhenTheContactOpens) {
  Simulation s = touching_pair(rolling(0.1, 0.1));
  Stage& stage = *s.pipeline.find("rolling_resistance");
  for (int k = 0; k < 5; ++k) force_step(s, stage, Vec3(0, 0, 1e-3), Vec3::Zero());
  ASSERT_GT(s.world.pairs.rolling_spring[0].head<3>().norm(), 0.0);
  s.world.particles.x[1].x() += 2 * overlap;  // apart
  force_step(s, stage, Vec3(0, 0, 1e-3), Vec3::Zero());
  EXPECT_EQ(s.world.pairs.rolling_spring[0], Vec4::Zero());
  EXPECT_EQ(s.world.particles.torque[0], Vec3::Zero());
}

TEST(RollingResistance, ViscousPartDampsOnlyBelowTheCap) {
  Simulation elastic = touching_pair(rolling(0.1, 0.1, 0.0));
  Simulation damped = touching_pair(rolling(0.1, 0.1, 0.5));
  Stage& se = *elastic.pipeline.find("rolling_resistance");
  Stage& sd = *damped.pipeline.find("rolling_resistance");
  force_step(elastic, se, Vec3(0, 0, 1e-3), Vec3::Zero());
  force_step(damped, sd, Vec3(0, 0, 1e-3), Vec3::Zero());
  // The same spring; the damped pair adds -C_r omega_roll to it.
  EXPECT_EQ(elastic.world.pairs.rolling_spring[0], damped.world.pairs.rolling_spring[0]);
  const Particles& p = damped.world.particles;
  const double I = 1.0 / p.inv_inertia[0] + R * R / p.inv_mass[0];  // about the contact point
  const double c_r = 2 * 0.5 * std::sqrt(rolling_stiffness(damped.world, 0, 0.1, false) * I / 2);
  EXPECT_NEAR((p.torque[0].z() - elastic.world.particles.torque[0].z()) / (-c_r * 1e-3), 1.0, 1e-9);
  // Rolled until the springs sit at their cap: no viscous part, the same moments.
  for (int k = 0; k < 2000; ++k) {
    force_step(elastic, se, Vec3(0, 0, 2000.0), Vec3(0, 0, -2000.0));
    force_step(damped, sd, Vec3(0, 0, 2000.0), Vec3(0, 0, -2000.0));
  }
  const Pairs& c = damped.world.pairs;
  ASSERT_NEAR(c.rolling_spring[0].head<3>().norm() / (0.1 * (R / 2) * c.fn[0]), 1.0, 1e-12);
  EXPECT_EQ(p.torque[0], elastic.world.particles.torque[0]);
  EXPECT_EQ(p.torque[1], elastic.world.particles.torque[1]);
}

// A gas whose scene declares rolling resistance with the given coefficient.
Simulation rolling_gas(double mu_r, std::uint64_t seed = 7) {
  std::string scene = test::gas_scene();
  if (mu_r >= 0) scene += rolling(mu_r, mu_r);
  return make_sim(test::random_gas(600, 0.35, seed), scene);
}

using test::expect_identical;
using test::same_bits;

TEST(RollingResistance, ZeroCoefficientsChangeNoBitOfTheMotion) {
  parallel::set_threads(1);
  Simulation without = rolling_gas(-1);
  Simulation zero = rolling_gas(0.0);
  without.run_steps(400);
  zero.run_steps(400);
  expect_identical(without.world, zero.world);
  parallel::set_threads(0);
}

TEST(RollingResistance, ChangesTheSpinsWhenDeclared) {
  parallel::set_threads(1);
  Simulation without = rolling_gas(-1);
  Simulation with = rolling_gas(0.2);
  without.run_steps(400);
  std::size_t spring_steps = 0;  // loaded springs, summed over the steps
  for (int k = 0; k < 400; ++k) {
    with.run_steps(1);
    for (const Vec4& s : with.world.pairs.rolling_spring) spring_steps += s[3] > 0;
  }
  EXPECT_FALSE(same_bits(without.world.particles.omega, with.world.particles.omega));
  EXPECT_GT(spring_steps, 5000u) << "the gas must load rolling springs";
  parallel::set_threads(0);
}

TEST(RollingResistance, OneTwoAndFourThreadsGiveTheSameBits) {
  parallel::set_threads(1);
  Simulation one = rolling_gas(0.2);
  one.run_steps(500);
  ASSERT_GE(one.world.neighbors.stats.builds, 3u) << "the springs must be carried through rebuilds";
  for (int t : {2, 4}) {
    parallel::set_threads(t);
    Simulation other = rolling_gas(0.2);
    other.run_steps(500);
    SCOPED_TRACE("threads " + std::to_string(t));
    expect_identical(one.world, other.world);
    EXPECT_TRUE(same_bits(one.world.pairs.rolling_spring, other.world.pairs.rolling_spring));
  }
  parallel::set_threads(0);
}

TEST(RollingResistance, ResumeFromASavedStateIsExact) {
  parallel::set_threads(2);
  Simulation straight = rolling_gas(0.2, 11);
  straight.run_steps(600);
  Simulation first = rolling_gas(0.2, 11);
  first.run_steps(300);
  Simulation second = test::saved_and_resumed(first, test::gas_scene() + rolling(0.2, 0.2), "rolling_resume");
  second.run_steps(300);
  expect_identical(straight.world, second.world);
  EXPECT_TRUE(same_bits(straight.world.pairs.rolling_spring, second.world.pairs.rolling_spring));
  parallel::set_threads(0);
}

TEST(RollingResistance, AStateLoadedWithoutTheEffectDropsItsSprings) {
  // Saved with rolling resistance, resumed under a scene without it: no stale springs are
  // carried, counted by the stiffness time step or stored again.
  Simulation first = rolling_gas(0.2, 11);
  first.run_steps(200);
  ASSERT_FALSE(first.world.pairs.rolling_spring.empty());
  Simulation second = test::saved_and_resumed(first, test::gas_scene(), "rolling_drop");
  EXPECT_TRUE(second.world.pairs.rolling_spring.empty());
  second.run_steps(10);
  EXPECT_TRUE(second.world.pairs.rolling_spring.empty());
}

}  // namespace
}  // namespace hydem
