// Scalar measures of a sample at one instant (all thread-invariant reductions):
// porosity, coordination numbers, unbalanced-force ratio, kinetic energy, sliding.
#pragma once
#include <cstdint>
#include <vector>

#include "core/types.hpp"

namespace hydem {

struct World;

// Porosity of the spheres whose group is in `groups` (empty = all): 1 - V_s / V_cell.
double porosity(const World& w, const std::vector<int>& groups = {});

struct ContactCounts {
  std::size_t contacts = 0;        // touching pairs
  std::size_t sliding = 0;         // touching pairs at the Coulomb limit
  std::vector<std::size_t> by_group_pair;  // [ga * n_groups + gb], ga <= gb
};
ContactCounts count_contacts(const World& w);

// Contacts by the study's two groups (a group index < 0 means absent).
struct GroupContacts {
  std::size_t n_sand = 0, n_hydrate = 0;
  std::size_t sand_sand = 0, sand_hydrate = 0, hydrate_hydrate = 0;
  std::size_t hydrates_loaded = 0;  // hydrates with at least two touching contacts
};
GroupContacts group_contacts(const World& w, int sand_group, int hydrate_group);

// Mean |sum of contact forces on a body| over bodies with contacts, divided by the mean
// contact force magnitude (YADE's definition); a clump is one body. Computed from the
// pair results, so it is the undamped resultant.
double unbalanced_force_ratio(const World& w);

// Kinetic energy of the fluctuating motion with physical (unscaled) masses [J].
double kinetic_energy(const World& w);

}  // namespace hydem
