#include "app/core_handoff.hpp"

#include <pthread.h>
#include <sched.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <thread>
#include <vector>

namespace hydem::app {
namespace {

bool pin_to(int cpu) {
  cpu_set_t set;
  CPU_ZERO(&set);
  CPU_SET(cpu, &set);
  return pthread_setaffinity_np(pthread_self(), sizeof(set), &set) == 0;
}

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

}  // namespace

HandoffLatency measure_core_handoff(int rounds, int round_trips) {
  HandoffLatency out;
  cpu_set_t allowed;
  CPU_ZERO(&allowed);
  if (sched_getaffinity(0, sizeof(allowed), &allowed) != 0) return out;
  std::vector<int> cpus;
  for (int c = 0; c < CPU_SETSIZE && cpus.size() < 2; ++c)
    if (CPU_ISSET(c, &allowed)) cpus.push_back(c);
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

}  // namespace hydem::app
