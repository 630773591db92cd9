#include "effects/local_damping.hpp"

#include <algorithm>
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

}  // namespace

void LocalDamping::prepare(World& w) {
  // The energy ledger books the damping force and torque of each particle. Zeroed once:
  // clump members are never written, every other entry every step.
  if (!w.ledger.active) return;
  const Particles& p = w.particles;
  if (w.ledger.damping_force.size() != p.size()) w.ledger.damping_force.assign(p.size(), Vec3::Zero());
  // Zero when the torques are not damped: the ledger then books no rotational damping.
  if (p.has_rotation() && w.ledger.damping_torque.size() != p.size()) w.ledger.damping_torque.assign(p.size(), Vec3::Zero());
}

void LocalDamping::run_particles(World& w, std::size_t b, std::size_t e) {
  Particles& p = w.particles;
  const bool rot = p.has_rotation() && damps_rotation_;
  const double c = c_;
  // Clump members are damped as one rigid body by the clumps effect, after gathering.
  const std::int32_t* body = w.has_clumps() ? w.clump_of.data() : nullptr;
  Vec3* const df = w.ledger.active ? w.ledger.damping_force.data() : nullptr;
  Vec3* const dtq = w.ledger.active && rot ? w.ledger.damping_torque.data() : nullptr;
  // Runs of particles that are not clump members (without clumps: all of [b, e)), each
  // swept as flat arrays of components; the ledger books new minus old.
  for (std::size_t k = b; k < e;) {
    if (body && body[k] >= 0) {
      ++k;
      continue;
    }
    std::size_t r = body ? k + 1 : e;
    while (r < e && body[r] < 0) ++r;
    if (df) std::copy(p.f.begin() + k, p.f.begin() + r, df + k);
    if (dtq) std::copy(p.torque.begin() + k, p.torque.begin() + r, dtq + k);
    damp_components(p.f[k].data(), p.v[k].data(), 3 * (r - k), c);
    if (rot) damp_components(p.torque[k].data(), p.omega[k].data(), 3 * (r - k), c);
    for (std::size_t m = k; df && m < r; ++m) df[m] = p.f[m] - df[m];
    for (std::size_t m = k; dtq && m < r; ++m) dtq[m] = p.torque[m] - dtq[m];
    k = r;
  }
}

}  // namespace hydem
