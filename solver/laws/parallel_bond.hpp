// The linear parallel bond of Potyondy & Cundall (2004, "A bonded-particle model for rock",
// Int. J. Rock Mech. Min. Sci. 41, 1329–1364), as pure functions: a disc of cement of
// radius R = multiplier x min(r_i, r_j) between two spheres, acting beside their contact.
// It carries a force and a moment, built up step by step from the relative motion at the
// contact point with a normal and a shear stiffness per unit area (k_n, k_s [Pa/m]), and
// breaks for good when the largest tensile stress on its rim reaches the tensile strength
// or the largest shear stress the shear strength. Beam theory over the disc gives its
// area A = pi R^2, second moment I = pi R^4 / 4 and polar moment J = pi R^4 / 2:
//   dF_n = -k_n A (v . n) dt            normal force, compression positive
//   dF_s =  k_s A v_s dt                shear force on i (v_s: tangential part of v)
//   dM_t =  k_s J (w . n) dt            twisting moment on i
//   dM_b =  k_n I w_b dt                bending moment on i (w_b: tangential part of w)
//   sigma = -F_n / A + |M_b| R / I,     tau = |F_s| / A + |M_t| R / J
// with v the velocity of j relative to i at the contact point and w = omega_j - omega_i.
// Each step first carries the shear force and the bending moment onto the new contact
// plane, their length kept (the tangential spring's `project` frame).
#pragma once
#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/types.hpp"
#include "laws/coulomb_friction.hpp"

namespace hydem::parallel_bond {

struct Section {
  double radius = 0;   // R [m]
  double area = 0;     // A [m^2]
  double inertia = 0;  // I [m^4]
  double polar = 0;    // J [m^4]
};

inline Section section(double ri, double rj, double multiplier) {
  const double r = multiplier * std::min(ri, rj);
  const double r4 = r * r * r * r;
  return {r, std::numbers::pi * r * r, 0.25 * std::numbers::pi * r4, 0.5 * std::numbers::pi * r4};
}

struct Stiffness {
  double normal = 0;  // k_n [Pa/m]
  double shear = 0;   // k_s [Pa/m]
};

struct Strength {
  double tensile = 0;  // [Pa]
  double shear = 0;    // [Pa]
};

// What the bond carries, as it acts on sphere i.
struct Load {
  double normal = 0;               // F_n [N], compression positive (on i: -F_n n)
  Vec3 shear = Vec3::Zero();       // F_s [N], in the contact plane
  double twist = 0;                // M_t [N m], about n
  Vec3 bending = Vec3::Zero();     // M_b [N m], in the contact plane
};

// Last step's load on this step's normal n.
inline Load carried(const Load& old, const Vec3& n) {
  return {old.normal, coulomb_friction::carry_projected<Vec3>(old.shear, n), old.twist,
          coulomb_friction::carry_projected<Vec3>(old.bending, n)};
}

// The carried load after this step's motion: v of j relative to i at the contact point,
// w = omega_j - omega_i.
inline Load advanced(const Load& l, const Vec3& n, const Vec3& v, const Vec3& w, const Section& s, const Stiffness& k,
                     double dt) {
  const double vn = v.dot(n);
  const double wn = w.dot(n);
  return {l.normal - k.normal * s.area * vn * dt, l.shear + (k.shear * s.area * dt) * (v - vn * n),
          l.twist + k.shear * s.polar * wn * dt, l.bending + (k.normal * s.inertia * dt) * (w - wn * n)};
}

inline double tensile_stress(const Load& l, const Section& s) {
  return -l.normal / s.area + l.bending.norm() * s.radius / s.inertia;
}
inline double shear_stress(const Load& l, const Section& s) {
  return l.shear.norm() / s.area + std::abs(l.twist) * s.radius / s.polar;
}
inline bool breaks(const Load& l, const Section& s, const Strength& strength) {
  return tensile_stress(l, s) >= strength.tensile || shear_stress(l, s) >= strength.shear;
}

inline Vec3 force_on_i(const Load& l, const Vec3& n) { return l.shear - l.normal * n; }
inline Vec3 moment_on_i(const Load& l, const Vec3& n) { return l.bending + l.twist * n; }

// The elastic energy the bond holds [J].
inline double energy(const Load& l, const Section& s, const Stiffness& k) {
  return 0.5 * (l.normal * l.normal / (k.normal * s.area) + l.shear.squaredNorm() / (k.shear * s.area) +
                l.twist * l.twist / (k.shear * s.polar) + l.bending.squaredNorm() / (k.normal * s.inertia));
}

// Its springs, for the stable time step: along n, across it, and against bending and twist.
struct Springs {
  double normal = 0, shear = 0;  // [N/m]
  double bending = 0, twist = 0;  // [N m]
};
inline Springs springs(const Section& s, const Stiffness& k) {
  return {k.normal * s.area, k.shear * s.area, k.normal * s.inertia, k.shear * s.polar};
}

}  // namespace hydem::parallel_bond
