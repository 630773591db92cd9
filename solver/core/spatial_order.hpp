// Morton (Z-curve) ordering of particles by cell position. Applied once when a sample
// is created or imported (never during a run, so particle ids stay stable): it puts
// spatial neighbours close in memory, so the pair kernel's random reads stay in cache
// and each thread's share of particles and pairs stays on one core.
#pragma once
#include <vector>

#include "core/particles.hpp"
#include "core/periodic_cell.hpp"

namespace hydem {

// Permutation that sorts particles by Morton code (stable: ties keep their order).
std::vector<Index> morton_order(const Particles& p, const PeriodicCell& cell);
// Reorders every allocated per-particle array by `order` (new k = old order[k]).
void apply_order(Particles& p, const std::vector<Index>& order);
// The same, keeping clump membership (member ids renumbered, ascending per clump).
struct World;
void apply_order(World& w, const std::vector<Index>& order);

}  // namespace hydem
