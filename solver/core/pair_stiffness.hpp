// What a pair adds to its two spheres' stiffness, for the stiffness-based time step
// (stepping/stiffness_time_step.hpp): the contact law's springs, and those of any pair
// loop that holds the spheres beyond it (rolling springs, bonds), which says so by being a
// PairStiffnessSource.
#pragma once
#include <cstddef>

namespace hydem {

struct World;

// k_n, and k_t l^2 (+ rotational springs) for each side; with dashpots their coefficients
// c_n and c_t l^2 likewise (l: contact point to the sphere's centre).
struct PairStiffness {
  double kn = 0, kt_li2 = 0, kt_lj2 = 0;
  double cn = 0, ct_li2 = 0, ct_lj2 = 0;
};

class PairStiffnessSource {
 public:
  virtual ~PairStiffnessSource() = default;
  // Adds slot q's springs at the current positions (overlap u of its spheres, <= 0 when
  // apart) to k.
  virtual void add_pair_stiffness(const World& w, std::size_t q, double overlap, PairStiffness& k) const = 0;
};

}  // namespace hydem
