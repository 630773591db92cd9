#include "core/periodic_cell.hpp"

#include <Eigen/LU>
#include <cmath>

namespace hydem {

Vec3 PeriodicCell::widths() const {
  const Mat3 inv = inverse();
  return Vec3(1.0 / inv.row(0).norm(), 1.0 / inv.row(1).norm(), 1.0 / inv.row(2).norm());
}

Mat3 PeriodicCell::step_gradient(const Mat3& L, double dt) {
  // |L dt| is ~1e-8 in practice; a Taylor series to 6th order is exact to round-off
  // far beyond that. Diagonal L (the study's case) is done exactly per entry.
  const Mat3 A = L * dt;
  if (is_diagonal(A)) {
    Mat3 F = Mat3::Zero();
    for (int k = 0; k < 3; ++k) F(k, k) = std::exp(A(k, k));
    return F;
  }
  // Scaling and squaring keeps the series well inside its fast-converging range.
  int squarings = 0;
  double norm = A.cwiseAbs().rowwise().sum().maxCoeff();
  while (norm > 0.1) {
    norm *= 0.5;
    ++squarings;
  }
  const Mat3 As = A / std::ldexp(1.0, squarings);
  Mat3 term = Mat3::Identity();
  Mat3 F = Mat3::Identity();
  for (int k = 1; k <= 10; ++k) {
    term = term * As / static_cast<double>(k);
    F += term;
  }
  for (int s = 0; s < squarings; ++s) F = F * F;
  return F;
}

Mat3 PeriodicCell::advance(double dt) {
  const Mat3 F = step_gradient(L, dt);
  H = F * H;
  return F;
}

// "0.0 -" turns -0 into +0 for an undeformed cell.
double PeriodicCell::axial_strain() const { return 0.0 - std::log(H(2, 2) / H0(2, 2)); }

double PeriodicCell::volumetric_strain() const {
  return 0.0 - std::log(H.determinant() / H0.determinant());
}

Vec3 PeriodicCell::axis_strains() const {
  return Vec3(0.0 - std::log(H(0, 0) / H0(0, 0)), 0.0 - std::log(H(1, 1) / H0(1, 1)),
              0.0 - std::log(H(2, 2) / H0(2, 2)));
}

}  // namespace hydem
