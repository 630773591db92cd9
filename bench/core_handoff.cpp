// How long one core takes to see a cache line the other core has just written: two
// threads pinned to the first two allowed CPUs pass a counter back and forth. On a VM the
// two virtual CPUs can sit on physical cores that share a cache or not, and that can change
// from hour to hour; a 2-thread speed-up follows it, because every step hands particle and
// pair data between the cores (bench/log.md). A machine probe, not part of the product:
// the bench scripts run it next to `hydem bench`.
//   build/bench/core_handoff [rounds] [round trips per round]
#include <pthread.h>
#include <sched.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <thread>
#include <vector>

#include "pin_cpus.hpp"

namespace {

using probe::pin_to;

struct HandoffLatency {
  bool measured = false;  // false when fewer than two CPUs are allowed
  int cpu_a = -1, cpu_b = -1;
  double median_ns = 0;   // one-way hand-off: half a round trip, median over rounds
  double min_ns = 0, max_ns = 0;
};

// One round: the counter's line bounces between the two cores 2 * round_trips times, or
// for at most `limit` seconds (a CPU busy with another process would otherwise stall the
// bench): the time per hand-off is over the round trips done.
double one_round_ns(int cpu_b, long round_trips, double limit) {
  constexpr long stop = -1;
  alignas(64) std::atomic<long> turn{0};
  std::atomic<bool> ready{false};
  std::thread partner([&] {
    pin_to(cpu_b);
    ready.store(true, std::memory_order_release);
    for (long k = 0;; ++k) {
      long t;
      while ((t = turn.load(std::memory_order_acquire)) != 2 * k + 1 && t != stop) {}
      // A swap, not a store: the caller may have given up on this round trip and written
      // `stop` meanwhile, which a plain store would overwrite (and the join would hang).
      if (t == stop || !turn.compare_exchange_strong(t, 2 * k + 2, std::memory_order_acq_rel)) return;
    }
  });
  while (!ready.load(std::memory_order_acquire)) {}
  using clock = std::chrono::steady_clock;
  const auto t0 = clock::now();
  const auto late = [&] { return std::chrono::duration<double>(clock::now() - t0).count() > limit; };
  long done = 0;
  bool gave_up = false;
  for (; done < round_trips && !gave_up; ++done) {
    turn.store(2 * done + 1, std::memory_order_release);
    // The clock is read inside the wait too: with the partner's CPU taken by another
    // process (or under valgrind) a single round trip can take a whole time slice.
    for (long spins = 1; turn.load(std::memory_order_acquire) != 2 * done + 2; ++spins)
      if (spins % 4096 == 0 && late()) {
        gave_up = true;
        break;
      }
    if (done % 256 == 255 && late()) gave_up = true;
  }
  const double s = std::chrono::duration<double>(clock::now() - t0).count();
  turn.store(stop, std::memory_order_release);
  partner.join();
  return 1e9 * s / (2.0 * static_cast<double>(done));  // done >= 1: the loop ran once
}

HandoffLatency measure_core_handoff(int rounds, int round_trips) {
  HandoffLatency out;
  const std::vector<int> cpus = probe::first_two_cpus();
  if (cpus.size() < 2) return out;
  // The calling thread is pinned for the measurement only, then given its CPUs back.
  cpu_set_t before;
  pthread_getaffinity_np(pthread_self(), sizeof(before), &before);
  pin_to(cpus[0]);
  std::vector<double> ns;
  for (int r = 0; r < rounds; ++r) ns.push_back(one_round_ns(cpus[1], round_trips, 0.25));
  pthread_setaffinity_np(pthread_self(), sizeof(before), &before);
  std::sort(ns.begin(), ns.end());
  out.measured = true;
  out.cpu_a = cpus[0];
  out.cpu_b = cpus[1];
  out.median_ns = ns[ns.size() / 2];
  out.min_ns = ns.front();
  out.max_ns = ns.back();
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  const int rounds = argc > 1 ? std::atoi(argv[1]) : 9;
  const int round_trips = argc > 2 ? std::atoi(argv[2]) : 20000;
  if (rounds < 1 || round_trips < 1) {
    std::fprintf(stderr, "core_handoff: rounds and round trips must be positive integers\n");
    return 2;
  }
  const HandoffLatency h = measure_core_handoff(rounds, round_trips);
  if (!h.measured) {
    std::printf("cross-core line hand-off: not measured (fewer than two CPUs allowed)\n");
    return 0;
  }
  std::printf("cross-core line hand-off (CPUs %d and %d): %.0f ns median, %.0f-%.0f ns over rounds\n", h.cpu_a,
              h.cpu_b, h.median_ns, h.min_ns, h.max_ns);
  return 0;
}
