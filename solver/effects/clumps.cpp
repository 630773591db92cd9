#include "effects/clumps.hpp"

#include <cmath>

#include "core/error.hpp"
#include "core/parallel.hpp"
#include "core/world.hpp"

namespace hydem {
namespace {

inline double sign(double x) { return (x > 0) - (x < 0); }

Eigen::Quaterniond rotation_quaternion(const Vec3& omega, double dt) {
  const double angle = omega.norm() * dt;
  if (angle == 0) return Eigen::Quaterniond::Identity();
  return Eigen::Quaterniond(Eigen::AngleAxisd(angle, omega / omega.norm()));
}

}  // namespace

void ClumpDynamics::setup(World& w) {
  if (w.clumps.empty())
    throw Error(ExitCode::bad_input, "effects.clumps: declared, but the state holds no clumps (/clumps missing)");
  Particles& p = w.particles;
  Clumps& c = w.clumps;
  c.finalize(p);
  c.inv_mass.resize(c.size());
  c.inv_inertia.resize(c.size());
  w.body_offset.assign(p.size(), Vec3::Zero());
  for (std::size_t k = 0; k < c.size(); ++k) {
    const int mat = p.material[c.member[c.start[k]]];
    const double scale = w.table.materials[mat].mass_scale;
    c.inv_mass[k] = 1.0 / (c.mass[k] * scale);
    c.inv_inertia[k] = (c.inertia[k] * scale).cwiseInverse();
    const Mat3 R = c.q[k].toRotationMatrix();
    for (Index e = c.start[k]; e < c.start[k + 1]; ++e) w.body_offset[c.member[e]] = R * c.offset[e];
  }
}

void ClumpDynamics::run(World& w) {
  Particles& p = w.particles;
  Clumps& c = w.clumps;
  const double dt = w.dt, damping = local_damping_;
  const bool torques = p.has_rotation();
  const Mat3 H = w.cell.H;
  // The energy ledger books the damping force and torque of each clump.
  Vec3Array* const damp_f = w.ledger.clump_damping_force.size() == c.size() ? &w.ledger.clump_damping_force : nullptr;
  Vec3Array* const damp_t = damp_f ? &w.ledger.clump_damping_torque : nullptr;
  parallel::for_range(c.size(), 64, [&](std::size_t b0, std::size_t b1) {
    for (std::size_t k = b0; k < b1; ++k) {
      Vec3 F = Vec3::Zero(), T = Vec3::Zero();
      for (Index e = c.start[k]; e < c.start[k + 1]; ++e) {
        const Index m = c.member[e];
        F += p.f[m];
        T += w.body_offset[m].cross(p.f[m]);
        if (torques) T += p.torque[m];
      }
      Mat3 R = c.q[k].toRotationMatrix();
      const Vec3 omega_old = R * c.inv_inertia[k].cwiseProduct(R.transpose() * c.L[k]);
      Vec3 Fd, Td;
      for (int a = 0; a < 3; ++a) {
        Fd[a] = -damping * std::abs(F[a]) * sign(c.V[k][a]);
        Td[a] = -rotational_damping_ * std::abs(T[a]) * sign(omega_old[a]);
      }
      F += Fd;
      T += Td;
      if (damp_f) {
        (*damp_f)[k] = Fd;
        (*damp_t)[k] = Td;
      }
      c.F[k] = F;
      c.T[k] = T;
      c.V[k] += (dt * c.inv_mass[k]) * F;
      c.X[k] += dt * c.V[k];
      c.L[k] += dt * T;
      // Explicit midpoint on the orientation: omega from L at the half-turned body.
      const auto spin = [&](const Eigen::Quaterniond& q) {
        const Mat3 Rq = q.toRotationMatrix();
        return Vec3(Rq * c.inv_inertia[k].cwiseProduct(Rq.transpose() * c.L[k]));
      };
      const Eigen::Quaterniond q_mid = (rotation_quaternion(spin(c.q[k]), 0.5 * dt) * c.q[k]).normalized();
      c.q[k] = (rotation_quaternion(spin(q_mid), dt) * c.q[k]).normalized();
      R = c.q[k].toRotationMatrix();
      const Vec3 omega = R * c.inv_inertia[k].cwiseProduct(R.transpose() * c.L[k]);
      for (Index e = c.start[k]; e < c.start[k + 1]; ++e) {
        const Index m = c.member[e];
        const Vec3 arm = R * c.offset[e];
        w.body_offset[m] = arm;
        p.x[m] = c.X[k] + arm + H * c.image[e].cast<double>();
        p.v[m] = c.V[k] + omega.cross(arm);
        p.omega[m] = omega;
      }
    }
  });
}

}  // namespace hydem
