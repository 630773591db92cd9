// How long one core takes to see a cache line the other core has just written, measured
// at the moment `hydem bench` runs. On a VM the two virtual CPUs can sit on physical cores
// that share a cache or not, and that can change from hour to hour; the 2-thread speed-up
// of a small scene follows it, because every step hands particle and pair data between
// the cores (bench/log.md).
#pragma once

namespace hydem::app {

struct HandoffLatency {
  bool measured = false;  // false when fewer than two CPUs are allowed
  int cpu_a = -1, cpu_b = -1;
  double median_ns = 0;   // one-way hand-off: half a round trip, median over rounds
  double min_ns = 0, max_ns = 0;
};

// Two threads pinned to the first two allowed CPUs pass a counter back and forth
// (`round_trips` per round, at most 0.25 s each, `rounds` rounds).
HandoffLatency measure_core_handoff(int rounds = 9, int round_trips = 20000);

}  // namespace hydem::app
