// Numerical guards: stop a run with a clear message, naming the step, the stage and the
// particle, before a non-finite value or an unphysical overlap reaches any output.
//  * after the force phase: every particle force finite;
//  * after the integrate phase: every position and velocity finite;
//  * every `every` steps: the deepest overlap below `max_overlap` x the smaller radius.
// The first offending particle (lowest id), or the deepest pair (lowest pair index on a
// tie), is reported, so the message is the same for any thread count.
#pragma once
#include <cstdint>
#include <string>

namespace hydem {

struct World;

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

DeepestOverlap deepest_overlap(const World& w);

void check_forces_finite(const World& w, const std::string& stage);
void check_motion_finite(const World& w, const std::string& stage);
// Stops the run if the deepest overlap exceeds the limit; `seen` keeps the deepest of all
// checks so far (a run reports it: loaded soft hydrates come close to the limit).
void check_overlaps(const World& w, const GuardSettings& s, DeepestOverlap& seen);

}  // namespace hydem
