// The periodic cell: matrix H (columns = edge vectors), velocity gradient L with
// dH/dt = L H. Space deforms homogeneously: a point x moves with L x on top of the
// fluctuating motion; an image of a particle sits at x + H n for integer n.
#pragma once
#include "core/types.hpp"

namespace hydem {

// True when every off-diagonal entry is exactly zero (the study's cells and gradients).
// Then A * v for finite v has the bits of A.diagonal().cwiseProduct(v): the skipped terms
// are exact zeros, and adding a zero to a product changes it at most in the sign of a
// zero result, which from +0-started positions never arises.
inline bool is_diagonal(const Mat3& A) {
  return A(0, 1) == 0 && A(0, 2) == 0 && A(1, 0) == 0 && A(1, 2) == 0 && A(2, 0) == 0 && A(2, 1) == 0;
}

// Runs body(times) with times(v) == A * v, computed as A.diagonal().cwiseProduct(v) when A
// is diagonal (the same bits, above; a third of the multiplications): the loops over
// particles that apply a cell matrix take the short form without a branch per particle.
template <class Body>
auto with_product(const Mat3& A, Body&& body) {
  if (is_diagonal(A)) {
    const Vec3 d = A.diagonal();
    return body([d](const Vec3& v) -> Vec3 { return d.cwiseProduct(v); });
  }
  return body([A](const Vec3& v) -> Vec3 { return A * v; });
}

struct PeriodicCell {
  Mat3 H = Mat3::Identity();
  Mat3 H0 = Mat3::Identity();  // reference cell for strains (start of the protocol)
  Mat3 L = Mat3::Zero();

  double volume() const { return H.determinant(); }
  Mat3 inverse() const { return H.inverse(); }

  // Perpendicular distance between opposite faces along each fractional axis:
  // w_k = 1 / |row k of H^-1|.
  Vec3 widths() const;

  // Deformation gradient over one step, F = exp(L dt) (exact for constant L: n steps
  // compose to exp(L n dt)).
  static Mat3 step_gradient(const Mat3& L, double dt);

  // Advances H by one step under the current L; returns the gradient applied.
  Mat3 advance(double dt);

  // Soil-mechanics strains from H relative to H0 (compression positive).
  double axial_strain() const;   // -ln(H_zz/H0_zz)
  double volumetric_strain() const;  // -ln(det H / det H0)
  Vec3 axis_strains() const;     // -ln(H_kk/H0_kk), k = x, y, z
};

}  // namespace hydem
