// What it costs one core to write lines the other core has read since its last write,
// the pattern of a 2-thread step at the boundary between the halves: thread 0's pairs
// read the positions, velocities and spins of thread 1's boundary grains, and thread 1
// then writes them in its integration (docs/performance.md, "Two threads"). Two threads pinned to the first two allowed CPUs take turns: the reader loads
// one double from a given fraction of the writer's lines (chosen at random, the same ones
// every round), then the writer sweeps its whole array, one add per double, and times the
// sweep. A machine probe, not part of the product, like core_handoff.
//   build/bench/shared_line_writes [doubles] [rounds]
// Prints the sweep's time with no line read and with 5, 20 and 50 % of them read, and the
// extra time per line read.
#include <pthread.h>
#include <sched.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <thread>
#include <vector>

#include "pin_cpus.hpp"

namespace {

constexpr std::size_t doubles_per_line = 8;

using probe::first_two_cpus;
using probe::pin_to;

// The writer's median sweep time [us] over `rounds` turns, with the reader loading the
// first double of each line in `read` before every sweep.
double median_sweep_us(const std::vector<int>& cpus, std::vector<double>& a, const std::vector<std::size_t>& read,
                       int rounds) {
  std::atomic<int> turn{0};  // odd: the writer's turn; even: the reader's
  std::vector<double> us(static_cast<std::size_t>(rounds), 0.0);
  std::thread writer([&] {
    pin_to(cpus[1]);
    for (int r = 0; r < rounds; ++r) {
      while (turn.load(std::memory_order_acquire) != 2 * r + 1) {}
      const auto t0 = std::chrono::steady_clock::now();
      for (double& x : a) x += 1e-9;
      us[static_cast<std::size_t>(r)] =
          1e6 * std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      turn.store(2 * r + 2, std::memory_order_release);
    }
  });
  pin_to(cpus[0]);
  volatile double sink = 0;
  for (int r = 0; r < rounds; ++r) {
    double s = 0;
    for (std::size_t line : read) s += a[line * doubles_per_line];
    sink = sink + s;
    turn.store(2 * r + 1, std::memory_order_release);
    while (turn.load(std::memory_order_acquire) != 2 * r + 2) {}
  }
  writer.join();
  std::sort(us.begin(), us.end());
  return us[us.size() / 2];
}

}  // namespace

int main(int argc, char** argv) {
  // 99,000 doubles: the positions, velocities and spins of 11,000 grains, half the
  // seeded k = 0.2 sample.
  const long n = argc > 1 ? std::atol(argv[1]) : 99000;
  const int rounds = argc > 2 ? std::atoi(argv[2]) : 400;
  if (n < static_cast<long>(doubles_per_line) || rounds < 1) {
    std::fprintf(stderr, "shared_line_writes: doubles (>= 8) and rounds (>= 1) must be positive integers\n");
    return 2;
  }
  const std::vector<int> cpus = first_two_cpus();
  if (cpus.size() < 2) {
    std::printf("shared-line writes: not measured (fewer than two CPUs allowed)\n");
    return 0;
  }
  std::vector<double> a(static_cast<std::size_t>(n), 1.0);
  const std::size_t lines = a.size() / doubles_per_line;
  std::printf("shared-line writes (reader CPU %d, writer CPU %d): a sweep over %ld doubles (%zu lines)\n", cpus[0],
              cpus[1], n, lines);
  const double base = median_sweep_us(cpus, a, {}, rounds);
  std::printf("  no line read by the other core: %.1f us\n", base);
  std::mt19937_64 rng(1);
  for (const double fraction : {0.05, 0.2, 0.5}) {
    std::vector<std::size_t> read;
    std::bernoulli_distribution pick(fraction);
    for (std::size_t l = 0; l < lines; ++l)
      if (pick(rng)) read.push_back(l);
    const double t = median_sweep_us(cpus, a, read, rounds);
    std::printf("  %2.0f %% of its lines read (%zu): %.1f us, %.0f ns more per line read\n", 100 * fraction,
                read.size(), t, read.empty() ? 0.0 : 1e3 * (t - base) / static_cast<double>(read.size()));
  }
  return 0;
}
