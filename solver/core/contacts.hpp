// Pair store (structure of arrays). Every Verlet-list pair (i < j, image shift n so that
// j's image sits at x_j + H n) has a slot; a slot is a *contact* while the spheres
// overlap. Slots are sorted by (i, j). Each slot is written only by the force kernel
// for that pair; particles gather their slots through the incidence list (CSR) in
// ascending slot order, which makes force sums independent of thread count.
#pragma once
#include <cstdint>

#include "core/types.hpp"

namespace hydem {

struct Pairs {
  // Identity, set at neighbor rebuild.
  std::vector<Index> i, j;
  std::vector<Vec3i> shift;

  // History that must survive rebuilds and restarts.
  Vec3Array ft;      // tangential force acting on i [N]
  Vec3Array normal;  // contact normal (i -> j) at the last step; zero when not touching

  // Per-step results, written by the force kernel.
  Vec3Array force;             // total force on i (on j: the negative) [N]
  Vec3Array branch;            // x_j + H n - x_i [m]; current only where fn > 0
  std::vector<double> fn;      // normal force magnitude [N], 0 when not touching
  std::vector<double> kn;      // normal tangent stiffness dF_n/du_n [N/m]
  std::vector<std::uint8_t> sliding;  // 1 when |F_t| was capped at mu F_n
  Vec3Array torque_i, torque_j;       // allocated only when rotation is declared

  // Incidence list: for particle p, slots incident[offset[p] .. offset[p+1]); the top
  // bit of an entry marks that p is the pair's j.
  std::vector<Index> offset;
  std::vector<Index> incident;
  static constexpr Index j_side = Index(1) << 31;

  std::size_t size() const { return i.size(); }
};

}  // namespace hydem
