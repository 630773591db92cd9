// Morton (Z-curve) ordering of particles by cell position. Applied once when a sample
// is created or imported (never during a run, so particle ids stay stable): it puts
// spatial neighbours close in memory, so the pair kernel's random reads stay in cache
// and each thread's share of particles and pairs stays on one core.
#pragma once
#include <cstdint>
#include <vector>

#include "core/particles.hpp"
#include "core/periodic_cell.hpp"

namespace hydem {

// Each particle's Morton code: 20 bits per axis of its wrapped cell coordinates.
std::vector<std::uint64_t> morton_codes(const Particles& p, const PeriodicCell& cell);
// Permutation that sorts particles by Morton code (stable: ties keep their order).
std::vector<Index> morton_order(const Particles& p, const PeriodicCell& cell);
// Reorders every allocated per-particle array by `order` (new k = old order[k]).
void apply_order(Particles& p, const std::vector<Index>& order);
// The same for a world: clump membership (member ids renumbered, ascending per clump),
// the members' body offsets and the pair store's ids (each slot and its history kept). The
// order must keep every stored pair's i < j and the slots' (i, j) order, as one does that
// keeps the relative order of all paired particles (seeding's merge); an internal error
// otherwise. The neighbor list is rebuilt on the next step.
struct World;
void apply_order(World& w, const std::vector<Index>& order);

}  // namespace hydem
