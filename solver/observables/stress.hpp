// Love–Weber stress of the periodic cell, soil-mechanics sign (compression positive):
//   sigma = (1/V) sum_contacts f_j (x) d,   f_j = force on j, d = x_j + H n - x_i,
// with d measured between body centres for clump members (d + e_j - e_i, e = member
// offset from its clump's centre): a clump's internal forces are not contacts.
// Also the cell's axial stiffness estimate used by the stress servo:
//   K_k = (1/V) sum k_n d_k^4 / |d|^2   (d sigma_kk / d eps_kk under affine strain).
#pragma once
#include "core/types.hpp"

namespace hydem {

struct World;

struct StressState {
  Mat3 sigma = Mat3::Zero();     // [Pa], soil sign
  Vec3 stiffness = Vec3::Zero(); // [Pa]
};

StressState love_weber_stress(const World& w);

}  // namespace hydem
