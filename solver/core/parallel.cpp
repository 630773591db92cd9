#include "core/parallel.hpp"
#include "core/thread_team.hpp"

#include <oneapi/tbb/blocked_range.h>
#include <oneapi/tbb/global_control.h>
#include <oneapi/tbb/info.h>
#include <oneapi/tbb/parallel_for.h>
#include <oneapi/tbb/partitioner.h>
#include <oneapi/tbb/task_arena.h>

#include <algorithm>
#include <chrono>
#include <map>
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
std::unique_ptr<ThreadTeam> g_team;

// TBB runs the team's helper loops on its workers, in an arena of n slots. The arenas are
// never destroyed: a helper that is leaving may still be inside one when the team is
// replaced or the process ends. Nor is their map, so that they stay reachable to the end
// and LeakSanitizer does not report them (it checks after static destructors have run).
tbb::task_arena& arena_for(int n) {
  static auto* const arenas = new std::map<int, tbb::task_arena*>;
  tbb::task_arena*& a = (*arenas)[n];
  if (!a) a = new tbb::task_arena(n);
  return *a;
}

ThreadTeam& team() {
  if (!g_team || g_team->members() != threads()) {
    tbb::task_arena& arena = arena_for(threads());
    g_team = std::make_unique<ThreadTeam>(threads(), [&arena](std::function<void()> loop) { arena.enqueue(std::move(loop)); });
  }
  return *g_team;
}

// More threads than CPUs this process may use (TBB reads the affinity mask): the team's
// spinning helpers would hold the CPUs the others need, so such regions go to TBB's
// parallel_for instead. The same pieces, the same bits.
bool oversubscribed() {
  static const int cpus = static_cast<int>(tbb::info::default_concurrency());
  return threads() > cpus;
}

// Runs piece(p, b, e) on the non-empty pieces [b, e) = [cut(p), cut(p+1)) of a region,
// piece p on team member p (TBB's static partitioner does the same when oversubscribed),
// so that a thread keeps its particles' and pairs' lines in its own cache step after
// step. The team, not TBB's scheduler, starts the pieces: a region then costs a cache-line
// hand-off between the cores instead of a worker's wake-up (what that buys:
// docs/performance.md).
template <class Cut, class Piece>
void run_cut(std::size_t pieces, const Cut& cut, const Piece& piece) {
  // g_busy has a slot per thread, and a region never has more pieces than threads.
  const bool timed = g_part_timing && pieces <= g_busy.size();
  auto one = [&](std::size_t p) {
    const std::size_t b = cut(p), e = cut(p + 1);
    if (b >= e) return;
    if (!timed) {
      piece(p, b, e);
      return;
    }
    const auto t0 = std::chrono::steady_clock::now();
    piece(p, b, e);
    g_busy[p].seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  };
  if (!oversubscribed()) {
    team().run(pieces, one);
    return;
  }
  tbb::parallel_for(
      tbb::blocked_range<std::size_t>(0, pieces, 1),
      [&](const tbb::blocked_range<std::size_t>& r) {
        for (std::size_t p = r.begin(); p < r.end(); ++p) one(p);
      },
      tbb::static_partitioner());
}
}  // namespace

void set_threads(int n) {
  if (n <= 0) n = tbb::info::default_concurrency();
  g_control = std::make_unique<tbb::global_control>(tbb::global_control::max_allowed_parallelism,
                                                    static_cast<std::size_t>(n));
  g_threads = n;  // the next region makes a team of n (team())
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
