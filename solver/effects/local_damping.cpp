#include "effects/local_damping.hpp"

#include <cmath>

#include "core/world.hpp"

namespace hydem {
namespace {
// The damping c |f| sign(v) of one component, with sign(0) = 0. The sign is formed from
// the two comparisons as doubles, which the compiler vectorises (a select does not
// vectorise under IEEE trapping rules and becomes a mispredicted branch).
inline double damping_of(double f, double v, double c) {
  return c * std::abs(f) * (static_cast<double>(v > 0) - static_cast<double>(v < 0));
}

// Components [0, n) of f damped against v, as one flat array. Built for AVX2 and the
// baseline (the loader picks one): the sweep is bound by its arithmetic, not by memory.
__attribute__((target_clones("avx2", "default"))) void damp_components(double* f, const double* v,
                                                                       std::size_t n, double c) {
  for (std::size_t m = 0; m < n; ++m) f[m] -= damping_of(f[m], v[m], c);
}

inline void damp(Vec3& f, const Vec3& v, double c) {
  for (int k = 0; k < 3; ++k) f[k] -= damping_of(f[k], v[k], c);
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
  if (b >= e) return;
  if (!w.has_clumps() && !w.ledger.active) {
    // Every particle damped and nothing booked: the arrays as flat runs of components.
    damp_components(p.f[b].data(), p.v[b].data(), 3 * (e - b), c);
    if (rot) damp_components(p.torque[b].data(), p.omega[b].data(), 3 * (e - b), c);
    return;
  }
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
