// Local damping: every force and torque component loses c |F_k| against the sign of its
// velocity (spin) component, and nothing where that component is zero. The vectorised
// sweep gives the closed form's bits, over all particles and over the runs between clump
// members, with and without the energy ledger.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>

#include "effects/local_damping.hpp"
#include "support/test_world.hpp"

namespace hydem {
namespace {

// Forces, torques, velocities and spins of both signs, with exact zeros (+0 and -0) among
// the velocity and spin components. 1001 particles: the sweep's chunks and vector tails.
World moving_world() {
  std::vector<Vec3> x;
  std::vector<double> r;
  for (int k = 0; k < 1001; ++k) {
    x.emplace_back(1e-4 * (k % 10), 1e-4 * ((k / 10) % 10), 1e-4 * (k / 100));
    r.push_back(4e-5);
  }
  World w = test::cube_world(1e-3, x, r);
  w.particles.allocate_rotation();
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const auto some = [&](int k, int d) { return (k + d) % 7 == 0 ? 0.0 : (k + d) % 11 == 0 ? -0.0 : u(rng); };
  Particles& p = w.particles;
  for (int k = 0; k < 1001; ++k)
    for (int d = 0; d < 3; ++d) {
      p.f[k][d] = 3.0 * u(rng);
      p.torque[k][d] = 1e-4 * u(rng);
      p.v[k][d] = some(k, d);
      p.omega[k][d] = 50.0 * some(k, d + 1);
    }
  return w;
}

double damped(double f, double v, double c) {
  const double sign = v > 0 ? 1.0 : v < 0 ? -1.0 : 0.0;
  return f - c * std::abs(f) * sign;
}

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

void expect_closed_form(const World& before, const World& after, double c) {
  for (std::size_t k = 0; k < before.particles.size(); ++k)
    for (int d = 0; d < 3; ++d) {
      const Particles& p = before.particles;
      ASSERT_TRUE(same_bits(after.particles.f[k][d], damped(p.f[k][d], p.v[k][d], c))) << "force of " << k;
      ASSERT_TRUE(same_bits(after.particles.torque[k][d], damped(p.torque[k][d], p.omega[k][d], c)))
          << "torque of " << k;
    }
}

TEST(LocalDamping, EachComponentLosesCTimesItsMagnitudeAgainstItsVelocity) {
  const World before = moving_world();
  World w = before;
  LocalDamping damping(0.7);
  damping.run(w);
  expect_closed_form(before, w, 0.7);
  // Spot checks of the law itself: against the motion, and nothing without motion.
  for (std::size_t k = 0; k < w.particles.size(); ++k)
    for (int d = 0; d < 3; ++d) {
      const double f0 = before.particles.f[k][d], v = before.particles.v[k][d];
      if (v == 0) EXPECT_TRUE(same_bits(w.particles.f[k][d], f0));
      else EXPECT_LT((w.particles.f[k][d] - f0) * v, 0.0);
    }
}

TEST(LocalDamping, TheLedgerPathGivesTheSameBitsAndBooksTheChange) {
  const World before = moving_world();
  World w = before;
  w.ledger.active = true;
  LocalDamping damping(0.3);
  damping.run(w);
  expect_closed_form(before, w, 0.3);
  for (std::size_t k = 0; k < w.particles.size(); ++k) {
    EXPECT_EQ(w.ledger.damping_force[k], w.particles.f[k] - before.particles.f[k]);
    EXPECT_EQ(w.ledger.damping_torque[k], w.particles.torque[k] - before.particles.torque[k]);
  }
}

// acts_on: translation: the forces get the closed form, the torques keep their bits, and the
// ledger books no rotational damping.
TEST(LocalDamping, TranslationOnlyLeavesTheTorquesAlone) {
  const World before = moving_world();
  World w = before;
  w.ledger.active = true;
  LocalDamping damping(0.7, false);
  damping.run(w);
  for (std::size_t k = 0; k < w.particles.size(); ++k)
    for (int d = 0; d < 3; ++d) {
      const Particles& p = before.particles;
      ASSERT_TRUE(same_bits(w.particles.f[k][d], damped(p.f[k][d], p.v[k][d], 0.7))) << "force of " << k;
      ASSERT_TRUE(same_bits(w.particles.torque[k][d], p.torque[k][d])) << "torque of " << k;
      ASSERT_EQ(w.ledger.damping_torque[k][d], 0.0);
    }
}

// Clump members are left to the clumps effect (it damps each clump as one body); the runs
// of other particles between them get the closed form.
TEST(LocalDamping, ClumpMembersAreLeftAloneAndTheRestDamped) {
  const World before = moving_world();
  World w = before;
  w.clump_of.assign(w.particles.size(), -1);
  for (std::size_t k = 0; k < w.clump_of.size(); ++k)
    if (k % 5 < 2 || (k > 400 && k < 460)) w.clump_of[k] = static_cast<std::int32_t>(k / 5);
  LocalDamping damping(0.7);
  damping.run(w);
  std::size_t members = 0;
  for (std::size_t k = 0; k < w.particles.size(); ++k)
    for (int d = 0; d < 3; ++d) {
      const Particles& p = before.particles;
      const bool member = w.clump_of[k] >= 0;
      members += member && d == 0;
      const double f = member ? p.f[k][d] : damped(p.f[k][d], p.v[k][d], 0.7);
      const double t = member ? p.torque[k][d] : damped(p.torque[k][d], p.omega[k][d], 0.7);
      ASSERT_TRUE(same_bits(w.particles.f[k][d], f)) << "force of " << k;
      ASSERT_TRUE(same_bits(w.particles.torque[k][d], t)) << "torque of " << k;
    }
  EXPECT_GT(members, 400u);
}

}  // namespace
}  // namespace hydem
