// Numerical guards: stop a run with a clear message, naming the step, the stage and the
// particle, before a non-finite value or an unphysical overlap reaches any output.
//  * after the force phase: every particle force finite;
//  * after the integrate phase: every position and velocity finite;
//  * every `every` steps: the deepest overlap below `max_overlap` x the smaller radius.
// The first offending particle (lowest id), or the deepest pair (lowest pair index on a
// tie), is reported, so the message is the same for any thread count.
#pragma once
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "core/kernel_stamp.hpp"
#include "core/sphere_geometry.hpp"
#include "core/types.hpp"

namespace hydem {

struct World;
struct Particles;

// "No particle" / "no pair" in the guards' answers.
inline constexpr std::size_t guard_none = std::numeric_limits<std::size_t>::max();

// A pair's overlap relative to the smaller radius, (ri + rj - |d|) / min(ri, rj), for the
// branch vector d between the centres: the one formula of the watchdog, the kernel's
// per-block answer for it and the import check, so that they agree bit for bit.
inline double overlap_ratio(double ri, double rj, const Vec3& d) { return overlap(ri, rj, d.norm()) / std::min(ri, rj); }

struct GuardSettings {
  bool enabled = true;
  double max_overlap = 0.5;  // relative to the smaller radius of the pair (see docs/robustness.md)
  int every = 10;            // steps between overlap checks
};

// The deepest overlap of touching pairs, relative to the smaller radius of the pair.
struct DeepestOverlap {
  double ratio = 0;          // 0: no touching pair
  std::uint64_t step = 0;    // when it was seen
  std::uint32_t i = 0, j = 0;
};

// The deepest overlap per kernel block (parallel::reduction_block pairs), formed by the
// contact kernel on the step the pipeline asks for (an overlap check is due), so that the
// check needs no pass of its own over the pairs: that pass ran on one thread and read
// every pair slot, half of them the other core's.
// Same pairs, ratios and tie rule as the pass, so the same answer.
struct KernelOverlap {
  struct Block {
    double ratio = 0;
    std::size_t pair = guard_none;
  };
  std::uint64_t wanted_step = std::numeric_limits<std::uint64_t>::max();
  KernelStamp stamp;  // set only on the steps the blocks were formed
  std::vector<Block> blocks;
};

// From the kernel's blocks when they are this step's, else by a pass over the pairs.
DeepestOverlap deepest_overlap(const World& w);

// Goes on with deepest over the touching pairs [b, e) in ascending q, from the stored
// slots (a later pair replaces it only with a strictly larger ratio): the full pass's loop,
// and the contact kernel's for a block split between two threads' runs.
void deepen_over_slots(const World& w, std::size_t b, std::size_t e, KernelOverlap::Block& deepest);

void check_forces_finite(const World& w, const std::string& stage);
void check_motion_finite(const World& w, const std::string& stage);

// Stops the run if the deepest overlap exceeds the limit; `seen` keeps the deepest of all
// checks so far (a run reports it: loaded soft hydrates come close to the limit).
void check_overlaps(const World& w, const GuardSettings& s, DeepestOverlap& seen);

}  // namespace hydem
