#include "effects/local_damping.hpp"

#include <cmath>

#include "core/world.hpp"

namespace hydem {
namespace {
inline double sign(double x) { return (x > 0) - (x < 0); }

inline void damp(Vec3& f, const Vec3& v, double c) {
  for (int k = 0; k < 3; ++k) f[k] -= c * std::abs(f[k]) * sign(v[k]);
}
}  // namespace

void LocalDamping::prepare(World& w) {
  // The energy ledger books the damping force and torque of each particle. Zeroed once:
  // clump members are never written, every other entry every step.
  if (!w.ledger.active) return;
  const Particles& p = w.particles;
  if (w.ledger.damping_force.size() != p.size()) w.ledger.damping_force.assign(p.size(), Vec3::Zero());
  if (p.has_rotation() && w.ledger.damping_torque.size() != p.size()) w.ledger.damping_torque.assign(p.size(), Vec3::Zero());
}

void LocalDamping::run_particles(World& w, std::size_t b, std::size_t e) {
  Particles& p = w.particles;
  const bool rot = p.has_rotation();
  const double c = c_;
  // Clump members are damped as one rigid body by the clumps effect, after gathering.
  const std::int32_t* body = w.has_clumps() ? w.clump_of.data() : nullptr;
  Vec3* const df = w.ledger.active ? w.ledger.damping_force.data() : nullptr;
  Vec3* const dtq = w.ledger.active && rot ? w.ledger.damping_torque.data() : nullptr;
  for (std::size_t k = b; k < e; ++k) {
    if (body && body[k] >= 0) continue;
    const Vec3 f0 = p.f[k];
    damp(p.f[k], p.v[k], c);
    if (df) df[k] = p.f[k] - f0;
    if (rot) {
      const Vec3 t0 = p.torque[k];
      damp(p.torque[k], p.omega[k], c);
      if (dtq) dtq[k] = p.torque[k] - t0;
    }
  }
}

}  // namespace hydem
