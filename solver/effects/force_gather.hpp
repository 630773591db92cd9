// The gather half of contact_forces: each particle sums the force (and torque) of its
// pair slots, in ascending slot order, so the sums are thread-count independent by
// construction.
#pragma once
#include <cstddef>
#include <cstdint>
#include <vector>

namespace hydem {

struct World;

// dense: per unit of parallel::particle_unit particles, which of two loops (same bits)
// sums its slots; learnt by the gather itself (ContactCaches::gather_dense).
void gather_pair_forces(World& w, std::vector<std::uint8_t>& dense);
// The same in two parts, for a pipeline that runs the gather unit by unit with the
// per-particle stages after it: prepare_gather sizes the units' loop flags (serial), then
// gather_pair_forces_of sums particles [b, e), b a multiple of parallel::particle_unit.
void prepare_gather(const World& w, std::vector<std::uint8_t>& dense);
void gather_pair_forces_of(World& w, std::vector<std::uint8_t>& dense, std::size_t b, std::size_t e);

}  // namespace hydem
