// The contact dashpot (effect contact_damping) against the closed form of a damped
// oscillator. A hydrate sits between two grains in a periodic chain, both contacts at the
// same overlap, so it rests in equilibrium. The grains are made 1000 times denser than
// sand, so they stay put. Pushed along the chain (normal) or across it (tangential,
// friction declared, the springs sticking), the hydrate is a mass m on two springs k in
// parallel with two dashpots c = 2 zeta sqrt(m* k): a damped oscillator of ratio
//     zeta_eff = 2 c / (2 sqrt(2 k m)) = sqrt(2) zeta sqrt(m*/m),
// whose successive swings fall by exp(2 pi zeta_eff / sqrt(1 - zeta_eff^2)). The amplitude
// is 1e-5 of the overlap, so the Hertz and Mindlin springs are linear to that order.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

#include "laws/viscous_dashpot.hpp"
#include "support/hydrate_chain.hpp"

namespace hydem {
namespace {

constexpr double R = 1e-4, r = 2e-5;  // grain, hydrate (k = 0.2)
constexpr double u_over_r = 0.05;     // overlap of every contact of the chain
constexpr double zeta = 0.05;

std::string scene(bool friction, const std::string& damping) {
  return "materials:\n"
         "  sand: {shear_modulus: 3.0e10, poisson: 0.27, density: 2.6e6, friction: 0.75}\n"
         "  hydrate: {shear_modulus: 3.3e9, poisson: 0.317, density: 900, friction: 0.75}\n"
         "groups:\n  sand: {material: sand}\n  hydrate: {material: hydrate}\n"
         "effects:\n  neighbor_list: {skin: 0.5}\n  contact_forces: {}\n  translation: {}\n" +
         std::string(friction ? "  coulomb_friction: {}\n" : "") + "  contact_damping: " + damping + "\n" +
         "timestep: {method: stiffness, safety: 0.005}\n";
}

// The swings of hydrate 1 along axis a after a kick along it: each maximum of its
// displacement minus the minimum that follows. Differences, because the incremental
// tangential spring counts the kick's first half step, so the hydrate comes to rest dt v0
// from where it started: a constant offset the peaks alone would read as extra damping.
std::vector<double> swings(bool friction, int axis, const std::string& damping, int n_swings) {
  Simulation sim = test::make_sim(test::sand_hydrate_chain(R, r, {u_over_r, u_over_r, u_over_r, u_over_r}),
                                  scene(friction, damping));
  sim.world.particles.v[1][axis] = 1e-3;  // any small speed: the amplitude is what it is
  std::vector<double> found;
  double before = 0, now = 0, high = 0;
  bool have_high = false;
  for (int step = 0; step < 2000000 && static_cast<int>(found.size()) < n_swings; ++step) {
    sim.run_steps(1);
    const double next = sim.world.particles.x[1][axis];
    if (step > 1 && now > before && now >= next) high = now, have_high = true;
    if (step > 1 && now < before && now <= next && have_high) {
      found.push_back(high - now);
      have_high = false;
    }
    before = now;
    now = next;
  }
  return found;
}

double hydrate_over_m_star() {  // m / m*: the grains' mass counts a little
  const double m_h = 900 * r * r * r, m_g = 2.6e6 * R * R * R;
  return m_h / (m_h * m_g / (m_h + m_g));
}

// The loaded chain pushes a hydrate that moves sideways further out: its two contact
// forces F_n, tilted by x / d (d the centre distance), take 2 F_n / d off the two springs'
// 2 k_t, which raises zeta_eff by 1 / sqrt(1 - F_n / (k_t d)). With F_n = 2/3 k_n u
// (Hertz) and k_t / k_n = 4 G* / E*, that ratio is 2/3 (u / d) E* / (4 G*).
double sideways_softening() {
  const double e_star = 1.0 / ((1 - 0.317 * 0.317) / (2 * 3.3e9 * 1.317) + (1 - 0.27 * 0.27) / (2 * 3.0e10 * 1.27));
  const double g_star = 1.0 / ((2 - 0.317) / 3.3e9 + (2 - 0.27) / 3.0e10);
  const double u = u_over_r * r, d = R + r - u;
  return 1.0 / std::sqrt(1.0 - 2.0 / 3.0 * (u / d) * e_star / (4 * g_star));
}

double expected_peak_ratio(double softening = 1.0) {
  const double z = std::sqrt(2.0) * zeta / std::sqrt(hydrate_over_m_star()) * softening;
  return std::exp(2 * std::numbers::pi * z / std::sqrt(1 - z * z));
}

TEST(DashpotOscillator, NormalSwingsFallAsTheDampedOscillatorsDo) {
  const auto p = swings(false, 2, "{damping_ratio: 0.05}", 4);
  ASSERT_EQ(p.size(), 4u);
  for (std::size_t k = 0; k + 1 < p.size(); ++k) EXPECT_NEAR(p[k] / p[k + 1] / expected_peak_ratio(), 1.0, 5e-4) << k;
}

TEST(DashpotOscillator, TangentialSwingsFallAsTheDampedOscillatorsDo) {
  const auto p = swings(true, 0, "{damping_ratio: 0.05}", 4);
  ASSERT_EQ(p.size(), 4u);
  for (std::size_t k = 0; k + 1 < p.size(); ++k)
    EXPECT_NEAR(p[k] / p[k + 1] / expected_peak_ratio(sideways_softening()), 1.0, 5e-4) << k;
}

TEST(DashpotOscillator, WithoutTheTangentialDashpotTheSidewaysSwingKeepsItsAmplitude) {
  const auto p = swings(true, 0, "{damping_ratio: 0.05, tangential: false}", 3);
  ASSERT_EQ(p.size(), 3u);
  EXPECT_NEAR(p[2] / p[0], 1.0, 1e-3);
}

// The largest amplitude of hydrate 1 along the chain over the last 200 of `steps` steps at
// a fixed dt, after a kick, against the kick's first swing.
double growth_at(double dt, double ratio, int steps) {
  char fixed[96];
  std::snprintf(fixed, sizeof fixed, "timestep: {method: fixed, dt: %.17g}\n", dt);
  std::string yaml = scene(false, "{damping_ratio: " + std::to_string(ratio) + "}");
  yaml = yaml.substr(0, yaml.find("timestep:")) + fixed;
  Simulation sim = test::make_sim(test::sand_hydrate_chain(R, r, {u_over_r, u_over_r, u_over_r, u_over_r}), yaml);
  const double z0 = sim.world.particles.x[1].z();
  sim.world.particles.v[1].z() = 1e-6;  // a swing of ~1e-14 m: the Hertz springs stay linear
  double first = 0, last = 0;
  for (int k = 0; k < steps; ++k) {
    sim.run_steps(1);
    const double a = std::abs(sim.world.particles.x[1].z() - z0);
    if (k < 20) first = std::max(first, a);
    if (k >= steps - 200) last = std::max(last, a);
  }
  return last / first;
}

TEST(DashpotOscillator, TheLeapfrogWithDashpotsIsStableJustBelowTheClosedFormLimitAndNotAbove) {
  // The hydrate's axial mode: omega^2 = 2 k_n / m, damping ratio z = sqrt(2) zeta sqrt(m*/m);
  // the leapfrog with the dashpot on v(n - 1/2) is stable for omega dt < 2 (sqrt(1 + z^2) - z).
  const double zeta_declared = 0.5;
  const double e_star = 1.0 / ((1 - 0.317 * 0.317) / (2 * 3.3e9 * 1.317) + (1 - 0.27 * 0.27) / (2 * 3.0e10 * 1.27));
  const double u = u_over_r * r, kn = 2 * e_star * std::sqrt(R * r / (R + r) * u);
  const double m = 900 * 4.0 / 3.0 * std::numbers::pi * r * r * r;
  const double omega = std::sqrt(2 * kn / m);
  const double z = std::sqrt(2.0) * zeta_declared / std::sqrt(hydrate_over_m_star());
  const double limit = 2 / omega * viscous_dashpot::stable_step_factor(z);
  EXPECT_LT(growth_at(0.97 * limit, zeta_declared, 3000), 1.0);
  EXPECT_GT(growth_at(1.03 * limit, zeta_declared, 3000), 100.0);
}

TEST(DashpotOscillator, TheStableStepShrinksAsTheClosedFormSays) {
  // dt omega < 2 (sqrt(1 + z^2) - z) for the leapfrog with the dashpot on v(n - 1/2)
  EXPECT_DOUBLE_EQ(viscous_dashpot::stable_step_factor(0), 1.0);
  EXPECT_NEAR(viscous_dashpot::stable_step_factor(0.75), 0.5, 1e-15);
  EXPECT_NEAR(viscous_dashpot::stable_step_factor(1.0), std::sqrt(2.0) - 1, 1e-15);
}

TEST(DashpotOscillator, TheCapKeepsSpringPlusDashpotWithinMuFn) {
  const Vec3 ft(0.6, 0, 0), fd(0.3, 0.6, 0);
  const double s = viscous_dashpot::tangential_share(ft, fd, 1.0);
  EXPECT_NEAR((ft + s * fd).norm(), 1.0, 1e-12);
  EXPECT_GT(s, 0.0);
  EXPECT_LT(s, 1.0);
  EXPECT_EQ(viscous_dashpot::tangential_share(ft, 0.1 * fd, 1.0), 1.0);  // inside the cap: all of it
  EXPECT_EQ(viscous_dashpot::normal_force(10.0, 1.0, 4.0), 4.0);  // opening fast: no pull
  EXPECT_EQ(viscous_dashpot::normal_force(10.0, -1.0, 4.0), -10.0);  // closing: all of it
}

}  // namespace
}  // namespace hydem
