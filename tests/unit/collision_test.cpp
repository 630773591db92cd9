// Energy in binary collisions: elastic head-on recovers kinetic energy; friction only
// dissipates.
#include <gtest/gtest.h>

#include <cstdio>

#include "observables/sample_state.hpp"
#include "support/test_world.hpp"

namespace hydem {
namespace {

using test::cube_world;
using test::make_sim;
using test::scene_yaml;

// Runs until the pair has separated after first touching; returns the max number of steps used.
std::uint64_t collide(Simulation& s, std::uint64_t max_steps) {
  bool touched = false;
  for (std::uint64_t k = 0; k < max_steps; ++k) {
    s.pipeline.step(s.world);
    const bool now = !s.world.pairs.fn.empty() && s.world.pairs.fn[0] > 0;
    touched = touched || now;
    if (touched && !now) return k;
  }
  return max_steps;
}

TEST(Collision, UndampedHeadOnRecoversKineticEnergy) {
  const double R = 1e-4;
  const Vec3 c(1e-3, 1e-3, 1e-3);
  World w = cube_world(2e-3, {c, c + Vec3(2 * R + 1e-7, 0, 0)}, {R, R});
  w.particles.v[0] = Vec3(0.05, 0, 0);
  w.particles.v[1] = Vec3(-0.05, 0, 0);
  Simulation s = make_sim(std::move(w), scene_yaml("  neighbor_list: {}\n  contact_forces: {}\n  translation: {}\n",
                                                   0.75, "timestep: {safety: 0.05}\n"));
  const double ke0 = kinetic_energy(s.world);
  const auto steps = collide(s, 200000);
  ASSERT_LT(steps, 200000u);
  EXPECT_NEAR(kinetic_energy(s.world) / ke0, 1.0, 1e-4);
  EXPECT_LT(s.world.particles.v[0].x(), 0);  // bounced back
}

TEST(Collision, ObliqueImpactWithFrictionLosesEnergyAndNeverGains) {
  const double R = 1e-4;
  const Vec3 c(1e-3, 1e-3, 1e-3);
  World w = cube_world(2e-3, {c, c + Vec3(2 * R + 1e-7, 0.6 * R, 0)}, {R, R});
  w.particles.v[0] = Vec3(0.1, 0.05, 0);
  w.particles.v[1] = Vec3(-0.1, -0.05, 0);
  Simulation s = make_sim(std::move(w), scene_yaml(test::all_effects, 0.3, "timestep: {safety: 0.05}\n"));
  const double ke0 = kinetic_energy(s.world);
  // Total energy = kinetic + Hertz elastic (2/5 F_n u) + tangential spring (F_t^2 / 2k_t).
  double previous = ke0;
  bool touched = false;
  for (int k = 0; k < 200000; ++k) {
    s.pipeline.step(s.world);
    const Pairs& p = s.world.pairs;
    if (p.fn.empty()) continue;
    if (p.fn[0] <= 0 && touched) break;
    if (p.fn[0] <= 0) continue;
    touched = true;
    // Compare kinetic energies only when apart to stay exact; during contact check the
    // kinetic energy never exceeds the initial one.
    const double ke = kinetic_energy(s.world);
    EXPECT_LE(ke, ke0 * (1 + 1e-9));
    previous = ke;
  }
  ASSERT_TRUE(touched);
  const double ke1 = kinetic_energy(s.world);
  EXPECT_LT(ke1, ke0 * (1 - 1e-3));  // friction dissipated a measurable amount
  EXPECT_GT(ke1, 0.0);
  (void)previous;
  // Spin was created by the tangential force.
  EXPECT_GT(s.world.particles.omega[0].norm(), 0);
}


// Restitution of a head-on impact under contact dashpots at ratio zeta; checks on every
// step that the pair's force never pulls the spheres together.
double restitution_with_dashpots(double zeta, double speed) {
  const double R = 1e-4;
  const Vec3 c(1e-3, 1e-3, 1e-3);
  World w = cube_world(2e-3, {c, c + Vec3(2 * R + 1e-7, 0, 0)}, {R, R});
  w.particles.v[0] = Vec3(speed, 0, 0);
  w.particles.v[1] = Vec3(-speed, 0, 0);
  Simulation s = make_sim(std::move(w), scene_yaml("  neighbor_list: {}\n  contact_forces: {}\n  translation: {}\n"
                                                   "  contact_damping: {damping_ratio: " + std::to_string(zeta) + "}\n",
                                                   0.75, "timestep: {method: fixed, dt: 5.0e-9}\n"));  // 0.05 x Rayleigh
  bool touched = false;
  for (int k = 0; k < 400000; ++k) {
    s.pipeline.step(s.world);
    const Pairs& p = s.world.pairs;
    const bool now = !p.fn.empty() && p.fn[0] > 0;
    if (now) {
      EXPECT_LE(p.force[0].x(), 0.0) << "step " << k << ": the force on sphere 0 pulls it towards 1";
    }
    touched = touched || now;
    if (touched && !now) break;
  }
  EXPECT_TRUE(touched);
  return (s.world.particles.v[1].x() - s.world.particles.v[0].x()) / (2 * speed);
}

// Hertz with c = 2 zeta sqrt(m* k_n(u)): the restitution depends on zeta, not on the
// impact speed (the dashpot scales with the contact as the spring does).
TEST(Collision, DashpotsTakeEnergyWithARestitutionIndependentOfSpeed) {
  const double slow = restitution_with_dashpots(0.3, 0.05), fast = restitution_with_dashpots(0.3, 0.2);
  EXPECT_GT(slow, 0.2);
  EXPECT_LT(slow, 0.9);
  std::printf("restitution at zeta 0.3: %.4f at 0.05 m/s, %.4f at 0.2 m/s\n", slow, fast);
  EXPECT_NEAR(fast / slow, 1.0, 5e-3);
  EXPECT_GT(restitution_with_dashpots(0.1, 0.05), slow);  // less damping, more bounce
}

}  // namespace
}  // namespace hydem
