// Numerical guards: stop a run with a clear message, naming the step, the stage and the
// particle, before a non-finite value or an unphysical overlap reaches any output.
//  * after the force phase: every particle force finite;
//  * after the integrate phase: every position and velocity finite;
//  * every `every` steps: the deepest overlap below `max_overlap` x the smaller radius.
// The first offending particle (lowest id) is reported, so the message is the same for
// any thread count.
#pragma once
#include <cstdint>
#include <string>

namespace hydem {

struct World;

struct GuardSettings {
  bool enabled = true;
  double max_overlap = 0.25; // relative to the smaller radius of the pair (see docs/robustness.md)
  int every = 10;            // steps between overlap checks
};

void check_forces_finite(const World& w, const std::string& stage);
void check_motion_finite(const World& w, const std::string& stage);
void check_overlaps(const World& w, const GuardSettings& s);

}  // namespace hydem
