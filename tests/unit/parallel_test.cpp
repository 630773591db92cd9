// The per-particle loop and the order-independent reduction over its chunks: chunks
// start at multiples of particle_unit, cover every particle once, are the same for
// every loop over the same n, and the reduction equals the serial max / first index for
// any thread count.
#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <mutex>
#include <utility>
#include <vector>

#include "core/parallel.hpp"
#include "core/random.hpp"

namespace hydem {
namespace {

std::vector<std::pair<std::size_t, std::size_t>> chunks_of(std::size_t n) {
  std::mutex m;
  std::vector<std::pair<std::size_t, std::size_t>> out;
  parallel::for_particles(n, [&](std::size_t b, std::size_t e) {
    std::lock_guard<std::mutex> lock(m);
    out.emplace_back(b, e);
  });
  std::sort(out.begin(), out.end());
  return out;
}

TEST(ParallelParticles, ChunksAreUnitAlignedCoverEveryParticleOnceAndRepeat) {
  for (int threads : {1, 2, 3, 4}) {
    parallel::set_threads(threads);
    for (std::size_t n : {1u, 63u, 64u, 511u, 512u, 513u, 700u, 1300u, 5000u, 40200u}) {
      const auto c = chunks_of(n);
      ASSERT_FALSE(c.empty());
      std::size_t next = 0;
      for (const auto& [b, e] : c) {
        EXPECT_EQ(b, next) << "n " << n << " threads " << threads;
        EXPECT_EQ(b % parallel::particle_unit, 0u) << "n " << n << " threads " << threads;
        EXPECT_LT(b, e);
        next = e;
      }
      EXPECT_EQ(next, n) << "n " << n << " threads " << threads;
      if (threads > 1 && n > 2 * parallel::particle_grain) {
        EXPECT_GT(c.size(), 1u) << "n " << n;
      }
      EXPECT_EQ(chunks_of(n), c) << "the same n must give the same chunks, n " << n;
    }
  }
  parallel::set_threads(0);
}

TEST(ParallelParticles, ExactReductionEqualsTheSerialResultForAnyThreadCount) {
  constexpr std::size_t none = std::numeric_limits<std::size_t>::max();
  Random rng(3);
  constexpr double hit = 0.9;  // the "bad" particles of the first-index search: ~5 % of them
  for (std::size_t n : {1u, 600u, 1300u, 40200u}) {
    std::vector<double> v(n);
    for (double& x : v) x = rng.uniform(-1, 1);
    const double serial_max = *std::max_element(v.begin(), v.end());
    std::size_t serial_first = none;
    for (std::size_t k = 0; k < n; ++k)
      if (v[k] > hit) {
        serial_first = k;
        break;
      }
    for (int threads : {1, 2, 4}) {
      parallel::set_threads(threads);
      const double m = parallel::reduce_exact_over_particles(
          n, -2.0,
          [&](std::size_t b, std::size_t e) { return *std::max_element(v.begin() + b, v.begin() + e); },
          [](double a, double b) { return std::max(a, b); });
      EXPECT_EQ(m, serial_max) << "n " << n << " threads " << threads;
      const std::size_t first = parallel::reduce_exact_over_particles(
          n, none,
          [&](std::size_t b, std::size_t e) {
            for (std::size_t k = b; k < e; ++k)
              if (v[k] > hit) return k;
            return none;
          },
          [](std::size_t a, std::size_t b) { return std::min(a, b); });
      EXPECT_EQ(first, serial_first) << "n " << n << " threads " << threads;
    }
  }
  parallel::set_threads(0);
}

}  // namespace
}  // namespace hydem
