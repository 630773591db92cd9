// The per-particle loop and the order-independent reduction over its chunks: chunks
// start at multiples of particle_unit, cover every particle once, are the same for
// every loop over the same n, and the reduction equals the serial max / first index for
// any thread count. The range loop: one contiguous piece per thread, covering every
// index once.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <limits>
#include <mutex>
#include <stdexcept>
#include <thread>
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

TEST(RunBalance, CutsAreAscendingMultiplesOfTheGrainAndFollowTheShares) {
  parallel::RunBalance b;
  // Fresh: an even split.
  EXPECT_EQ(b.cuts(1000, 64, 2), (std::vector<std::size_t>{0, 512, 1000}));
  ASSERT_EQ(b.share.size(), 2u);
  EXPECT_EQ(b.cuts(1000, 1, 4), (std::vector<std::size_t>{0, 250, 500, 750, 1000}));
  // Given shares, rounded to the nearest multiple of the grain.
  b.share = {0.3, 0.7};
  EXPECT_EQ(b.cuts(1000, 64, 2), (std::vector<std::size_t>{0, 320, 1000}));
  // A share of nothing gives an empty run, never a cut past n or a descending one.
  b.share = {0.0, 0.999, 0.001};
  EXPECT_EQ(b.cuts(100, 64, 3), (std::vector<std::size_t>{0, 0, 100, 100}));
}

TEST(RunBalance, LearnsTowardEqualTimesInSmallClampedSteps) {
  parallel::RunBalance b;
  std::vector<std::size_t> cut = b.cuts(1000, 1, 2);
  // Run 0 took twice as long per item: equal times want shares 1/3 and 2/3.
  b.learn(cut, {2e-3, 1e-3});
  EXPECT_NEAR(b.share[0], 0.5 + parallel::RunBalance::gain * (1.0 / 3 - 0.5), 1e-12);
  EXPECT_NEAR(b.share[0] + b.share[1], 1.0, 1e-12);
  for (int k = 0; k < 400; ++k) b.learn(cut = b.cuts(1000, 1, 2), {2e-6 * double(cut[1]), 1e-6 * double(1000 - cut[1])});
  EXPECT_NEAR(b.share[0], 1.0 / 3, 2e-3) << "converges to the equal-time cut";
  // One stalled run (a descheduled core) moves a share by at most `limit` of itself.
  const double before = b.share[1];
  cut = b.cuts(1000, 1, 2);
  b.learn(cut, {1e-6, 1.0});
  EXPECT_GE(b.share[1], before * (1 - parallel::RunBalance::limit) - 1e-12);
  // Runs without items or without a time teach nothing.
  const std::vector<double> kept = b.share;
  b.learn({0, 0, 1000}, {0.0, 1e-3});
  b.learn(cut, {0.0, 1e-3});
  b.learn(cut, {std::numeric_limits<double>::quiet_NaN(), 1e-3});
  EXPECT_EQ(b.share, kept);
}

// for_balanced_runs: every index once, in one run per thread, at any learnt cut.
TEST(ParallelBalanced, EveryIndexOnceInOneRunPerThread) {
  for (int threads : {1, 2, 3, 70}) {
    parallel::set_threads(threads);
    parallel::RunBalance balance;
    for (std::size_t n : {std::size_t(1), std::size_t(3), std::size_t(100), std::size_t(5000)}) {
      for (int round = 0; round < 5; ++round) {
        std::vector<int> seen(n, 0);
        std::atomic<std::size_t> runs{0};
        parallel::for_balanced_runs(n, balance, [&](std::size_t b, std::size_t e) {
          ++runs;
          for (std::size_t i = b; i < e; ++i) ++seen[i];
        });
        EXPECT_EQ(seen, std::vector<int>(n, 1)) << "threads " << threads << " n " << n;
        EXPECT_LE(runs.load(), std::size_t(threads));
      }
    }
  }
  parallel::set_threads(0);
}

// for_range: one contiguous piece per thread covering every index once, the same pieces
// for the same n; an exception in a piece reaches the caller.
TEST(ParallelRange, EveryIndexOnceInTheSamePiecesAndExceptionsReachTheCaller) {
  for (int threads : {1, 2, 3, 70}) {
    parallel::set_threads(threads);
    for (std::size_t n : {std::size_t(1), std::size_t(63), std::size_t(1000), std::size_t(5000)}) {
      std::vector<int> seen(n, 0);
      std::mutex m;
      std::vector<std::pair<std::size_t, std::size_t>> pieces, again;
      const auto record = [&](std::vector<std::pair<std::size_t, std::size_t>>& out) {
        return [&](std::size_t b, std::size_t e) {
          for (std::size_t i = b; i < e; ++i) ++seen[i];
          std::lock_guard<std::mutex> lock(m);
          out.emplace_back(b, e);
        };
      };
      parallel::for_range(n, 64, record(pieces));
      parallel::for_range(n, 64, record(again));
      EXPECT_EQ(seen, std::vector<int>(n, 2)) << "threads " << threads << " n " << n;
      std::sort(pieces.begin(), pieces.end());
      std::sort(again.begin(), again.end());
      EXPECT_EQ(pieces, again);
      EXPECT_LE(pieces.size(), std::size_t(threads));
    }
    EXPECT_THROW(parallel::for_range(1000, 64,
                                     [](std::size_t b, std::size_t) {
                                       if (b == 0) throw std::runtime_error("piece 0");
                                     }),
                 std::runtime_error);
  }
  parallel::set_threads(0);
}

}  // namespace
}  // namespace hydem
