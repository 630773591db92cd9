// Which motion local damping acts on, against a closed form: a hydrate wedged between two
// grains and spun fast enough that both contacts slide, and each sliding contact resists
// the spin with a
// constant moment mu F_n l (l = r - u/2, the lever the kernel takes). The grains are made
// 1000 times denser than sand, so the friction they feel moves and turns them by nothing
// that matters over the window, and the overlaps, F_n and the lever stay fixed; the spin
// is fast enough that both contacts slide from the first step. With the default
// law the moment is also damped: T - c |T| sign(omega) = -(1 + c) 2 mu F_n l, so
// d omega/dt = -(1 + c) 2 mu F_n l / I; with `acts_on: translation` the torques are left
// alone and d omega/dt = -2 mu F_n l / I. The leapfrog is exact for a constant moment.
// (Local damping needs translation declared; the hydrate's two friction forces cancel.)
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "support/hydrate_chain.hpp"

namespace hydem {
namespace {

constexpr double R = 1e-4, r = 2e-5;  // grain, hydrate (k = 0.2)
constexpr double u_over_r = 0.05;     // overlap of the two contacts of hydrate 1
constexpr double c = 0.7;             // local damping
constexpr double omega0 = 1e8;        // spin about x [rad/s]: the spring caps within a step

std::string scene(const std::string& damping) {
  return "materials:\n"
         "  sand: {shear_modulus: 3.0e10, poisson: 0.27, density: 2.6e6, friction: 0.75}\n"
         "  hydrate: {shear_modulus: 3.3e9, poisson: 0.317, density: 900, friction: 0.75}\n"
         "groups:\n  sand: {material: sand}\n  hydrate: {material: hydrate}\n"
         "effects:\n  neighbor_list: {skin: 0.5}\n  contact_forces: {}\n  coulomb_friction: {}\n  translation: {}\n"
         "  rotation: {}\n"
         "  local_damping: " + damping + "\n"
         "timestep: {method: rayleigh, safety: 0.3}\n";
}

// The hydrate's spin deceleration while both contacts slide [rad/s^2], from Hertz.
double sliding_deceleration() {
  const double e_star = 1.0 / ((1 - 0.317 * 0.317) / (2 * 3.3e9 * 1.317) + (1 - 0.27 * 0.27) / (2 * 3.0e10 * 1.27));
  const double r_star = R * r / (R + r), u = u_over_r * r;
  const double fn = 4.0 / 3.0 * e_star * std::sqrt(r_star) * std::pow(u, 1.5);
  const double inertia = 0.4 * (900 * 4.0 / 3.0 * std::numbers::pi * r * r * r) * r * r;
  return 2 * 0.75 * fn * (r - 0.5 * u) / inertia;
}

// The measured deceleration of hydrate 1 between steps 3 and 13 (it stops within ~20 steps
// under the default law), and its spin at the end.
std::pair<double, double> measured(const std::string& damping) {
  Simulation sim = test::make_sim(test::sand_hydrate_chain(R, r, {u_over_r, u_over_r, u_over_r, u_over_r}), scene(damping));
  sim.world.particles.omega[1] = Vec3(omega0, 0, 0);
  sim.run_steps(3);
  const double w1 = sim.world.particles.omega[1].x();
  sim.run_steps(10);
  const double w2 = sim.world.particles.omega[1].x();
  return {(w1 - w2) / (10 * sim.world.dt), w2};
}

TEST(SlidingSpinDamping, TheDefaultLawDampsTheContactsMomentByOnePlusC) {
  const auto [decel, end] = measured("{coefficient: 0.7}");
  ASSERT_GT(end, 0.0) << "still spinning the same way";
  EXPECT_NEAR(decel / sliding_deceleration(), 1 + c, 1e-9);
}

TEST(SlidingSpinDamping, TranslationOnlyLeavesTheSpinToTheContacts) {
  const auto [decel, end] = measured("{coefficient: 0.7, acts_on: translation}");
  ASSERT_GT(end, 0.0);
  EXPECT_NEAR(decel / sliding_deceleration(), 1.0, 1e-9);
}

}  // namespace
}  // namespace hydem
