// Which angles of a hydrate ring are free, in closed form (SPEC "Hydrate seeding", theta0).
// An obstacle sphere (centre c, radius r) overlaps a hydrate of radius Rh at h(theta)
// when |h(theta) - c| < r + Rh =: L. With d = c - m split into its part along the axis
// (d_par) and its in-plane polar form (s, phi),
//   |h(theta) - c|^2 = d_par^2 + s^2 + rho^2 - 2 rho s cos(theta - phi),
// so the obstacle blocks the open arc |theta - phi| < acos(C),
//   C = (d_par^2 + s^2 + rho^2 - L^2) / (2 rho s),
// nothing when C >= 1 and the whole ring when C < -1. At an arc's end the hydrate touches
// the obstacle. The nearest free angle to a target is the target itself or an end of
// the union of the arcs that cover it.
#pragma once
#include <cmath>
#include <numbers>
#include <vector>

#include "protocols/hydrate_ring.hpp"

namespace hydem::ring_arcs {

struct Arc {
  double mid = 0;   // phi
  double half = 0;  // blocked for |theta - mid| < half (mod 2 pi); half >= pi blocks all
};

// Angle wrapped into (-pi, pi].
inline double wrap(double a) {
  constexpr double two_pi = 2 * std::numbers::pi;
  a = std::remainder(a, two_pi);
  return a <= -std::numbers::pi ? a + two_pi : a;
}

// The arc of ring r that an obstacle (centre c, reach L = r_obstacle + Rh) blocks;
// false when it blocks nothing.
inline bool blocked_arc(const hydrate_ring::Ring& r, const Vec3& c, double reach, Arc& arc) {
  const Vec3 d = c - r.centre;
  const double a = d.dot(r.u), b = d.dot(r.w), d_par = d.dot(r.axis);
  const double s = std::hypot(a, b);
  const double off_ring2 = d_par * d_par + s * s + r.radius * r.radius - reach * reach;
  const double denom = 2 * r.radius * s;
  // An obstacle on the axis (or a ring shrunk to a point) is at one distance from
  // every ring point: all or nothing.
  if (!(denom > 1e-300 * (1 + std::abs(off_ring2)))) {
    if (!(off_ring2 < 0)) return false;
    arc = {0, std::numbers::pi};
    return true;
  }
  const double C = off_ring2 / denom;
  if (C >= 1) return false;
  arc.mid = std::atan2(b, a);
  arc.half = C <= -1 ? std::numbers::pi : std::acos(C);
  return true;
}

// Angles this close inside an arc's end count as the end: a hydrate placed exactly at
// an end touches the obstacle and is admissible.
inline constexpr double end_tolerance = 1e-12;

inline bool blocked(const std::vector<Arc>& arcs, double theta) {
  for (const Arc& a : arcs)
    if (a.half >= std::numbers::pi || std::abs(wrap(theta - a.mid)) < a.half - end_tolerance) return true;
  return false;
}

// The free angle nearest `target` (angular distance), or false when every angle is
// blocked. Tie rule: when both ends of the covering union are equally near (within
// end_tolerance), the end in the +theta direction (counter-clockwise about the ring
// axis) is taken.
inline bool nearest_free(const std::vector<Arc>& arcs, double target, double& theta) {
  for (const Arc& a : arcs)
    if (a.half >= std::numbers::pi) return false;
  if (!blocked(arcs, target)) {
    theta = target;
    return true;
  }
  // Grow [lo, hi] (unwrapped around target) over every arc that covers an end; each
  // pass moves an end by more than end_tolerance, so this ends after <= arcs passes.
  double lo = target, hi = target;
  for (bool grew = true; grew && hi - lo < 2 * std::numbers::pi;) {
    grew = false;
    for (const Arc& a : arcs) {
      const double to_hi = wrap(hi - a.mid), to_lo = wrap(lo - a.mid);
      if (std::abs(to_hi) < a.half - end_tolerance) {
        hi += a.half - to_hi;
        grew = true;
      }
      if (std::abs(to_lo) < a.half - end_tolerance) {
        lo -= a.half + to_lo;
        grew = true;
      }
    }
  }
  if (hi - lo >= 2 * std::numbers::pi) return false;
  theta = (hi - target <= target - lo + end_tolerance) ? hi : lo;
  return true;
}

}  // namespace hydem::ring_arcs
