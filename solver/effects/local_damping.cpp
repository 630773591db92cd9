#include "effects/local_damping.hpp"

#include <cmath>

#include "core/parallel.hpp"
#include "core/world.hpp"

namespace hydem {
namespace {
inline double sign(double x) { return (x > 0) - (x < 0); }

inline void damp(Vec3& f, const Vec3& v, double c) {
  for (int k = 0; k < 3; ++k) f[k] -= c * std::abs(f[k]) * sign(v[k]);
}
}  // namespace

void LocalDamping::setup(World& w) { w.local_damping = c_; }

void LocalDamping::run(World& w) {
  Particles& p = w.particles;
  const bool rot = w.rotation;
  const double c = c_;
  // Clump members are damped as one rigid body by the clumps effect, after gathering.
  const std::int32_t* body = w.has_clumps() ? w.clump_of.data() : nullptr;
  if (w.ledger.active) {  // book the damping force for the energy ledger
    w.ledger.damping_force.resize(p.size());
    if (rot) w.ledger.damping_torque.resize(p.size());
    Vec3* df = w.ledger.damping_force.data();
    Vec3* dt = rot ? w.ledger.damping_torque.data() : nullptr;
    parallel::for_range(p.size(), parallel::particle_grain, [&](std::size_t b, std::size_t e) {
      for (std::size_t k = b; k < e; ++k) {
        const Vec3 f0 = p.f[k];
        damp(p.f[k], p.v[k], c);
        df[k] = p.f[k] - f0;
        if (rot) {
          const Vec3 t0 = p.torque[k];
          damp(p.torque[k], p.omega[k], c);
          dt[k] = p.torque[k] - t0;
        }
      }
    });
    return;
  }
  parallel::for_range(p.size(), parallel::particle_grain, [&](std::size_t b, std::size_t e) {
    for (std::size_t k = b; k < e; ++k) {
      if (body && body[k] >= 0) continue;
      damp(p.f[k], p.v[k], c);
      if (rot) damp(p.torque[k], p.omega[k], c);
    }
  });
}

}  // namespace hydem
