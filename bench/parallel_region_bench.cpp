// What a parallel region costs on this machine, apart from the physics (Google Benchmark).
// Scene (a) of `hydem bench` runs six regions per step over 1,300 particles; its
// per-particle stages take 2-3x longer at 2 threads than at 1 (bench/log.md). These
// cases separate the candidates:
//   Region/n/threads        one region of an integrator-like loop (x += v dt, v += f dt):
//                            the fork-join itself;
//   OwnerWriteRemoteRead    the same loop, then a region in which each particle reads
//                            the positions of 8 partners, 2 of them anywhere in the other
//                            thread's half (as the contact kernel reads j), step after step:
//                            lines the owner writes are then shared with the other core and
//                            every write must take them back. A worst case: in a real
//                            sample only particles near the halves' interfaces have
//                            partners across (about a quarter of the pairs at 1,300 grains).
// Time is per region (Region) or per write+read step (OwnerWriteRemoteRead); real time.
// Region's counter off_caller: the fraction of chunks another thread ran, over 2,000
// untimed regions (2 chunks per region: 0.5 means the second always ran on the worker).
//   build/bench/parallel_region_bench
#include <benchmark/benchmark.h>

#include <atomic>
#include <thread>
#include <vector>

#include "core/parallel.hpp"
#include "core/random.hpp"
#include "core/types.hpp"

namespace {

using hydem::Vec3;

struct Data {
  std::vector<Vec3> x, v, f;
  std::vector<std::uint32_t> partner;  // per particle: 8 partners, a quarter in the other half
  explicit Data(std::size_t n) : x(n, Vec3(1, 2, 3)), v(n, Vec3(1e-3, 0, 0)), f(n, Vec3(0, 0, 1e-3)) {
    hydem::Random rng(7);
    for (std::size_t k = 0; k < n; ++k)
      for (int m = 0; m < 8; ++m) {
        const std::size_t half = k < n / 2 ? 0 : n / 2;
        const std::size_t other = half == 0 ? n / 2 : 0;
        const std::size_t base = m < 2 ? other : half;  // 2 of 8 partners across the halves
        partner.push_back(static_cast<std::uint32_t>(base + static_cast<std::size_t>(rng.uniform(0, 1) * (n / 2 - 1))));
      }
  }
};

void integrate(Data& d, std::atomic<long>* chunks = nullptr, std::atomic<long>* off_caller = nullptr) {
  const std::thread::id caller = std::this_thread::get_id();
  hydem::parallel::for_particles(d.x.size(), [&](std::size_t b, std::size_t e) {
    if (chunks) {
      ++*chunks;
      if (std::this_thread::get_id() != caller) ++*off_caller;
    }
    for (std::size_t k = b; k < e; ++k) {
      d.v[k] += 1e-6 * d.f[k];
      d.x[k] += 1e-6 * d.v[k];
    }
  });
}

void read_partners(Data& d) {
  hydem::parallel::for_particles(d.x.size(), [&](std::size_t b, std::size_t e) {
    for (std::size_t k = b; k < e; ++k) {
      Vec3 s = Vec3::Zero();
      for (int m = 0; m < 8; ++m) s += d.x[d.partner[8 * k + m]] - d.x[k];
      d.f[k] = 1e-9 * s;
    }
  });
}

void Region(benchmark::State& st) {
  hydem::parallel::set_threads(static_cast<int>(st.range(1)));
  Data d(static_cast<std::size_t>(st.range(0)));
  std::atomic<long> chunks{0}, off_caller{0};  // counted in 2,000 untimed regions first:
  for (int r = 0; r < 2000; ++r) integrate(d, &chunks, &off_caller);  // the atomics share a line
  for (auto _ : st) integrate(d);
  st.counters["off_caller"] = static_cast<double>(off_caller) / static_cast<double>(chunks);
  hydem::parallel::set_threads(0);
}

// An empty region of 1,300 particles: the fork-join alone.
void EmptyRegion(benchmark::State& st) {
  hydem::parallel::set_threads(static_cast<int>(st.range(0)));
  for (auto _ : st) hydem::parallel::for_particles(1300, [](std::size_t b, std::size_t e) { benchmark::DoNotOptimize(b + e); });
  hydem::parallel::set_threads(0);
}

void OwnerWriteRemoteRead(benchmark::State& st) {
  hydem::parallel::set_threads(static_cast<int>(st.range(1)));
  Data d(static_cast<std::size_t>(st.range(0)));
  for (auto _ : st) {
    integrate(d);
    read_partners(d);
  }
  hydem::parallel::set_threads(0);
}

BENCHMARK(Region)->ArgsProduct({{1300, 2600, 5200, 24300}, {1, 2}})->UseRealTime();
BENCHMARK(EmptyRegion)->Arg(1)->Arg(2)->UseRealTime();
BENCHMARK(OwnerWriteRemoteRead)->ArgsProduct({{1300, 24300}, {1, 2}})->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
