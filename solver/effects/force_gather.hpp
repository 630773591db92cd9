// The gather half of contact_forces: each particle sums the force (and torque) of its
// pair slots, in ascending slot order, so the sums are thread-count independent by
// construction.
#pragma once
#include <cstddef>

namespace hydem {

struct World;

void gather_pair_forces(World& w);
// Particles [b, e) only, for a pipeline that runs the gather unit by unit with the
// per-particle stages after it.
void gather_pair_forces_of(World& w, std::size_t b, std::size_t e);

}  // namespace hydem
