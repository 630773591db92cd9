// A small soft hydrate squeezed in a force chain, far into Hertz's large-overlap range:
// the paper-scale rotation-locked run (k = 0.15, 1 MPa) has hydrate contacts loaded to
// ~0.3 of the hydrate radius (docs/robustness.md). Such a contact is a load, not an
// instability: it must settle to the static Hertz overlap at the default time step, with
// the hydrate's true mass, and the default watchdog must let it pass.
#include <gtest/gtest.h>

#include <array>
#include <cmath>

#include "core/error.hpp"
#include "support/hydrate_chain.hpp"

namespace hydem {
namespace {

constexpr double R = 1e-4;    // sand grain
constexpr double r = 1.5e-5;  // hydrate (k = 0.15)
constexpr double target = 0.35;  // static overlap / r at each of the two contacts

// The chain's total overlap is 4 x target x r; the first hydrate starts off-centre
// (overlaps 0.25 r and 0.45 r) and must find its place.
constexpr std::array<double, 4> start = {0.25, 0.45, 0.35, 0.35};  // overlap / r, contact by contact

World chain() { return test::sand_hydrate_chain(R, r, start); }

const std::string chain_effects =
    "  neighbor_list: {skin: 0.5}\n  contact_forces: {}\n  coulomb_friction: {}\n"
    "  local_damping: {coefficient: 0.7}\n  translation: {}\n";
const std::string rayleigh_step = "timestep: {method: rayleigh, safety: 0.3}\n";

// Overlap / r of each of the four contacts, in chain order.
std::array<double, 4> overlaps(const World& w) {
  const double lz = w.cell.H(2, 2);
  std::array<double, 4> o{};
  for (int k = 0; k < 4; ++k) {
    const double gap = std::fmod(w.particles.x[(k + 1) % 4][2] - w.particles.x[k][2] + 2 * lz, lz);
    o[k] = (R + r - gap) / r;
  }
  return o;
}

TEST(LoadedHydrateChain, SettlesToTheStaticHertzOverlapAndPassesTheDefaultWatchdog) {
  Simulation sim = test::make_sim(chain(), test::scene_yaml(chain_effects, 0.75, rayleigh_step));
  for (int k = 0; k < 4; ++k) ASSERT_NEAR(overlaps(sim.world)[k], start[k], 1e-9);
  ASSERT_NO_THROW(sim.run_steps(20000));
  for (double o : overlaps(sim.world)) EXPECT_NEAR(o, target, 1e-6);
  // Static force on the sand grain: Hertz's closed form at the large overlap (Table 1).
  const double e_sand = 2 * 3.0e10 * 1.27, e_hyd = 2 * 3.3e9 * 1.317;
  const double e_star = 1 / ((1 - 0.27 * 0.27) / e_sand + (1 - 0.317 * 0.317) / e_hyd);
  const double r_star = R * r / (R + r);
  const double f_hertz = 4.0 / 3.0 * e_star * std::sqrt(r_star) * std::pow(target * r, 1.5);
  // ~0.2 N: a strong-chain force at 1 MPa, carried by a 15 um sphere.
  std::size_t touching = 0;
  for (std::size_t k = 0; k < sim.world.pairs.size(); ++k)
    if (sim.world.pairs.fn[k] > 0) {
      EXPECT_NEAR(sim.world.pairs.fn[k], f_hertz, 1e-6 * f_hertz);
      ++touching;
    }
  EXPECT_EQ(touching, 4u);
  // Settled, not ringing.
  for (const Vec3& v : sim.world.particles.v) EXPECT_LT(v.norm(), 1e-9);
  // The watchdog saw the deepest overlap: the start's 0.45 r, hydrate 1 on grain 2.
  EXPECT_NEAR(sim.pipeline.deepest_seen.ratio, 0.45, 0.01);
  EXPECT_EQ(sim.pipeline.deepest_seen.i + sim.pipeline.deepest_seen.j, 3u);
}

TEST(LoadedHydrateChain, AWatchdogLimitBelowTheLoadStopsIt) {
  // The limit below the static overlap is what stopped the paper-scale run at 0.25.
  Simulation sim = test::make_sim(chain(), test::scene_yaml(chain_effects, 0.75, rayleigh_step),
                                  {"guards.max_overlap=0.3"});
  try {
    sim.run_steps(20000);
    FAIL() << "the watchdog did not stop a 0.35 r overlap with limit 0.3";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("overlap by 0.45"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("particles 1 and 2"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace hydem
