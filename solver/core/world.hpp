// Everything a stage may touch: particles, materials, the cell, the pair store, the
// neighbor list and the clock. Stages hold their own parameters; the world holds state.
#pragma once
#include <cstdint>
#include <string>

#include "core/clump_store.hpp"
#include "core/contacts.hpp"
#include "core/energy_books.hpp"
#include "core/guards.hpp"
#include "core/materials.hpp"
#include "core/verlet_list.hpp"
#include "core/particles.hpp"
#include "core/periodic_cell.hpp"

namespace hydem {

struct World {
  Particles particles;
  MaterialTable table;
  PeriodicCell cell;
  Pairs pairs;
  NeighborList neighbors;

  double time = 0;          // [s]
  double dt = 0;            // [s], fixed for a run (chosen at setup, stored, reused on resume)
  std::uint64_t step = 0;   // steps done since the state was created

  // True while a run continues from its own checkpoint (initial conditions of
  // effects, such as a starting velocity gradient, are then not re-applied).
  bool resumed = false;

  // Rigid clumps (allocated only by the `clumps` effect or a state that holds clumps):
  // clump_of[k] is the clump of particle k, -1 for a single sphere; body_offset[k] is
  // x_k minus its clump's centre (zero for singles), set when members are placed.
  Clumps clumps;
  std::vector<std::int32_t> clump_of;
  Vec3Array body_offset;
  bool has_clumps() const { return !clump_of.empty(); }
  // What carried_branch (core/clump_store.hpp) needs: clump_of and the members' arms, both
  // null unless clumps exist and their members have been placed (the clumps effect's
  // setup), so no caller reads arms that are not there.
  struct Carriers {
    const std::int32_t* clump_of = nullptr;
    const Vec3* arm = nullptr;
  };
  Carriers carriers() const {
    if (!has_clumps() || body_offset.size() != particles.size()) return {};
    return {clump_of.data(), body_offset.data()};
  }

  // Energy bookkeeping, active only when the scene declares the energy_ledger effect.
  EnergyLedger ledger;

  // The deepest overlap per block the kernel formed, for the guards' overlap check.
  KernelOverlap kernel_overlap;
};

// The branch x_j + H n - x_i of slot q at the current positions, as the contact kernel
// forms it (the kernel writes it out inline, in its hot loop).
inline Vec3 branch_of_slot(const World& w, std::size_t q) {
  const Pairs& c = w.pairs;
  return w.particles.x[c.j[q]] + w.cell.H * c.shift[q].cast<double>() - w.particles.x[c.i[q]];
}

// Fills mass from radius and material density, and inverse inertial mass with the
// mass-scaling factor; rotational inertia too when rotation is allocated.
void assign_masses(World& w);

// Rebuilds the Verlet list (pairs inside one clump excluded) and re-anchors clumps to
// the wrapped member positions.
void rebuild_neighbors(World& w);

}  // namespace hydem
