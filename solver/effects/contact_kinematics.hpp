// The motion at a pair's contact point, for the pair loops after the contact kernel
// (contact dashpots, bonds); the kernel forms the same inside its batch.
#pragma once
#include "core/clump_store.hpp"
#include "core/world.hpp"

namespace hydem {

// The velocity of j relative to i at the contact point of a pair with branch d (unit n,
// levers li, lj from the centres), the affine part of the image pair included (of the
// clump centres for clump members); spin: the spheres' spins' part too.
inline Vec3 contact_point_velocity(const World& w, const World::Carriers& carriers, Index i, Index j, const Vec3& d,
                                   const Vec3& n, double li, double lj, bool spin) {
  const Particles& p = w.particles;
  Vec3 v = p.v[j] - p.v[i] + w.cell.L * carried_branch(d, i, j, carriers.clump_of, carriers.arm);
  if (spin) v -= (li * p.omega[i] + lj * p.omega[j]).cross(n);
  return v;
}

}  // namespace hydem
