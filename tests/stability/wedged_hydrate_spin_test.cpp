// The stiffest mode of a hydrate scene is one the Rayleigh time does not see: a hydrate
// wedged between two grains at a deep overlap u spins against two tangential springs
// k_t = 8 G* sqrt(R* u) acting at the lever l = r - u/2, so its angular frequency is
// sqrt(2 k_t l^2 / (0.4 m r^2)) and the leapfrog is stable only for dt < 2 / that. At
// u = 0.35 r (deepest overlaps measured at paper scale: 0.30-0.51 r, docs/robustness.md)
// this limit, not the Rayleigh time, bounds how far the safety factor can be raised
// (local damping lowers it by sqrt(1 + c), docs/robustness.md): the default 0.3 is 0.70
// of it here (0.63 in the paper's scenes, whose step is the smaller grains'), and the
// spin turns unstable within 3 % above it (docs/performance.md).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "core/error.hpp"
#include "support/hydrate_chain.hpp"

namespace hydem {
namespace {

constexpr double R = 1e-4;       // sand grain
constexpr double r = 1.5e-5;     // hydrate (k = 0.15)
constexpr double wedge = 0.35;   // overlap / r at each contact, the static state

// Every contact of the chain at the same overlap: a static chain, so the only motion is
// the spin given to hydrate 1.
World chain() { return test::sand_hydrate_chain(R, r, {wedge, wedge, wedge, wedge}); }

// Spin only: translation is not declared, so the chain stays exactly straight (a sphere
// squeezed between two others on a line is laterally unstable: free to translate it
// squirts out, which is mechanics, not the integrator). The paper preset's hydrate mass
// scaling x10 is its density x10 here (mass scaling needs translation); the Rayleigh step
// then sees the same inertial density.
std::string scene(double safety, const std::string& extra_effects = "") {
  return "materials:\n"
         "  sand: {shear_modulus: 3.0e10, poisson: 0.27, density: 2600, friction: 0.75}\n"
         "  hydrate: {shear_modulus: 3.3e9, poisson: 0.317, density: 9000, friction: 0.75}\n"
         "groups:\n  sand: {material: sand}\n  hydrate: {material: hydrate}\n"
         "effects:\n  neighbor_list: {skin: 0.5}\n  contact_forces: {}\n  coulomb_friction: {}\n  rotation: {}\n" +
         extra_effects + "timestep: {method: rayleigh, safety: " + std::to_string(safety) + "}\n";
}

// Closed-form limit of the spin mode (Table 1 moduli, mass x10), with a rolling spring of
// stiffness k_r per contact added to each tangential spring's k_t lever^2 (the grains,
// 300 times heavier in spin, barely turn).
enum class Rolling { none, normal, shear };
double spin_mode_step_limit(Rolling rolling = Rolling::none, double mu_r = 0) {
  const double g_star = 1.0 / ((2 - 0.317) / 3.3e9 + (2 - 0.27) / 3.0e10);
  const double e_star = 1.0 / ((1 - 0.317 * 0.317) / (2 * 3.3e9 * 1.317) + (1 - 0.27 * 0.27) / (2 * 3.0e10 * 1.27));
  const double r_star = R * r / (R + r);
  const double a = std::sqrt(r_star * wedge * r);
  const double kt = 8 * g_star * a, kn = 2 * e_star * a;
  const double m = 10 * 900 * 4.0 / 3.0 * 3.141592653589793 * r * r * r;
  const double lever = r - 0.5 * wedge * r;  // contact point to centre, as the kernel takes it
  const double kr = rolling == Rolling::shear    ? kt * r_star * r_star
                    : rolling == Rolling::normal ? 2.25 * kn * mu_r * mu_r * r_star * r_star
                                                 : 0.0;
  // Two springs k_t lever^2 (+ k_r) against the spin inertia 0.4 m r^2.
  return 2.0 / std::sqrt(2 * (kt * lever * lever + kr) / (0.4 * m * r * r));
}

struct SpinRun {
  double dt = 0;
  double largest_spin = 0;  // max |omega| of hydrate 1 over the run [rad/s]
  bool stopped = false;     // a guard stopped the run
};

// A spin of omega0 about x turns the contacts by ~omega0 / 6.8e7 rad: 1e-3 rad, far below
// sliding (mu F_n needs ~0.08 rad).
constexpr double omega0 = 6.8e4;

SpinRun spin(double safety, int steps, const std::string& extra_effects = "") {
  Simulation sim = test::make_sim(chain(), scene(safety, extra_effects));
  sim.world.particles.omega[1] = Vec3(omega0, 0, 0);
  SpinRun out;
  out.dt = sim.world.dt;
  try {
    for (int s = 0; s < steps; ++s) {
      sim.run_steps(1);
      const double w = sim.world.particles.omega[1].norm();
      if (!std::isfinite(w)) throw Error(ExitCode::unstable, "non-finite spin");
      out.largest_spin = std::max(out.largest_spin, w);
    }
  } catch (const Error&) {
    out.stopped = true;
  }
  return out;
}

TEST(WedgedHydrateSpin, TheDefaultStepIsBelowTheSpinModeLimitWithAMargin) {
  const SpinRun run = spin(0.3, 4000);
  const double ratio = run.dt / spin_mode_step_limit();
  // Here the step is 0.3 x the hydrate's (x10) Rayleigh time, 0.70 of the mode's limit.
  EXPECT_GT(ratio, 0.65);
  EXPECT_LT(ratio, 0.75);
  EXPECT_FALSE(run.stopped);
  // A stable leapfrog oscillation: the half-step spin peaks at omega0 / sqrt(1 - ratio^2)
  // (its modified energy), never more.
  EXPECT_LT(run.largest_spin, 1.01 * omega0 / std::sqrt(1 - ratio * ratio));
}

TEST(WedgedHydrateSpin, TheClosedFormLimitIsWhereTheSpinTurnsUnstable) {
  // 0.98 of the limit: still bounded; 1.03: amplified by orders of magnitude until the
  // contacts slide (the run stays finite: Coulomb caps the springs).
  const SpinRun below = spin(0.42, 4000);
  EXPECT_LT(below.dt / spin_mode_step_limit(), 0.99);
  EXPECT_LT(below.largest_spin, 10 * omega0);
  const SpinRun above = spin(0.44, 4000);
  EXPECT_GT(above.dt / spin_mode_step_limit(), 1.0);
  EXPECT_TRUE(above.stopped || above.largest_spin > 100 * omega0)
      << "largest spin " << above.largest_spin << " rad/s, dt " << above.dt;
}

// Rolling resistance (rolling_resistance) stiffens the same spin. Its default stiffness,
// 2.25 k_n mu_r^2 R*^2, adds a few per cent and the paper's step stays below the limit;
// k_t R*^2 (stiffness: shear) about doubles it, R* being nearly the hydrate's radius, and
// the same step is past the limit: the ledger's failure on a hydrate triaxial
// (docs/modelling-choices.md) is this mode.
TEST(WedgedHydrateSpin, RollingResistanceAtItsDefaultStiffnessKeepsTheDefaultStepStable) {
  const std::string rolling = "  rolling_resistance: {coefficient: {sand: 0.1, hydrate: 0.1}}\n";
  const SpinRun run = spin(0.3, 4000, rolling);
  const double ratio = run.dt / spin_mode_step_limit(Rolling::normal, 0.1);
  EXPECT_LT(ratio, 0.75);
  EXPECT_FALSE(run.stopped);
  EXPECT_LT(run.largest_spin, 1.05 * omega0 / std::sqrt(1 - ratio * ratio));
}

TEST(WedgedHydrateSpin, RollingResistanceWithShearStiffnessNeedsASmallerStep) {
  const std::string rolling = "  rolling_resistance: {coefficient: {sand: 0.1, hydrate: 0.1}, stiffness: shear}\n";
  const SpinRun unstable = spin(0.3, 4000, rolling);
  EXPECT_GT(unstable.dt / spin_mode_step_limit(Rolling::shear), 1.0);
  // Amplified until the rolling springs reach their cap (mu_r R* F_n), where they stop
  // adding stiffness: an order of magnitude, not the friction-only mode's two.
  EXPECT_TRUE(unstable.stopped || unstable.largest_spin > 10 * omega0)
      << "largest spin " << unstable.largest_spin << " rad/s";
  const SpinRun stable = spin(0.15, 4000, rolling);
  EXPECT_LT(stable.dt / spin_mode_step_limit(Rolling::shear), 0.6);
  EXPECT_FALSE(stable.stopped);
  EXPECT_LT(stable.largest_spin, 2 * omega0);
}

}  // namespace
}  // namespace hydem
