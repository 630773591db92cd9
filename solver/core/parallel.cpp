#include "core/parallel.hpp"

#include <oneapi/tbb/blocked_range.h>
#include <oneapi/tbb/global_control.h>
#include <oneapi/tbb/info.h>
#include <oneapi/tbb/parallel_for.h>
#include <oneapi/tbb/partitioner.h>

#include <algorithm>
#include <chrono>
#include <memory>
#include <vector>

namespace hydem::parallel {
namespace {
std::unique_ptr<tbb::global_control> g_control;
int g_threads = 0;
bool g_part_timing = false;
// Per piece of a region (piece p of every region is the same part of its loop), the
// seconds spent in it since the thread count was set: one slot per piece, one line each,
// so that the pieces' writes do not share a line.
struct alignas(64) Busy {
  double seconds = 0;
};
std::vector<Busy> g_busy;

// Runs piece(p, b, e) on the non-empty pieces [b, e) = [cut(p), cut(p+1)) of a region.
// The static partitioner hands piece p to the same worker every region, so that a thread
// keeps its particles' and pairs' lines in its own cache step after step.
template <class Cut, class Piece>
void run_cut(std::size_t pieces, const Cut& cut, const Piece& piece) {
  // g_busy has a slot per thread, and a region never has more pieces than threads.
  const bool timed = g_part_timing && pieces <= g_busy.size();
  tbb::parallel_for(
      tbb::blocked_range<std::size_t>(0, pieces, 1),
      [&](const tbb::blocked_range<std::size_t>& r) {
        for (std::size_t p = r.begin(); p < r.end(); ++p) {
          const std::size_t b = cut(p), e = cut(p + 1);
          if (b >= e) continue;
          if (!timed) {
            piece(p, b, e);
            continue;
          }
          const auto t0 = std::chrono::steady_clock::now();
          piece(p, b, e);
          g_busy[p].seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        }
      },
      tbb::static_partitioner());
}
}  // namespace

void set_threads(int n) {
  if (n <= 0) n = tbb::info::default_concurrency();
  g_control = std::make_unique<tbb::global_control>(tbb::global_control::max_allowed_parallelism,
                                                    static_cast<std::size_t>(n));
  g_threads = n;
  g_busy.assign(static_cast<std::size_t>(n), Busy{});
}

void set_part_timing(bool on) {
  g_part_timing = on;
  // Between regions: no piece writes these now.
  if (g_busy.size() != static_cast<std::size_t>(threads())) g_busy.assign(static_cast<std::size_t>(threads()), Busy{});
}

bool part_timing() { return g_part_timing; }

void part_busy_seconds(std::vector<double>& busy) {
  busy.assign(static_cast<std::size_t>(threads()), 0.0);
  for (std::size_t p = 0; p < busy.size() && p < g_busy.size(); ++p) busy[p] = g_busy[p].seconds;
}

int threads() {
  return g_threads > 0 ? g_threads : static_cast<int>(tbb::info::default_concurrency());
}

namespace {
// How many contiguous pieces for_range cuts [0, n) into: one per thread, none much below a
// grain, each thread getting the same part of every loop over the same n, step after step;
// one (run serially) for a loop that fits a grain.
std::size_t range_pieces(std::size_t n, std::size_t grain) {
  if (grain == 0) grain = 1;
  if (n <= grain || threads() == 1) return 1;
  return std::min<std::size_t>(static_cast<std::size_t>(threads()), (n + grain - 1) / grain);
}
}  // namespace

void for_range(std::size_t n, std::size_t grain, const RangeFn& fn) {
  if (n == 0) return;
  const std::size_t pieces = range_pieces(n, grain);
  if (pieces == 1) {
    fn(0, n);
    return;
  }
  run_cut(pieces, [&](std::size_t p) { return n * p / pieces; },
          [&](std::size_t, std::size_t b, std::size_t e) { fn(b, e); });
}

namespace {
// for_range over units of particle_unit particles: it runs serially exactly when n would
// fit one grain (units <= grain / unit), as a loop over particles would. In closed form,
// so that the per-particle loops build no vector of cuts each time.
struct ParticleSplit {
  std::size_t n, units, pieces;
  explicit ParticleSplit(std::size_t n_particles)
      : n(n_particles),
        units((n + particle_unit - 1) / particle_unit),
        pieces(units == 0 ? 1 : range_pieces(units, particle_grain / particle_unit)) {}
  std::size_t cut(std::size_t p) const { return std::min(n, units * p / pieces * particle_unit); }
};
}  // namespace

void particle_cuts(std::size_t n, std::vector<std::size_t>& cuts) {
  const ParticleSplit split(n);
  cuts.resize(split.pieces + 1);
  for (std::size_t p = 0; p <= split.pieces; ++p) cuts[p] = split.cut(p);
}

bool are_particle_cuts(const std::vector<std::size_t>& cuts, std::size_t n) {
  const ParticleSplit split(n);
  if (cuts.size() != split.pieces + 1) return false;
  for (std::size_t p = 0; p <= split.pieces; ++p)
    if (cuts[p] != split.cut(p)) return false;
  return true;
}

void for_particles(std::size_t n, const RangeFn& fn) {
  if (n == 0) return;
  const ParticleSplit split(n);
  if (split.pieces == 1) {
    fn(0, n);
    return;
  }
  run_cut(split.pieces, [&](std::size_t p) { return split.cut(p); },
          [&](std::size_t, std::size_t b, std::size_t e) { fn(b, e); });
}

void for_balanced_runs(std::size_t n, RunBalance& balance, const RangeFn& work) {
  const std::size_t runs = std::min<std::size_t>(static_cast<std::size_t>(threads()), n);
  if (runs <= 1) {
    if (n > 0) work(0, n);
    return;
  }
  const std::vector<std::size_t> cut = balance.cuts(n, 1, runs);
  std::vector<double> seconds(runs, 0.0);
  run_cut(runs, [&cut](std::size_t p) { return cut[p]; }, [&](std::size_t p, std::size_t b, std::size_t e) {
    const auto t0 = std::chrono::steady_clock::now();
    work(b, e);
    seconds[p] = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  });
  balance.learn(cut, seconds);
}

}  // namespace hydem::parallel
