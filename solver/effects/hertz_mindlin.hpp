// Hertz–Mindlin (no-slip) contact law as pure functions (SPEC "Contact law").
//   R* = Ri Rj / (Ri + Rj)
//   1/E* = (1 - nu_i^2)/E_i + (1 - nu_j^2)/E_j
//   1/G* = (2 - nu_i)/G_i + (2 - nu_j)/G_j            (Mindlin's form, as in PFC/LIGGGHTS)
//   F_n = 4/3 E* sqrt(R*) u^1.5,  k_n = dF_n/du = 2 E* sqrt(R* u),  k_t = 8 G* sqrt(R* u)
#pragma once
#include <algorithm>
#include <cmath>

#include "core/materials.hpp"

namespace hydem::hertz_mindlin {

struct PairConstants {
  double e_star = 0;    // effective Young's modulus [Pa]
  double g_star = 0;    // effective shear modulus [Pa]
  double friction = 0;  // min(mu_i, mu_j)
};

inline PairConstants combine(const Material& a, const Material& b) {
  PairConstants c;
  c.e_star = 1.0 / ((1.0 - a.poisson * a.poisson) / a.young() + (1.0 - b.poisson * b.poisson) / b.young());
  c.g_star = 1.0 / ((2.0 - a.poisson) / a.shear_modulus + (2.0 - b.poisson) / b.shear_modulus);
  c.friction = std::min(a.friction, b.friction);
  return c;
}

inline double effective_radius(double ri, double rj) { return ri * rj / (ri + rj); }

inline double normal_force(double e_star, double r_star, double overlap) {
  return overlap > 0 ? 4.0 / 3.0 * e_star * std::sqrt(r_star * overlap) * overlap : 0.0;
}

inline double normal_stiffness(double e_star, double r_star, double overlap) {
  return overlap > 0 ? 2.0 * e_star * std::sqrt(r_star * overlap) : 0.0;
}

inline double tangential_stiffness(double g_star, double r_star, double overlap) {
  return overlap > 0 ? 8.0 * g_star * std::sqrt(r_star * overlap) : 0.0;
}

}  // namespace hydem::hertz_mindlin
