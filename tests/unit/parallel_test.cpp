// The per-particle loop and the order-independent reduction over its chunks: chunks
// start at multiples of particle_unit, cover every particle once, are the same for
// every loop over the same n, and the reduction equals the serial max / first index for
// any thread count. The weighted loop: one contiguous run per thread, covering every
// index once, cut where the weights split evenly.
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

// The runs for_weighted_range hands out, in ascending order.
std::vector<std::pair<std::size_t, std::size_t>> weighted_runs(std::size_t n, const parallel::WeightFn& weight) {
  std::mutex m;
  std::vector<std::pair<std::size_t, std::size_t>> runs;
  parallel::for_weighted_range(n, weight, [&](std::size_t b, std::size_t e) {
    std::lock_guard<std::mutex> lock(m);
    runs.emplace_back(b, e);
  });
  std::sort(runs.begin(), runs.end());
  return runs;
}

TEST(ParallelWeighted, OneContiguousRunPerThreadCoveringAllWithEvenWeight) {
  // Blocks 0-9 light, 10-19 four times as heavy: an even split by count would give the
  // second thread 80 % of the weight.
  const std::size_t n = 20;
  const auto weight = [](std::size_t i) { return std::uint64_t(i < 10 ? 100 : 400); };
  for (int threads : {1, 2, 4}) {
    parallel::set_threads(threads);
    const auto runs = weighted_runs(n, weight);
    ASSERT_FALSE(runs.empty());
    EXPECT_LE(runs.size(), std::size_t(threads));
    EXPECT_EQ(runs.front().first, 0u);
    EXPECT_EQ(runs.back().second, n);
    std::uint64_t heaviest = 0, total = 0;
    for (std::size_t r = 0; r < runs.size(); ++r) {
      EXPECT_LT(runs[r].first, runs[r].second);
      if (r > 0) {
        EXPECT_EQ(runs[r].first, runs[r - 1].second) << "threads " << threads;
      }
      std::uint64_t w = 0;
      for (std::size_t i = runs[r].first; i < runs[r].second; ++i) w += weight(i);
      heaviest = std::max(heaviest, w);
      total += w;
    }
    // Within one block (the largest, 400) of an even share.
    EXPECT_LE(heaviest, total / threads + 400) << "threads " << threads;
  }
  parallel::set_threads(0);
  // The cut is the first index whose run-up weight (weight + 1 each) reaches half the
  // total: 5,020 in all, 2,614 at index 14 (2,213 at 13).
  parallel::set_threads(2);
  using Runs = std::vector<std::pair<std::size_t, std::size_t>>;
  EXPECT_EQ(weighted_runs(n, weight), (Runs{{0, 14}, {14, 20}}));
  // Weight 0 everywhere: run-up i at index i, so the cut falls exactly at 5 of 10.
  EXPECT_EQ(weighted_runs(10, [](std::size_t) { return std::uint64_t(0); }), (Runs{{0, 5}, {5, 10}}));
  // More runs than the cuts kept on the stack (64): every index once.
  parallel::set_threads(70);
  {
    std::vector<int> seen(100, 0);
    parallel::for_weighted_range(100, weight, [&](std::size_t b, std::size_t e) {
      for (std::size_t i = b; i < e; ++i) ++seen[i];
    });
    EXPECT_EQ(seen, std::vector<int>(100, 1));
  }
  parallel::set_threads(0);
  // Fewer indices than threads: no empty run, every index once.
  parallel::set_threads(4);
  std::vector<int> seen(2, 0);
  parallel::for_weighted_range(2, [](std::size_t) { return std::uint64_t(1); }, [&](std::size_t b, std::size_t e) {
    for (std::size_t i = b; i < e; ++i) ++seen[i];
  });
  EXPECT_EQ(seen, (std::vector<int>{1, 1}));
  parallel::set_threads(0);
}

}  // namespace
}  // namespace hydem
