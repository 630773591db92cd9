// The only door to threading. Every parallel loop of the solver goes through here so the
// rules that keep results bit-identical for any thread count live in one place:
//  * a loop body's result never depends on how its range is chunked;
//  * each index writes only its own slots (no atomics, no per-thread accumulators);
//  * reductions sum fixed-size blocks, then add the block sums in block order.
#pragma once
#include <cstddef>
#include <cstdint>
#include <functional>
#include <vector>

#include "core/run_balance.hpp"

namespace hydem::parallel {

// Sets the number of worker threads for the rest of the process (0 = all cores).
void set_threads(int n);
int threads();

// Times each piece of every parallel region from now on (off by default: it costs two
// clock reads per piece). busy[t] is then the time inside piece t of the regions (the
// part of each loop the static partitioner hands to thread t), summed since the thread
// count was last set; part_busy_seconds overwrites busy with it.
void set_part_timing(bool on);
bool part_timing();
void part_busy_seconds(std::vector<double>& busy);

using RangeFn = std::function<void(std::size_t begin, std::size_t end)>;

// Runs fn over [0, n) in chunks of about `grain` indices or more.
void for_range(std::size_t n, std::size_t grain, const RangeFn& fn);

// Runs fn over the particles [0, n) in chunks of about particle_grain, each starting at a
// multiple of particle_unit: every per-particle loop over the same n gets the same chunks
// (and, by the static partitioner, the same threads), and a chunk can be named by
// begin / particle_unit.
void for_particles(std::size_t n, const RangeFn& fn);

// Fills `cuts` with the chunk starts of for_particles over n at the present thread count,
// and n: chunk t is [cuts[t], cuts[t+1]) (one chunk, {0, n}, when it runs serially), in
// place, so the per-step caller allocates nothing; are_particle_cuts checks a list
// against them.
void particle_cuts(std::size_t n, std::vector<std::size_t>& cuts);
bool are_particle_cuts(const std::vector<std::size_t>& cuts, std::size_t n);

// Runs work over [0, n) as one contiguous run per thread, cut by `balance`, which then
// learns from the runs' times (core/run_balance.hpp). Like every loop here, the result
// must not depend on the cut.
void for_balanced_runs(std::size_t n, RunBalance& balance, const RangeFn& work);

inline constexpr std::size_t particle_unit = 64;

// Chunk sizes of per-particle and per-pair loops. Chunks are handed to threads by a
// static partitioner, so the same particles (and, as pairs are sorted by i, their
// pairs) stay on the same core step after step. Results never depend on chunking.
// 512: small samples still split their particle loops across the threads the way their
// pairs are split.
inline constexpr std::size_t particle_grain = 512;
inline constexpr std::size_t pair_grain = 512;
static_assert(particle_grain % particle_unit == 0, "particle chunks are whole units");

// Block size of every reduction: independent of thread count by construction.
inline constexpr std::size_t reduction_block = 512;

// Reductions over fewer blocks than this run on the calling thread: summing a few
// thousand values takes less time than handing half of them to another core (records and
// the energy ledger of the 1,300-grain sample). Same blocks, same result. The per-step
// checks (guards, rebuild test) use reduce_exact_over_particles below instead.
inline constexpr std::size_t parallel_reduction_blocks = 16;

// Deterministic reduction: block b covers [b*block, min(n,(b+1)*block)); partial(b,e)
// returns that block's value; the results are combined in ascending block order.
template <class T, class Partial, class Combine>
T reduce(std::size_t n, T identity, Partial partial, Combine combine) {
  const std::size_t nb = (n + reduction_block - 1) / reduction_block;
  std::vector<T> parts(nb, identity);
  const auto blocks = [&](std::size_t b0, std::size_t b1) {
    for (std::size_t b = b0; b < b1; ++b) {
      const std::size_t s = b * reduction_block;
      const std::size_t e = s + reduction_block < n ? s + reduction_block : n;
      parts[b] = partial(s, e);
    }
  };
  if (nb < parallel_reduction_blocks)
    blocks(0, nb);
  else
    for_range(nb, 1, blocks);
  T acc = identity;
  for (const T& p : parts) acc = combine(acc, p);
  return acc;
}

// Reduction over particles for a combine that gives the same result in any grouping
// (max, min, first index): run over the chunks of the per-particle loops (for_particles), so that each
// thread reads only the particles it wrote in those loops. Run on the calling thread
// instead (as `reduce` does for small n), it would pull every line the other core wrote
// this step across, and that core would pull them back on its next write. Chunks of
// for_particles start at multiples of particle_unit, so begin / particle_unit gives each
// its own slot.
template <class T, class Partial, class Combine>
T reduce_exact_over_particles(std::size_t n, T identity, Partial partial, Combine combine) {
  std::vector<T> parts(n / particle_unit + 1, identity);
  for_particles(n, [&](std::size_t b, std::size_t e) { parts[b / particle_unit] = partial(b, e); });
  T acc = identity;
  for (const T& p : parts) acc = combine(acc, p);
  return acc;
}

}  // namespace hydem::parallel
