// Closed-form geometry of hydrate seeding (SPEC "Hydrate seeding", corrected Eqs. 1-4).
// For sand grains (c1, R1), (c2, R2) and hydrate radius Rh, the centres of hydrates
// touching both grains lie on a ring:
//   Delta = c2 - c1, N = |Delta|, e = Delta/N, dR = R1 - R2, Gamma = R1 + R2 + 2 Rh
//   centre m = (c1 + c2)/2 + (Gamma dR / (2 N^2)) Delta
//   radius rho = D / (2N),  D^2 = (N^2 - dR^2)(Gamma^2 - N^2)
// and the critical friction (two-force member) is
//   tan(alpha) = sqrt((Gamma^2 - N^2) / (N^2 - dR^2)),
// shared by every hydrate of the ring. Neighbours on a ring just touch at
//   dtheta = 2 asin(Rh / rho).
// A ring with rho <= Rh (a gap of nearly one hydrate diameter) holds exactly one
// hydrate: two on it would overlap. That "pin" sits almost on the axis and has the
// smallest tan(alpha) of all, so it is kept (paper: every pair with N < Gamma).
#pragma once
#include <cmath>
#include <numbers>

#include "core/types.hpp"

namespace hydem::hydrate_ring {

struct Ring {
  bool exists = false;  // N < Gamma and N > |dR|
  bool single = false;  // rho <= Rh: room for one hydrate only (dtheta undefined, 0)
  Vec3 centre = Vec3::Zero();
  Vec3 axis = Vec3::UnitZ();  // e
  Vec3 u = Vec3::UnitX(), w = Vec3::UnitY();  // orthonormal basis of the ring plane
  double radius = 0;     // rho
  double tan_alpha = 0;  // critical friction delta_crit
  double dtheta = 0;     // angular spacing of touching neighbours (0 on a single ring)
  int slots = 0;         // hydrates a free ring holds: floor(2 pi / dtheta), or 1
};

// A fixed orthonormal basis perpendicular to e: u from the coordinate axis least
// aligned with e (deterministic, no random rotation).
inline void plane_basis(const Vec3& e, Vec3& u, Vec3& w) {
  int k = 0;
  for (int a = 1; a < 3; ++a)
    if (std::abs(e[a]) < std::abs(e[k])) k = a;
  u = e.cross(Vec3::Unit(k)).normalized();
  w = e.cross(u);
}

inline Ring ring(const Vec3& c1, double R1, const Vec3& c2, double R2, double Rh) {
  Ring r;
  const Vec3 delta = c2 - c1;
  const double N2 = delta.squaredNorm();
  const double N = std::sqrt(N2);
  const double dR = R1 - R2;
  const double G = R1 + R2 + 2 * Rh;
  if (!(N < G) || !(N > std::abs(dR))) return r;
  const double D2 = (N2 - dR * dR) * (G * G - N2);
  r.radius = std::sqrt(D2) / (2 * N);
  r.axis = delta / N;
  r.centre = 0.5 * (c1 + c2) + (G * dR / (2 * N2)) * delta;
  r.tan_alpha = std::sqrt((G * G - N2) / (N2 - dR * dR));
  plane_basis(r.axis, r.u, r.w);
  r.exists = true;
  if (r.radius > Rh) {
    r.dtheta = 2 * std::asin(Rh / r.radius);
    // The 1e-9 keeps a ring of exactly n touching hydrates at n despite round-off.
    r.slots = static_cast<int>(std::floor(2 * std::numbers::pi / r.dtheta + 1e-9));
  } else {
    r.single = true;
    r.slots = 1;
  }
  return r;
}

inline Vec3 point(const Ring& r, double theta) {
  return r.centre + r.radius * (std::cos(theta) * r.u + std::sin(theta) * r.w);
}

// Angle on the ring closest to point p.
inline double nearest_angle(const Ring& r, const Vec3& p) {
  const Vec3 d = p - r.centre;
  return std::atan2(d.dot(r.w), d.dot(r.u));
}

// The vector definition of the critical angle: angle between the hydrate-grain contact
// normal at grain 1 and the line through the hydrate's two contact points.
inline double tan_alpha_vector(const Vec3& h, const Vec3& c1, const Vec3& c2, double Rh) {
  const Vec3 n1 = (c1 - h).normalized(), n2 = (c2 - h).normalized();
  const Vec3 line = ((h + Rh * n2) - (h + Rh * n1)).normalized();
  return n1.cross(line).norm() / std::abs(n1.dot(line));
}

}  // namespace hydem::hydrate_ring
