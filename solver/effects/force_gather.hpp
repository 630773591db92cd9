// The gather half of contact_forces: each particle sums the force (and torque) of its
// pair slots, in ascending slot order, so the sums are thread-count independent by
// construction.
#pragma once
#include <cstddef>

namespace hydem {

struct World;

void gather_pair_forces(World& w);
// The same in two parts, for a pipeline that runs the gather unit by unit with the
// per-particle stages after it: prepare_gather sizes the units' loop flags (serial), then
// gather_pair_forces_of sums particles [b, e), b a multiple of parallel::particle_unit.
void prepare_gather(World& w);
void gather_pair_forces_of(World& w, std::size_t b, std::size_t e);

}  // namespace hydem
