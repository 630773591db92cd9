// The Hertz–Mindlin (no-slip) contact law as pure functions (SPEC "Contact law"); the
// contact kernel, the energy ledger and the stiffness time step call these and write no
// formula of their own.
//   R* = Ri Rj / (Ri + Rj)
//   1/E* = (1 - nu_i^2)/E_i + (1 - nu_j^2)/E_j
//   1/G* = (2 - nu_i)/G_i + (2 - nu_j)/G_j            (Mindlin's form, as in PFC/LIGGGHTS)
//   a = sqrt(R* u),  F_n = 4/3 E* a u,  k_n = dF_n/du = 2 E* a,  k_t = 8 G* a
#pragma once
#include <algorithm>
#include <cmath>

#include "core/materials.hpp"
#include "core/sphere_geometry.hpp"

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

using hydem::overlap;  // core/sphere_geometry.hpp

// Hertz contact radius a = sqrt(R* u) at overlap u > 0.
inline double contact_radius(double r_star, double overlap) { return std::sqrt(r_star * overlap); }

// Distance from a sphere's centre to the contact point at an overlap (half the overlap
// taken from each sphere): the lever of the contact's torque.
inline double lever(double radius, double overlap) { return radius - 0.5 * overlap; }

// The normal contact at overlap u > 0: contact radius, force and tangent stiffness.
struct Normal {
  double a = 0;   // contact radius sqrt(R* u) [m]
  double fn = 0;  // [N]
  double kn = 0;  // dF_n/du [N/m]
};

inline Normal normal(const PairConstants& c, double r_star, double overlap) {
  const double a = contact_radius(r_star, overlap);
  return {a, 4.0 / 3.0 * c.e_star * a * overlap, 2.0 * c.e_star * a};
}

// Mindlin's no-slip tangential stiffness at contact radius a [N/m].
inline double tangential_stiffness(const PairConstants& c, double a) { return 8.0 * c.g_star * a; }

// Elastic energy of the Hertz spring at overlap u: the integral of F_n du, 2/5 F_n u [J].
inline double normal_energy(double fn, double overlap) { return 0.4 * fn * overlap; }

// Elastic energy of a tangential spring holding F_t: |F_t|^2 / (2 k_t) [J].
inline double tangential_energy(double ft2, double kt) { return 0.5 * ft2 / kt; }

// The same from the normal stiffness at the same overlap (k_t = 4 G*/E* k_n), for a
// contact whose contact radius is no longer at hand (the step it opens).
inline double tangential_energy_from_kn(const PairConstants& c, double ft2, double kn) {
  return 0.5 * ft2 * c.e_star / (4.0 * c.g_star * kn);
}

}  // namespace hydem::hertz_mindlin
