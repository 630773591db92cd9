// The stiffness-based time step (timestep: {method: stiffness}) against closed forms and
// against the integrator itself: for a sphere held by immobile neighbours the leapfrog is
// stable only for dt < 2 / omega, and the estimate's times are 1 / omega of the
// translational and rotational modes, so 2 x the estimate must be where the motion turns
// unstable, within 2 %. Then the recomputed step: the same bits at 1, 2 and 4 threads and
// after a resume.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>

#include "core/error.hpp"
#include "core/parallel.hpp"
#include "effects/contact_forces.hpp"
#include "stepping/stiffness_time_step.hpp"
#include "support/same_bits.hpp"
#include "support/hydrate_chain.hpp"
#include "support/random_gas.hpp"
#include "support/save_and_resume.hpp"

namespace hydem {
namespace {

constexpr double R = 1e-4;      // sand grain
constexpr double r = 1.5e-5;    // hydrate (k = 0.15)
constexpr double wedge = 0.35;  // overlap / r at each contact of the chain
constexpr double pi = 3.141592653589793;

// Table 1 moduli; hydrate density x10 (the paper preset's mass scaling).
std::string chain_scene(const std::string& effects, const std::string& timestep) {
  return "materials:\n"
         "  sand: {shear_modulus: 3.0e10, poisson: 0.27, density: 2600, friction: 0.75}\n"
         "  hydrate: {shear_modulus: 3.3e9, poisson: 0.317, density: 9000, friction: 0.75}\n"
         "groups:\n  sand: {material: sand}\n  hydrate: {material: hydrate}\n"
         "effects:\n  neighbor_list: {skin: 0.5}\n  contact_forces: {}\n" + effects +
         "timestep: " + timestep + "\n";
}

double hydrate_mass() { return 9000 * 4.0 / 3.0 * pi * r * r * r; }
double g_star() { return 1.0 / ((2 - 0.317) / 3.3e9 + (2 - 0.27) / 3.0e10); }
double e_star() {
  const double e_h = 2 * 3.3e9 * 1.317, e_s = 2 * 3.0e10 * 1.27;
  return 1.0 / ((1 - 0.317 * 0.317) / e_h + (1 - 0.27 * 0.27) / e_s);
}
double r_star() { return R * r / (R + r); }

// Hydrate 1 between grains 0 and 2, both at overlap `wedge`: the leapfrog limit of its
// motion along the chain, two springs k_n = 2 E* sqrt(R* u) against its mass.
double axial_mode_limit() {
  const double kn = 2 * e_star() * std::sqrt(r_star() * wedge * r);
  return 2.0 / std::sqrt(2 * kn / hydrate_mass());
}

// Its spin: two springs k_t = 8 G* sqrt(R* u) at the lever r - u/2 against 0.4 m r^2.
double spin_mode_limit() {
  const double kt = 8 * g_star() * std::sqrt(r_star() * wedge * r);
  const double lever = r - 0.5 * wedge * r;
  return 2.0 / std::sqrt(2 * kt * lever * lever / (0.4 * hydrate_mass() * r * r));
}

Simulation chain_sim(const std::string& effects, const std::string& timestep) {
  return test::make_sim(test::sand_hydrate_chain(R, r, {wedge, wedge, wedge, wedge}), chain_scene(effects, timestep));
}

TEST(StiffnessTimeStep, EstimatesAreTheClosedFormsOfTheWedgedHydrate) {
  const Simulation sim = chain_sim("  coulomb_friction: {}\n  rotation: {}\n  translation: {}\n",
                                   "{method: stiffness, safety: 0.7}");
  const StiffnessTimes t = stiffness_times(sim.world, sim.pipeline);
  // 2 x the estimate is the closed-form leapfrog limit of each mode.
  EXPECT_NEAR(2 * t.translational / axial_mode_limit(), 1.0, 1e-9);
  EXPECT_NEAR(2 * t.rotational / spin_mode_limit(), 1.0, 1e-9);
  EXPECT_TRUE(t.translational_particle == 1 || t.translational_particle == 3);
  // The spin is the stiffer mode here: the rule sees it.
  EXPECT_LT(t.rotational, t.translational);
  EXPECT_DOUBLE_EQ(sim.world.dt, 0.7 * t.rotational);
}

TEST(StiffnessTimeStep, WithoutFrictionOrRotationThereIsNoRotationalTime) {
  const Simulation sim = chain_sim("  translation: {}\n", "{method: stiffness}");
  EXPECT_TRUE(std::isinf(stiffness_times(sim.world, sim.pipeline).rotational));
}

TEST(StiffnessTimeStep, AtMostTheRayleighCap) {
  // A lone pair far apart: no contact, so the cap sets the step.
  World w = test::cube_world(1e-3, {Vec3(2e-4, 5e-4, 5e-4), Vec3(8e-4, 5e-4, 5e-4)}, {R, R});
  const Simulation sim = test::make_sim(std::move(w), test::scene_yaml(test::all_effects,
                                        0.75, "timestep: {method: stiffness, max_rayleigh: 0.4}\n"));
  EXPECT_TRUE(std::isinf(stiffness_times(sim.world, sim.pipeline).smallest()));
  EXPECT_DOUBLE_EQ(sim.world.dt, 0.4 * rayleigh_time_step(sim.world));
}

// A stage's springs beyond the law (a PairStiffnessSource) set the step, for a pair apart
// too: the lone pair just apart has no contact, and a source's normal spring K between
// them gives each sphere the time sqrt(m / K).
TEST(StiffnessTimeStep, APairLoopsSpringsCountForSpheresApartToo) {
  struct Spring final : PairStiffnessSource {
    double k = 0;
    void add_pair_stiffness(const World&, std::size_t, double overlap, PairStiffness& s) const override {
      EXPECT_LT(overlap, 0) << "the pair is apart";
      s.kn += k;
    }
  } spring;
  spring.k = 3.0e6;
  World w = test::cube_world(1e-3, {Vec3(3e-4, 5e-4, 5e-4), Vec3(3e-4 + 2.02 * R, 5e-4, 5e-4)}, {R, R});
  const Simulation sim = test::make_sim(std::move(w), test::scene_yaml(test::all_effects, 0.75,
                                        "timestep: {method: stiffness}\n"));
  ASSERT_EQ(sim.world.pairs.size(), 1u) << "the pair must be listed";
  const ContactLaw law = contact_law_of(sim.pipeline);
  EXPECT_TRUE(std::isinf(stiffness_times(sim.world, law).smallest()));
  const StiffnessTimes t = stiffness_times(sim.world, law, {&spring});
  EXPECT_DOUBLE_EQ(t.translational, std::sqrt(1.0 / (sim.world.particles.inv_mass[0] * spring.k)));
  EXPECT_EQ(t.translational_particle, 0u);
}

// Largest |displacement| of hydrate 1 along the chain over `steps`, relative to the
// amplitude its start velocity gives the exact oscillator; +inf if a guard stopped it.
// The grains are made immobile (zero inverse mass) and the hydrate moves only along the
// axis (every force on it is exactly axial), so the one mode is the axial one.
double axial_growth(double dt, int steps) {
  char ts[64];
  std::snprintf(ts, sizeof ts, "{method: fixed, dt: %.17g}", dt);
  Simulation sim = chain_sim("  translation: {}\n", ts);
  Particles& p = sim.world.particles;
  p.inv_mass[0] = p.inv_mass[2] = 0;
  const double omega = 2.0 / axial_mode_limit();
  const double amplitude = 1e-3 * wedge * r;  // small against the overlap: the linear spring
  p.v[1] = Vec3(0, 0, amplitude * omega);
  const double z0 = p.x[1].z();
  double largest = 0;
  try {
    for (int s = 0; s < steps; ++s) {
      sim.run_steps(1);
      largest = std::max(largest, std::abs(p.x[1].z() - z0));
    }
  } catch (const Error&) {
    return std::numeric_limits<double>::infinity();
  }
  return largest / amplitude;
}

TEST(StiffnessTimeStep, TwiceTheTranslationalEstimateIsWhereTheAxialModeTurnsUnstable) {
  // A stable leapfrog keeps the amplitude within 1 / sqrt(1 - (dt / limit)^2) (5x at 0.98).
  const double below = axial_growth(0.98 * axial_mode_limit(), 4000);
  EXPECT_LT(below, 6.0);
  const double above = axial_growth(1.02 * axial_mode_limit(), 4000);
  EXPECT_GT(above, 100.0);
}

// Largest spin of hydrate 1 over `steps` under the stiffness step with `safety`, relative
// to its start; +inf if a guard stopped it. Translation is not declared, so the chain stays
// straight (tests/stability/wedged_hydrate_spin_test.cpp says why).
double spin_growth(double safety, int steps, double* dt) {
  Simulation sim = chain_sim("  coulomb_friction: {}\n  rotation: {}\n",
                             "{method: stiffness, every: 1, safety: " + std::to_string(safety) + "}");
  const double omega0 = 6.8e4;  // turns the contacts by ~1e-3 rad: far below sliding
  sim.world.particles.omega[1] = Vec3(omega0, 0, 0);
  *dt = sim.world.dt;
  double largest = 0;
  try {
    for (int s = 0; s < steps; ++s) {
      sim.run_steps(1);
      largest = std::max(largest, sim.world.particles.omega[1].norm());
    }
  } catch (const Error&) {
    return std::numeric_limits<double>::infinity();
  }
  return largest / omega0;
}

TEST(StiffnessTimeStep, TheRuleKeepsTheWedgedSpinStableUpToItsLimit) {
  // safety 1.96: dt 0.98 of the spin mode's limit, recomputed every step: bounded.
  double dt = 0;
  const double stable = spin_growth(1.96, 4000, &dt);
  EXPECT_NEAR(dt / spin_mode_limit(), 0.98, 1e-6);
  EXPECT_LT(stable, 6.0);
  // The same safety on the Rayleigh rule's scale would not see the mode at all: the
  // Rayleigh time of this hydrate is far above the mode's limit.
  EXPECT_GT(rayleigh_time_step(chain_sim("  coulomb_friction: {}\n  rotation: {}\n", "{}").world),
            1.5 * spin_mode_limit());
}

// The gas under the stiffness step, recomputed every 5 steps: the step changes during the
// run, so the recomputation is what the comparisons exercise.
std::string gas_scene_stiffness() {
  return test::gas_scene() + "timestep: {method: stiffness, safety: 0.7, every: 5, max_rayleigh: 2}\n";
}

using test::same_bits;

struct GasRun {
  std::vector<double> dts;
  World world;
};

GasRun run_gas(int threads, int steps) {
  parallel::set_threads(threads);
  Simulation s = test::make_sim(test::random_gas(600, 0.35, 7), gas_scene_stiffness());
  GasRun out;
  for (int k = 0; k < steps; ++k) {
    out.dts.push_back(s.world.dt);
    s.pipeline.step(s.world);
  }
  out.world = std::move(s.world);
  parallel::set_threads(0);
  return out;
}

TEST(StiffnessTimeStep, TheRecomputedStepIsTheSameAtOneTwoAndFourThreads) {
  const GasRun one = run_gas(1, 400);
  std::vector<double> distinct = one.dts;
  std::sort(distinct.begin(), distinct.end());
  distinct.erase(std::unique(distinct.begin(), distinct.end()), distinct.end());
  ASSERT_GT(distinct.size(), 20u) << "the step never changed: nothing was recomputed";
  for (int t : {2, 4}) {
    SCOPED_TRACE("threads " + std::to_string(t));
    const GasRun other = run_gas(t, 400);
    EXPECT_TRUE(same_bits(one.dts, other.dts));
    EXPECT_TRUE(same_bits(one.world.particles.x, other.world.particles.x));
    EXPECT_TRUE(same_bits(one.world.particles.v, other.world.particles.v));
    EXPECT_EQ(std::memcmp(&one.world.time, &other.world.time, sizeof(double)), 0);
  }
}

TEST(StiffnessTimeStep, ResumeFromASavedStateIsExact) {
  // 303 steps: the save falls between two recomputations.
  const int n = 303;
  parallel::set_threads(2);
  Simulation straight = test::make_sim(test::random_gas(600, 0.35, 11), gas_scene_stiffness());
  straight.run_steps(2 * n);

  Simulation first = test::make_sim(test::random_gas(600, 0.35, 11), gas_scene_stiffness());
  first.run_steps(n);
  Simulation second = test::saved_and_resumed(first, gas_scene_stiffness(), "stiffness_resume");
  EXPECT_EQ(second.world.dt, first.world.dt);
  second.run_steps(n);
  EXPECT_TRUE(same_bits(straight.world.particles.x, second.world.particles.x));
  EXPECT_TRUE(same_bits(straight.world.particles.v, second.world.particles.v));
  EXPECT_TRUE(same_bits(straight.world.pairs.ft, second.world.pairs.ft));
  EXPECT_EQ(straight.world.dt, second.world.dt);
  EXPECT_EQ(std::memcmp(&straight.world.time, &second.world.time, sizeof(double)), 0);
  parallel::set_threads(0);
}

}  // namespace
}  // namespace hydem
