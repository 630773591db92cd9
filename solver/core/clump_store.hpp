// Rigid multi-sphere bodies ("clumps", paper 3.3.4: two coupled sand spheres). Members
// stay ordinary particles for contact detection and forces; each step their forces are
// gathered onto the clump (ascending member order), the clump moves as a rigid body, and
// the members' positions, velocities and spins are set from it. Allocated only when a
// scene declares the `clumps` effect.
//
// Mass and inertia: sum over members of m and of (2/5 m r^2 I + m(|d|^2 I - d d^T)) about
// the centre of mass, i.e. overlaps between members are counted twice. The study's
// clumps are pairs of touching spheres, for which this is exact.
#pragma once
#include <Eigen/Geometry>
#include <cstdint>
#include <vector>

#include "core/types.hpp"

namespace hydem {

struct Particles;
struct PeriodicCell;

struct Clumps {
  // Per clump.
  Vec3Array X;    // centre of mass [m]
  Vec3Array V;    // fluctuating velocity of the centre [m/s]
  Vec3Array L;    // angular momentum about the centre, space frame [kg m^2/s]
  std::vector<Eigen::Quaterniond> q;  // body -> space rotation (body axes = principal axes)
  Vec3Array inertia;                  // principal moments, body frame (physical) [kg m^2]
  std::vector<double> mass;           // [kg]
  Vec3Array F, T;                     // gathered force and torque of the step (damped)
  // Inertial (mass scaling applied) inverse mass and body-frame inverse moments, set by
  // the clumps effect at setup.
  std::vector<double> inv_mass;
  Vec3Array inv_inertia;

  // Members: CSR over clumps; for member entry e, the particle id, its body-frame offset
  // and the lattice image that keeps x = X + R offset + H image consistent with the
  // wrapped particle position.
  std::vector<Index> start;  // size() + 1 entries once a clump exists
  std::vector<Index> member;
  Vec3Array offset;
  std::vector<Vec3i> image;

  std::size_t size() const { return X.size(); }
  bool empty() const { return X.empty(); }

  // Declares a clump of existing particles (ids ascending, positioned as they touch,
  // not split across a periodic face); `clump_of` (per particle) is updated. Its mass
  // properties are set by `finalize` once particle masses are known (mass 0 until then).
  void add(const std::vector<Index>& ids, std::vector<std::int32_t>& clump_of);
  // Centre, principal frame, body-frame offsets of every clump not finalized yet.
  void finalize(const Particles& p);

  // Angular velocity from L with inertial (scaled) moments.
  Vec3 omega(std::size_t c, const Vec3& inv_inertia_body) const;

  // After particle positions were wrapped: wrap centres and recompute member images.
  void rewrap(const Particles& p, const PeriodicCell& cell);
};

// The branch d = x_j + H n - x_i between the points the cell's affine motion carries: a
// clump member is carried by its clump's centre, its arm (space frame, `arm[k]`) being
// rigid. Affine velocities (L d) and the boundary work of the energy ledger use it, so a
// member's arm gets no tangential slip or work from the cell's deformation. `clump_of`
// null: no clumps, d itself (World::carriers() gives both pointers).
inline Vec3 carried_branch(const Vec3& d, Index i, Index j, const std::int32_t* clump_of, const Vec3* arm) {
  if (!clump_of) return d;
  Vec3 c = d;
  if (clump_of[i] >= 0) c += arm[i];
  if (clump_of[j] >= 0) c -= arm[j];
  return c;
}

// Closed-form mass properties of spheres about their centre of mass (space frame).
void sphere_group_mass_properties(const std::vector<Vec3>& x, const std::vector<double>& r,
                                  const std::vector<double>& m, Vec3& com, Mat3& inertia, double& mass);

}  // namespace hydem
