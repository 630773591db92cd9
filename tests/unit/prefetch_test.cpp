// The sweep that asks for its lines early: it visits every index of its range once, in
// ascending order, with and without the hint (the hint changes when a line arrives, never
// which elements the body sees), and the integration stages built on it give the same
// bits at 1 and 2 threads, where only the 2-thread run asks.
#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "core/parallel.hpp"
#include "loops/particle_sweep.hpp"
#include "effects/rotation.hpp"
#include "effects/translation.hpp"
#include "support/same_bits.hpp"
#include "support/test_world.hpp"

namespace hydem {
namespace {

using loops::ask_writes_early;
using loops::sweep_writing;

TEST(SweepWriting, VisitsEveryIndexOnceInAscendingOrderWithAndWithoutTheHint) {
  const std::size_t n = 2000;
  std::vector<Vec3> a(n, Vec3::Zero()), b(n, Vec3::Zero());
  for (bool ask : {false, true})
    for (auto [lo, hi] : std::vector<std::pair<std::size_t, std::size_t>>{
             {0, 0}, {0, 1}, {5, 12}, {0, 8}, {3, 263}, {0, 264}, {0, 265}, {17, 1013}, {0, n}, {1999, n}}) {
      std::vector<std::size_t> seen;
      sweep_writing(lo, hi, ask, [&](std::size_t k) { seen.push_back(k); }, {a.data(), b.data()});
      ASSERT_EQ(seen.size(), hi - lo) << "range [" << lo << ", " << hi << ") ask " << ask;
      for (std::size_t k = 0; k < seen.size(); ++k) ASSERT_EQ(seen[k], lo + k) << "ask " << ask;
    }
}

World moving_world(std::size_t n) {
  std::vector<Vec3> x;
  std::vector<double> r;
  for (std::size_t k = 0; k < n; ++k) {
    x.emplace_back(1e-4 * double(k % 20), 1e-4 * double((k / 20) % 20), 1e-4 * double(k / 400));
    r.push_back(4e-5);
  }
  World w = test::cube_world(3e-3, x, r);
  w.particles.allocate_rotation();
  w.dt = 1e-7;
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Particles& p = w.particles;
  for (std::size_t k = 0; k < n; ++k)
    for (int d = 0; d < 3; ++d) {
      p.f[k][d] = u(rng);
      p.torque[k][d] = 1e-6 * u(rng);
      p.v[k][d] = 1e-2 * u(rng);
      p.omega[k][d] = 10.0 * u(rng);
    }
  for (std::size_t k = 0; k < n; ++k) {  // quartz spheres of radius r
    const double m = 2650.0 * 4.0 / 3.0 * 3.141592653589793 * r[k] * r[k] * r[k];
    p.inv_mass[k] = 1.0 / m;
    p.inv_inertia[k] = 1.0 / (0.4 * m * r[k] * r[k]);
  }
  return w;
}

TEST(SweepWriting, IntegrationGivesTheSameBitsAtOneAndTwoThreads) {
  // 5,000 particles: two chunks at 2 threads, each long enough to ask write_ahead ahead.
  const World start = moving_world(5000);
  std::vector<World> after;
  for (int threads : {1, 2}) {
    parallel::set_threads(threads);
    // The stages ask at 2 threads only (where the processor can).
    EXPECT_EQ(ask_writes_early(), threads > 1 && can_prefetch_for_write());
    World w = start;
    Translation translation;
    Rotation rotation;
    for (int step = 0; step < 3; ++step) {
      translation.run(w);
      rotation.run(w);
    }
    after.push_back(w);
  }
  parallel::set_threads(0);
  EXPECT_TRUE(test::same_bits(after[0].particles.x, after[1].particles.x));
  EXPECT_TRUE(test::same_bits(after[0].particles.v, after[1].particles.v));
  EXPECT_TRUE(test::same_bits(after[0].particles.omega, after[1].particles.omega));
  // The stages moved every particle (the sweep skipped none).
  for (std::size_t k = 0; k < start.particles.size(); ++k) {
    ASSERT_NE(after[1].particles.x[k], start.particles.x[k]) << k;
    ASSERT_NE(after[1].particles.v[k], start.particles.v[k]) << k;
    ASSERT_NE(after[1].particles.omega[k], start.particles.omega[k]) << k;
  }
}

}  // namespace
}  // namespace hydem
