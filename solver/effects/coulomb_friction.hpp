// The tangential part of the contact law (effect coulomb_friction) as pure functions: the
// stored spring carried to this step's contact plane, its elastic increment, the Coulomb
// cap mu F_n, and the torques the force exerts about the two centres.
#pragma once
#include <cmath>

#include "core/types.hpp"

namespace hydem::coulomb_friction {

// Rotates v by the smallest rotation taking unit vector a onto unit vector b
// (Rodrigues with c = a x b: R = I + [c]x + [c]x^2 / (1 + a.b)).
inline Vec3 rotate_between(const Vec3& v, const Vec3& a, const Vec3& b) {
  const Vec3 c = a.cross(b);
  const double cosang = a.dot(b);
  if (cosang <= -1.0 + 1e-12) return v;  // degenerate flip: keep, projection follows
  const Vec3 cv = c.cross(v);
  return v + cv + c.cross(cv) / (1.0 + cosang);
}

// spring_frame: rotate. The spring turns rigidly with the contact plane (n_old -> n) and,
// when the spheres spin, with the plane's twist about n by the angle s = dt/2 (w_i + w_j).n
// (exact rotation by asin s); then what is left along n is dropped.
inline Vec3 carry_rotated(const Vec3& ft, const Vec3& n_old, const Vec3& n, bool twist, double s) {
  Vec3 f = rotate_between(ft, n_old, n);
  if (twist) {
    const Vec3 cv = s * n.cross(f);
    f = f + cv + s * n.cross(cv) / (1.0 + std::sqrt(std::max(0.0, 1.0 - s * s)));
  }
  return f - f.dot(n) * n;
}

// spring_frame: project. The part along the new normal is dropped and the length kept.
inline Vec3 carry_projected(const Vec3& ft, const Vec3& n) {
  const double before2 = ft.squaredNorm();
  Vec3 f = ft - ft.dot(n) * n;
  const double after2 = f.squaredNorm();
  if (after2 > 0) f *= std::sqrt(before2 / after2);
  return f;
}

// The spring after this step's tangential motion vt over dt, capped at mu F_n.
struct Spring {
  Vec3 ft;            // tangential force on i [N]
  bool sliding;       // the cap acted
  double loss;        // work lost to sliding this step [J] (0 when not sliding)
};

inline Spring increment_and_cap(const Vec3& ft_carried, const Vec3& vt, double kt, double dt, double cap) {
  Spring s{ft_carried + (kt * dt) * vt, false, 0.0};
  const double ft2 = s.ft.squaredNorm();
  if (ft2 > cap * cap) {
    const double magnitude = std::sqrt(ft2);
    s.loss = (magnitude - cap) * cap / kt;
    s.ft *= ft2 > 0 ? cap / magnitude : 0.0;
    s.sliding = true;
  }
  return s;
}

// Torques of the tangential force about the two centres (levers l_i, l_j to the contact
// point along n): l n x F_t for each.
struct Torques {
  Vec3 on_i, on_j;
};

inline Torques torques(const Vec3& n, const Vec3& ft, double li, double lj) {
  const Vec3 nxft = n.cross(ft);
  return {li * nxft, lj * nxft};
}

}  // namespace hydem::coulomb_friction
