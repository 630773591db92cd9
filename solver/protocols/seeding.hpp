// The seeding protocol (SPEC "Hydrate seeding", paper 2.1): on a stressed, frozen sand
// skeleton, every sand pair with centre distance N < Gamma (minimum image) gets a ring
// of hydrates touching both grains. The first, at theta0, is "as close as possible to
// an additional soil grain": the ring point nearest the closest third grain, or, where
// a hydrate there would overlap anything, the nearest free angle, where it touches the
// obstacle. The others are "in contact with previous hydrate particles": a chain at
// theta0 +- m dtheta, each direction going on until its next slot is blocked or the
// ring is full (a ring blocked on one side fills around the other). A ring with
// rho <= R_hyd holds one hydrate. Nothing overlaps any sand grain or hydrate placed
// before (periodic images included). Pairs are processed in ascending (i, j) order of
// sand indices; within a ring, m = 0, +1, -1, +2, -2, ... Sand positions and contact
// history are not touched; hydrates touch their parents with zero overlap. The placed
// hydrates are then merged into the particle order by Morton code (the sand keeps its
// relative order), so ids follow space as in every sample hydem makes.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "core/world.hpp"
#include "io/state_file.hpp"

namespace hydem {

// How a ring is filled after theta0: the paper's chain (each hydrate touches the one
// before), or every free slot of the lattice theta0 + m dtheta (hydrates after a
// blocked slot touch no earlier one; kept for comparison).
enum class HydrateFilling { chain, lattice };

struct SeedingSettings {
  double k = 0.2;                    // R_hyd = k * radius_unit
  double radius_unit = 1.0e-4;       // 0.1 mm: the paper's mean sand radius
  double overlap_tolerance = 1e-9;   // relative: a touch within this is not an overlap
  bool remove_pore_filling = false;  // delete hydrates with tan(alpha) > delta
  double delta = 0.75;
  HydrateFilling filling = HydrateFilling::chain;
};

struct SeedingStats {
  std::size_t sand = 0;
  std::size_t qualifying_pairs = 0;  // N < Gamma and N > |R1 - R2|: a ring exists
  std::size_t pairs_in_range = 0;    // N < Gamma
  std::size_t single_rings = 0;      // rings with rho <= R_hyd (room for one hydrate)
  std::size_t rings_seeded = 0;      // rings with at least one hydrate
  std::size_t hydrates = 0;
  std::size_t on_single_rings = 0;   // hydrates on rho <= R_hyd rings
  std::size_t touching_third = 0;    // hydrates touching a sand grain besides their parents
  std::size_t removed_pore_filling = 0;
  double saturation = 0;             // S_h = V_hyd / (V_cell - V_sand)
  double hydrate_radius = 0;
  std::vector<double> tan_alpha_quantiles;  // at 0, 0.1, 0.25, 0.5, 0.75, 0.9, 1
};

// Adds hydrates (group `hydrate_group`) to w, merged into its order by Morton code, and
// their records, in placement order, to meta.hydrates.
SeedingStats seed_hydrates(World& w, StateData& meta, int sand_group, int hydrate_group, const SeedingSettings& s);

// Deletes the hydrates with tan(alpha) > delta, keeping ids of everything else in order
// and the contact history of surviving pairs.
std::size_t remove_pore_filling(World& w, StateData& meta, double delta);

double hydrate_saturation(const World& w, int hydrate_group);

// The delta giving participation P in [0, 1]: the smallest tan(alpha) of the hydrates
// with P(delta) >= P (the empirical quantile); `sorted` holds their tan(alpha) ascending.
double delta_for_participation(const std::vector<double>& sorted, double P);

}  // namespace hydem
