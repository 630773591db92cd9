// Everything a stage may touch: particles, materials, the cell, the pair store, the
// neighbor list and the clock. Stages hold their own parameters; the world holds state.
#pragma once
#include <cstdint>
#include <string>

#include "core/contacts.hpp"
#include "core/materials.hpp"
#include "core/neighbor_list.hpp"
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

  // Set from the declared effects at pipeline assembly; the contact kernel is
  // specialised on these at compile time.
  bool friction = false;
  bool rotation = false;

  // True while a run continues from its own checkpoint (initial conditions of
  // effects, such as a starting velocity gradient, are then not re-applied).
  bool resumed = false;

  // Per-material inertial mass factor (mass scaling effect; 1 = none).
  std::vector<double> mass_scale;
};

// Fills mass from radius and material density, and inverse inertial mass with the
// mass-scaling factor; rotational inertia too when rotation is allocated.
void assign_masses(World& w);

// Sums the pair results into particle forces (and torques), each particle adding its
// incident slots in ascending order: thread-count independent by construction.
void gather_pair_forces(World& w);

}  // namespace hydem
