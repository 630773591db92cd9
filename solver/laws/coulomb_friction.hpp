// The tangential part of the contact law (effect coulomb_friction) as pure functions: the
// stored spring carried to this step's contact plane, its elastic increment, the Coulomb
// cap mu F_n, and the torques the force exerts about the two centres.
// Templates over the vector type V: Eigen's Vec3, or PlainVec3 (core/plain_vec3.hpp) in
// the contact kernel's loop that the compiler vectorises across pairs. Cases are chosen
// by selects, not branches, so that such a loop has no control flow; both sides of a
// select are plain arithmetic, and the one not taken is discarded.
#pragma once
#include <algorithm>
#include <cmath>

#include "core/plain_vec3.hpp"
#include "core/types.hpp"

namespace hydem::coulomb_friction {

inline Vec3 select(bool take_a, const Vec3& a, const Vec3& b) { return take_a ? a : b; }
using hydem::select;  // PlainVec3's, per component

// Rotates v by the smallest rotation taking unit vector a onto unit vector b
// (Rodrigues with c = a x b: R = I + [c]x + [c]x^2 / (1 + a.b)).
template <class V>
inline V rotate_between(const V& v, const V& a, const V& b) {
  const V c = a.cross(b);
  const double cosang = a.dot(b);
  const V cv = c.cross(v);
  const V rotated = v + cv + c.cross(cv) / (1.0 + cosang);
  return select(cosang <= -1.0 + 1e-12, v, rotated);  // degenerate flip: keep, projection follows
}

// spring_frame: rotate. The spring turns rigidly with the contact plane (n_old -> n) and,
// when the spheres spin, with the plane's twist about n by the angle s = dt/2 (w_i + w_j).n
// (exact rotation by asin s); then what is left along n is dropped.
template <class V>
inline V carry_rotated(const V& ft, const V& n_old, const V& n, bool twist, double s) {
  V f = rotate_between(ft, n_old, n);
  if (twist) {
    const V cv = s * n.cross(f);
    f = f + cv + s * n.cross(cv) / (1.0 + std::sqrt(std::max(0.0, 1.0 - s * s)));
  }
  return f - f.dot(n) * n;
}

// spring_frame: project. The part along the new normal is dropped and the length kept.
template <class V>
inline V carry_projected(const V& ft, const V& n) {
  const double before2 = ft.squaredNorm();
  const V f = ft - ft.dot(n) * n;
  const double after2 = f.squaredNorm();
  return select(after2 > 0, V(f * std::sqrt(before2 / after2)), f);
}

// The spring after this step's tangential motion vt over dt, capped at mu F_n.
template <class V>
struct Spring {
  V ft;          // tangential force on i [N]
  bool sliding;  // the cap acted
  double loss;   // work lost to sliding this step [J] (0 when not sliding)
};

template <class V>
inline Spring<V> increment_and_cap(const V& ft_carried, const V& vt, double kt, double dt, double cap) {
  const V trial = ft_carried + (kt * dt) * vt;
  const double ft2 = trial.squaredNorm();
  const bool sliding = ft2 > cap * cap;  // then ft2 > 0
  const double magnitude = std::sqrt(ft2);
  const V capped = trial * (cap / magnitude);
  return {select(sliding, capped, trial), sliding, sliding ? (magnitude - cap) * cap / kt : 0.0};
}

// Torques of the tangential force about the two centres (levers l_i, l_j to the contact
// point along n): l n x F_t for each.
template <class V>
struct Torques {
  V on_i, on_j;
};

template <class V>
inline Torques<V> torques(const V& n, const V& ft, double li, double lj) {
  const V nxft = n.cross(ft);
  return {li * nxft, lj * nxft};
}

}  // namespace hydem::coulomb_friction
