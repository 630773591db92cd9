#include "core/parallel.hpp"

#include <oneapi/tbb/blocked_range.h>
#include <oneapi/tbb/global_control.h>
#include <oneapi/tbb/info.h>
#include <oneapi/tbb/parallel_for.h>
#include <oneapi/tbb/partitioner.h>
#include <oneapi/tbb/task_arena.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <map>
#include <memory>
#include <vector>

#include "core/thread_team.hpp"

namespace hydem::parallel {
namespace {
std::unique_ptr<tbb::global_control> g_control;
int g_threads = 0;
std::unique_ptr<ThreadTeam> g_team;
bool g_part_timing = false;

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
    g_team->set_timing(g_part_timing);
  }
  return *g_team;
}

// More threads than CPUs this process may use (TBB reads the affinity mask): the team's
// spinning helpers would hold the CPUs the others need, so such regions go to TBB's
// parallel_for instead. Same pieces, same bits.
bool oversubscribed() {
  static const int cpus = static_cast<int>(tbb::info::default_concurrency());
  return threads() > cpus;
}

// Runs fn on the pieces [cut[p], cut[p+1]) of a region, piece p on team member p.
template <class Cut>
void run_cut(std::size_t pieces, const Cut& cut, const RangeFn& fn) {
  auto piece = [&](std::size_t p) {
    const std::size_t b = cut(p), e = cut(p + 1);
    if (b < e) fn(b, e);
  };
  if (oversubscribed()) {
    tbb::parallel_for(
        tbb::blocked_range<std::size_t>(0, pieces, 1),
        [&](const tbb::blocked_range<std::size_t>& r) {
          for (std::size_t p = r.begin(); p < r.end(); ++p) piece(p);
        },
        tbb::static_partitioner());
    return;
  }
  team().run(pieces, piece);
}
}  // namespace

void set_threads(int n) {
  if (n <= 0) n = tbb::info::default_concurrency();
  g_team.reset();  // its helpers leave; the next region starts the new team's
  g_control = std::make_unique<tbb::global_control>(tbb::global_control::max_allowed_parallelism,
                                                    static_cast<std::size_t>(n));
  g_threads = n;
}

void set_part_timing(bool on) {
  g_part_timing = on;
  team().set_timing(on);
}

bool part_timing() { return g_part_timing; }

void part_busy_seconds(std::vector<double>& busy) {
  busy.assign(static_cast<std::size_t>(threads()), 0.0);
  team().add_busy_seconds(busy);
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
  // One contiguous piece per thread, none much below a grain: each thread gets the same
  // part of every loop over the same n, step after step.
  const std::size_t pieces = std::min<std::size_t>(static_cast<std::size_t>(threads()), (n + grain - 1) / grain);
  run_cut(pieces, [&](std::size_t p) { return n * p / pieces; }, fn);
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

namespace {
// Run p's carry is done for the region of this epoch (epochs only grow). One line each:
// run p writes its own, run p+1 reads it.
struct alignas(64) CarryDone {
  std::atomic<std::uint64_t> epoch{0};
};
std::uint64_t g_carry_epoch = 0;
std::unique_ptr<CarryDone[]> g_carry_done;
std::size_t g_carry_done_size = 0;
}  // namespace

void for_balanced_runs(std::size_t n, std::size_t grain, RunBalance& balance, const RangeFn& work,
                       const RangeFn& carry) {
  if (n == 0) return;
  if (grain == 0) grain = 1;
  const std::size_t runs = std::min<std::size_t>(static_cast<std::size_t>(threads()), (n + grain - 1) / grain);
  if (runs <= 1) {
    work(0, n);
    carry(0, n);
    return;
  }
  const std::vector<std::size_t> cut = balance.cuts(n, grain, runs);
  if (oversubscribed()) {
    // TBB may run a later run before an earlier one on the same thread, so no run may
    // wait for another: the carries run here, in order, after all the work. The times of
    // more threads than CPUs would teach the balance nothing.
    run_cut(runs, [&cut](std::size_t p) { return cut[p]; }, work);
    for (std::size_t p = 0; p < runs; ++p)
      if (cut[p] < cut[p + 1]) carry(cut[p], cut[p + 1]);
    return;
  }
  if (g_carry_done_size < runs) {  // between regions: no run reads these now
    g_carry_done = std::make_unique<CarryDone[]>(runs);
    g_carry_done_size = runs;
  }
  const std::uint64_t epoch = ++g_carry_epoch;
  std::vector<double> seconds(runs, 0.0);
  CarryDone* const done = g_carry_done.get();
  auto piece = [&](std::size_t p) {
    // Published even if work or carry throws, so that later runs do not wait forever (the
    // region then rethrows).
    struct Publish {
      CarryDone& d;
      std::uint64_t epoch;
      ~Publish() { d.epoch.store(epoch, std::memory_order_release); }
    } publish{done[p], epoch};
    const std::size_t b = cut[p], e = cut[p + 1];
    const auto t0 = std::chrono::steady_clock::now();
    if (b < e) work(b, e);
    seconds[p] = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (p > 0) wait_until(done[p - 1].epoch, epoch);
    if (b < e) carry(b, e);
  };
  team().run(runs, piece);
  balance.learn(cut, seconds);
}

}  // namespace hydem::parallel
