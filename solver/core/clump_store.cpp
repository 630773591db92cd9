#include "core/clump_store.hpp"

#include <Eigen/Eigenvalues>
#include <cmath>

#include "core/particles.hpp"
#include "core/periodic_cell.hpp"

namespace hydem {

void sphere_group_mass_properties(const std::vector<Vec3>& x, const std::vector<double>& r,
                                  const std::vector<double>& m, Vec3& com, Mat3& inertia, double& mass) {
  mass = 0;
  com.setZero();
  for (std::size_t k = 0; k < x.size(); ++k) {
    mass += m[k];
    com += m[k] * x[k];
  }
  com /= mass;
  inertia.setZero();
  for (std::size_t k = 0; k < x.size(); ++k) {
    const Vec3 d = x[k] - com;
    inertia += (0.4 * m[k] * r[k] * r[k]) * Mat3::Identity() + m[k] * (d.squaredNorm() * Mat3::Identity() - d * d.transpose());
  }
}

void Clumps::add(const std::vector<Index>& ids, std::vector<std::int32_t>& clump_of) {
  if (start.empty()) start.push_back(0);
  const std::size_t c = X.size();
  X.push_back(Vec3::Zero());
  V.push_back(Vec3::Zero());
  L.push_back(Vec3::Zero());
  q.push_back(Eigen::Quaterniond::Identity());
  inertia.push_back(Vec3::Zero());
  mass.push_back(0.0);
  F.push_back(Vec3::Zero());
  T.push_back(Vec3::Zero());
  for (Index id : ids) {
    member.push_back(id);
    offset.push_back(Vec3::Zero());
    image.push_back(Vec3i::Zero());
    clump_of[id] = static_cast<std::int32_t>(c);
  }
  start.push_back(static_cast<Index>(member.size()));
}

void Clumps::finalize(const Particles& p) {
  for (std::size_t c = 0; c < size(); ++c) {
    if (mass[c] > 0) continue;
    std::vector<Vec3> x;
    std::vector<double> r, m;
    for (Index e = start[c]; e < start[c + 1]; ++e) {
      x.push_back(p.x[member[e]]);
      r.push_back(p.radius[member[e]]);
      m.push_back(p.mass[member[e]]);
    }
    Vec3 com;
    Mat3 I;
    double total;
    sphere_group_mass_properties(x, r, m, com, I, total);
    Eigen::SelfAdjointEigenSolver<Mat3> eig(I);
    Mat3 axes = eig.eigenvectors();
    if (axes.determinant() < 0) axes.col(2) = -axes.col(2);  // right-handed body frame
    X[c] = com;
    q[c] = Eigen::Quaterniond(axes).normalized();
    inertia[c] = eig.eigenvalues();
    mass[c] = total;
    const Mat3 R = q[c].toRotationMatrix();
    for (Index e = start[c]; e < start[c + 1]; ++e) offset[e] = R.transpose() * (p.x[member[e]] - com);
  }
}

Vec3 Clumps::omega(std::size_t c, const Vec3& inv_inertia_body) const {
  const Mat3 R = q[c].toRotationMatrix();
  return R * inv_inertia_body.cwiseProduct(R.transpose() * L[c]);
}

void Clumps::rewrap(const Particles& p, const PeriodicCell& cell) {
  const Mat3 H = cell.H, Hinv = cell.inverse();
  for (std::size_t c = 0; c < size(); ++c) {
    Vec3 s = Hinv * X[c];
    for (int a = 0; a < 3; ++a) s[a] -= std::floor(s[a]);
    X[c] = H * s;
    const Mat3 R = q[c].toRotationMatrix();
    for (Index e = start[c]; e < start[c + 1]; ++e) {
      const Vec3 rel = Hinv * (p.x[member[e]] - X[c] - R * offset[e]);
      image[e] = Vec3i(static_cast<int>(std::lround(rel[0])), static_cast<int>(std::lround(rel[1])),
                       static_cast<int>(std::lround(rel[2])));
    }
  }
}

}  // namespace hydem
