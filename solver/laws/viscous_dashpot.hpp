// The viscous contact dashpot (effect contact_damping) as pure functions: a normal and a
// tangential dashpot in parallel with the Hertz and Mindlin springs, each at a fraction
// zeta of the critical damping of the pair's own oscillation,
//   c = 2 zeta sqrt(m* k),   m* = m_i m_j / (m_i + m_j),
// with k the contact's tangent stiffness this step (Hertz k_n = 2 E* a, Mindlin
// k_t = 8 G* a), so that zeta is the damping ratio of a small oscillation about any
// overlap (as LIGGGHTS' hertz model and YADE's ViscElPhys tie the dashpot to k and m*).
// The force on i is +c v, v the velocity of j relative to i at the contact point:
//  * normal: c_n v_n, but never so large that the total normal force pulls (the model
//    is cohesionless): c_n v_n <= F_n;
//  * tangential: c_t v_t while the spring sticks, scaled down so that spring plus
//    dashpot stay within the Coulomb cap mu F_n; none while the contact slides (the
//    cap then sets the whole tangential force).
#pragma once
#include <algorithm>
#include <cmath>

#include "core/types.hpp"

namespace hydem::viscous_dashpot {

// Dashpot coefficient [N s/m] at damping ratio zeta for effective mass m_star and stiffness k.
inline double coefficient(double zeta, double m_star, double k) { return 2.0 * zeta * std::sqrt(m_star * k); }

// The normal dashpot force on i along n [N] for normal relative speed vn (> 0: opening),
// limited so that the elastic F_n plus it never attracts.
inline double normal_force(double c_n, double vn, double fn) { return std::min(c_n * vn, fn); }

// The share s in [0, 1] of the tangential dashpot force fd that keeps |ft + s fd| <= cap,
// ft the spring's force (|ft| <= cap: it sticks).
inline double tangential_share(const Vec3& ft, const Vec3& fd, double cap) {
  const double a = fd.squaredNorm();
  if (!(a > 0) || (ft + fd).squaredNorm() <= cap * cap) return 1.0;
  const double b = ft.dot(fd), c = ft.squaredNorm() - cap * cap;  // c <= 0
  return std::clamp((-b + std::sqrt(std::max(0.0, b * b - a * c))) / a, 0.0, 1.0);
}

// Leapfrog with the dashpot on the half-step velocity is stable for dt omega <
// 2 (sqrt(1 + zeta^2) - zeta): the step a time-step rule gives shrinks by this factor.
inline double stable_step_factor(double zeta) { return std::sqrt(1.0 + zeta * zeta) - zeta; }

}  // namespace hydem::viscous_dashpot
