// The guards' fast paths give the guards' answers: the overlap check's deepest pair as
// the contact kernel forms it equals the guard's own pass over the pairs bit for bit (at
// 1 and 2 threads, over steps of a dense gas with rebuilds and wrapping); the finite
// checks' branch-free sweep still names the lowest bad particle, for inf and NaN in any
// component, and passes huge finite values; they stop a
// run with the same message at the same step.
#include <gtest/gtest.h>

#include <cstring>
#include <limits>
#include <string>

#include "core/error.hpp"
#include "core/guards.hpp"
#include "core/parallel.hpp"
#include "support/random_gas.hpp"

namespace hydem {
namespace {

TEST(Guards, KernelsDeepestOverlapEqualsTheGuardsPass) {
  for (int threads : {1, 2}) {
    parallel::set_threads(threads);
    Simulation sim = test::gas_sim(2000, 0.45, 5);
    Stage* contacts = sim.pipeline.find("contact_forces");
    ASSERT_NE(contacts, nullptr);
    int compared = 0;
    for (int s = 0; s < 40; ++s) {
      sim.run_steps(5);
      World& w = sim.world;
      w.kernel_overlap.wanted_step = w.step;
      contacts->run(w);
      ASSERT_TRUE(w.kernel_overlap.stamp.is_for(w.step, w.pairs.size()));
      const DeepestOverlap from_kernel = deepest_overlap(w);
      w.kernel_overlap.stamp.clear();  // the guard's own pass
      const DeepestOverlap from_pass = deepest_overlap(w);
      ASSERT_GT(from_pass.ratio, 0.0) << "no touching pair: the test would prove nothing";
      std::uint64_t a, b;
      std::memcpy(&a, &from_kernel.ratio, 8);
      std::memcpy(&b, &from_pass.ratio, 8);
      EXPECT_EQ(a, b) << "step " << w.step << " threads " << threads;
      EXPECT_EQ(from_kernel.i, from_pass.i);
      EXPECT_EQ(from_kernel.j, from_pass.j);
      ++compared;
    }
    EXPECT_EQ(compared, 40);
  }
  parallel::set_threads(0);
}

std::string failure_of(const World& w, bool forces) {
  try {
    if (forces)
      check_forces_finite(w, "stage");
    else
      check_motion_finite(w, "stage");
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST(Guards, FiniteChecksNameTheLowestBadParticle) {
  for (int threads : {1, 2}) {
    parallel::set_threads(threads);
    World w = test::random_gas(1300, 0.3, 9);
    for (auto& f : w.particles.f) f = Vec3(1e308, -1e308, -0.0);  // huge but finite
    EXPECT_EQ(failure_of(w, true), "");
    EXPECT_EQ(failure_of(w, false), "");
    const double inf = std::numeric_limits<double>::infinity(), nan = std::numeric_limits<double>::quiet_NaN();
    for (int c = 0; c < 3; ++c) {
      World bad = w;
      bad.particles.f[1100][c] = nan;
      bad.particles.f[700][c] = -inf;
      EXPECT_NE(failure_of(bad, true).find("particle 700 has a non-finite force"), std::string::npos)
          << failure_of(bad, true);
      World moving = w;
      moving.particles.v[1299][c] = inf;
      moving.particles.x[1299 - 64 * c][(c + 1) % 3] = nan;
      EXPECT_NE(failure_of(moving, false).find("particle " + std::to_string(1299 - 64 * c) + " has a non-finite"),
                std::string::npos)
          << failure_of(moving, false);
    }
  }
  parallel::set_threads(0);
}

// The finite guards stop the run after the stage that made the bad value, naming the
// lowest bad particle, with the same message for any thread count.
std::string first_stop(int threads, bool bad_position) {
  parallel::set_threads(threads);
  Simulation sim = test::gas_sim(2000, 0.4, 3);
  sim.run_steps(20);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const std::size_t n = sim.world.particles.size();
  EXPECT_GT(n, 1000u);
  if (bad_position) {
    // A particle in contact, past the middle: its pairs' forces turn NaN in the force phase.
    const Pairs& c = sim.world.pairs;
    std::size_t q = c.size() / 2;
    while (q < c.size() && !(c.fn[q] > 0)) ++q;
    EXPECT_LT(q, c.size());
    sim.world.particles.x[c.j[q]][1] = nan;
  } else
    sim.world.particles.v[n - 40][2] = nan;  // the position turns NaN in translation
  try {
    sim.run_steps(5);
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST(Guards, StopAfterTheStageThatMadeTheBadValueForAnyThreadCount) {
  for (bool bad_position : {true, false}) {
    const std::string apart = first_stop(1, bad_position);
    ASSERT_NE(apart, "");
    EXPECT_NE(apart.find(bad_position ? "has a non-finite force" : "has a non-finite position or velocity"),
              std::string::npos)
        << apart;
    EXPECT_NE(apart.find(bad_position ? "after stage 'force_gather'" : "after stage 'rotation'"), std::string::npos)
        << apart;
    for (int threads : {2, 3}) EXPECT_EQ(first_stop(threads, bad_position), apart) << threads << " threads";
  }
  parallel::set_threads(0);
}

}  // namespace
}  // namespace hydem
