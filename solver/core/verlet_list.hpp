// Verlet neighbor list for a polydisperse periodic packing.
//
// Spheres are split into size classes (radius halves from class to class). Each class
// gets its own bin grid sized for its largest sphere, and every sphere searches every
// class grid over just the bins its cutoff reaches. Small spheres are therefore never
// binned in cells sized for large grains (where a hydrate scene would put ~50 per bin),
// and a large grain looks through many small bins only once per rebuild.
//
// Rebuild criterion (exact bound, includes cell deformation): with s0 the fractional
// position at the last build, each sphere's non-affine displacement is |x - H s0|, and
// the affine change of any pair vector d0 is bounded by |H H0^-1 - I| |d0|. A pair not
// listed cannot touch while 2 max|x - H s0| + (2 r_max + skin) |H H0^-1 - I|_F < skin.
#pragma once
#include "core/contacts.hpp"
#include "core/particles.hpp"
#include "core/periodic_cell.hpp"

namespace hydem {

struct NeighborStats {
  std::size_t builds = 0;
  std::size_t classes = 0;
  std::size_t pairs = 0;
};

class NeighborList {
 public:
  double skin = 0;  // absolute skin [m]

  // True when the list no longer guarantees that every touching pair is listed.
  bool needs_rebuild(const Particles& p, const PeriodicCell& cell) const;

  // Wraps positions into the cell, rebuilds the pairs (sorted by (i, j)), carries the
  // tangential history of surviving pairs over, and rebuilds the incidence list.
  // `with_torques` sizes the per-pair torque arrays.
  // `same_body` (per particle, -1 = single): pairs of one rigid body are not listed.
  void rebuild(Particles& p, const PeriodicCell& cell, Pairs& pairs, bool with_torques,
               const std::vector<std::int32_t>* same_body = nullptr);

  // Reference state of the last build (saved in checkpoints for exact resume).
  Vec3Array s_ref;
  Mat3 H_ref = Mat3::Identity();
  bool built = false;
  NeighborStats stats;

  // Sizes the per-pair arrays (keeping values already there) and rebuilds the
  // incidence list for an already-filled identity (after a rebuild or a load).
  static void finish_pairs(std::size_t n_particles, Pairs& pairs, bool with_torques);
};

}  // namespace hydem
