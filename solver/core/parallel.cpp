#include "core/parallel.hpp"

#include <oneapi/tbb/blocked_range.h>
#include <oneapi/tbb/global_control.h>
#include <oneapi/tbb/info.h>
#include <oneapi/tbb/parallel_for.h>
#include <oneapi/tbb/partitioner.h>

#include <algorithm>
#include <memory>
#include <vector>

namespace hydem::parallel {
namespace {
std::unique_ptr<tbb::global_control> g_control;
int g_threads = 0;
}  // namespace

void set_threads(int n) {
  if (n <= 0) n = tbb::info::default_concurrency();
  g_control = std::make_unique<tbb::global_control>(tbb::global_control::max_allowed_parallelism,
                                                    static_cast<std::size_t>(n));
  g_threads = n;
}

int threads() {
  return g_threads > 0 ? g_threads : static_cast<int>(tbb::info::default_concurrency());
}

void for_range(std::size_t n, std::size_t grain, const RangeFn& fn) {
  if (n == 0) return;
  if (grain == 0) grain = 1;
  if (n <= grain || threads() == 1) {
    fn(0, n);
    return;
  }
  tbb::parallel_for(
      tbb::blocked_range<std::size_t>(0, n, grain),
      [&](const tbb::blocked_range<std::size_t>& r) { fn(r.begin(), r.end()); },
      tbb::static_partitioner());
}

void for_particles(std::size_t n, const RangeFn& fn) {
  // for_range over units of particle_unit particles: it runs serially exactly when n
  // would fit one grain (units <= grain / unit), as a loop over particles would.
  const std::size_t units = (n + particle_unit - 1) / particle_unit;
  for_range(units, particle_grain / particle_unit, [&](std::size_t u0, std::size_t u1) {
    fn(u0 * particle_unit, std::min(n, u1 * particle_unit));
  });
}

void for_particle_units(std::size_t n, const RangeFn& fn) {
  for_particles(n, [&](std::size_t b, std::size_t e) {
    for (std::size_t u = b; u < e; u += particle_unit) fn(u, std::min(e, u + particle_unit));
  });
}

void for_weighted_range(std::size_t n, const WeightFn& weight, const RangeFn& fn) {
  if (n == 0) return;
  const std::size_t runs = std::min<std::size_t>(static_cast<std::size_t>(threads()), n);
  if (runs <= 1) {
    fn(0, n);
    return;
  }
  std::vector<std::uint64_t> prefix(n + 1, 0);
  for (std::size_t i = 0; i < n; ++i) prefix[i + 1] = prefix[i] + weight(i) + 1;  // +1: no empty tail
  std::vector<std::size_t> cut(runs + 1, n);
  cut[0] = 0;
  for (std::size_t r = 1; r < runs; ++r) {
    const std::uint64_t target = prefix[n] * r / runs;
    // First index whose run-up weight reaches the target, kept after the previous cut.
    const auto it = std::lower_bound(prefix.begin(), prefix.end(), target);
    cut[r] = std::max(cut[r - 1], static_cast<std::size_t>(it - prefix.begin()));
    cut[r] = std::min(cut[r], n);
  }
  tbb::parallel_for(
      tbb::blocked_range<std::size_t>(0, runs, 1),
      [&](const tbb::blocked_range<std::size_t>& r) {
        for (std::size_t k = r.begin(); k < r.end(); ++k)
          if (cut[k] < cut[k + 1]) fn(cut[k], cut[k + 1]);
      },
      tbb::static_partitioner());
}

}  // namespace hydem::parallel
