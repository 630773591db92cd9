#include "core/guards.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <vector>

#include "core/error.hpp"
#include "core/parallel.hpp"
#include "core/world.hpp"

namespace hydem {
namespace {

// True when every double of [d, d + m) is finite: x - x is +0 (all bits clear) for a
// finite x and NaN for an infinite or NaN one, so the OR of those bit patterns is zero
// exactly when all are finite. Without branches, so the compiler vectorises it, which a
// loop of per-element isfinite tests defeats; built for AVX2 and the baseline (the loader
// picks one), since the sweep is bound by its arithmetic, not by memory.
__attribute__((target_clones("avx2", "default"))) bool all_finite(const double* d, std::size_t m) {
  std::uint64_t bits = 0;
  for (std::size_t k = 0; k < m; ++k) {
    const double z = d[k] - d[k];
    std::uint64_t u;
    std::memcpy(&u, &z, sizeof u);
    bits |= u;
  }
  return bits == 0;
}

bool all_finite(const std::vector<Vec3>& v, std::size_t b, std::size_t e) {
  return all_finite(v.empty() ? nullptr : v[b].data(), 3 * (e - b));
}

bool finite(const Vec3& v) { return std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2]); }

// The lowest particle in [b, e) for which bad(k) holds, or guard_none. A range whose
// arrays are all finite (every range of a healthy run) is cleared by one branch-free
// sweep; only a range that fails it is searched particle by particle.
template <class Clear, class Bad>
std::size_t first_bad_in(std::size_t b, std::size_t e, Clear clear, Bad bad) {
  if (clear(b, e)) return guard_none;
  for (std::size_t k = b; k < e; ++k)
    if (bad(k)) return k;
  return guard_none;
}

std::size_t first_bad_over_particles(const Particles& p, std::size_t (*first)(const Particles&, std::size_t, std::size_t)) {
  return parallel::reduce_exact_over_particles(
      p.size(), guard_none, [&](std::size_t b, std::size_t e) { return first(p, b, e); },
      [](std::size_t a, std::size_t b) { return std::min(a, b); });
}

[[noreturn]] void fail(const World& w, const std::string& stage, const std::string& what) {
  char buf[160];
  std::snprintf(buf, sizeof buf, " (dt %.4g s; a time step too large for the contacts is the usual cause)", w.dt);
  throw Error(ExitCode::unstable, "numerical instability at step " + std::to_string(w.step) + " after stage '" + stage +
                                      "': " + what + buf);
}

std::size_t first_nonfinite_force(const Particles& p, std::size_t b, std::size_t e) {
  return first_bad_in(
      b, e, [&](std::size_t b0, std::size_t e0) { return all_finite(p.f, b0, e0); },
      [&](std::size_t i) { return !finite(p.f[i]); });
}

std::size_t first_nonfinite_motion(const Particles& p, std::size_t b, std::size_t e) {
  return first_bad_in(
      b, e, [&](std::size_t b0, std::size_t e0) { return all_finite(p.x, b0, e0) && all_finite(p.v, b0, e0); },
      [&](std::size_t i) { return !finite(p.x[i]) || !finite(p.v[i]); });
}

void report_nonfinite_force(const World& w, const std::string& stage, std::size_t k) {
  if (k != guard_none) fail(w, stage, "particle " + std::to_string(k) + " has a non-finite force");
}

void report_nonfinite_motion(const World& w, const std::string& stage, std::size_t k) {
  if (k != guard_none) fail(w, stage, "particle " + std::to_string(k) + " has a non-finite position or velocity");
}

}  // namespace

void check_forces_finite(const World& w, const std::string& stage) {
  report_nonfinite_force(w, stage, first_bad_over_particles(w.particles, first_nonfinite_force));
}

void check_motion_finite(const World& w, const std::string& stage) {
  report_nonfinite_motion(w, stage, first_bad_over_particles(w.particles, first_nonfinite_motion));
}

void deepen_over_slots(const World& w, std::size_t b, std::size_t e, KernelOverlap::Block& deepest) {
  const Pairs& c = w.pairs;
  const Particles& p = w.particles;
  for (std::size_t k = b; k < e; ++k) {
    if (c.fn[k] <= 0) continue;
    const double ratio = overlap_ratio(p.radius[c.i[k]], p.radius[c.j[k]], c.branch[k]);
    if (ratio > deepest.ratio) deepest = KernelOverlap::Block{ratio, k};
  }
}

DeepestOverlap deepest_overlap(const World& w) {
  const Pairs& c = w.pairs;
  using Best = KernelOverlap::Block;
  // Larger ratio wins; on a tie the lower pair index, so the result is thread-invariant.
  const auto better = [](const Best& a, const Best& b) {
    return (b.ratio > a.ratio || (b.ratio == a.ratio && b.pair < a.pair)) ? b : a;
  };
  const KernelOverlap& ko = w.kernel_overlap;
  Best best;
  if (ko.stamp.is_for(w.step, c.size())) {
    for (const Best& b : ko.blocks) best = better(best, b);
  } else {
    best = parallel::reduce(
        c.size(), Best{},
        [&](std::size_t b, std::size_t e) {
          Best acc;
          deepen_over_slots(w, b, e, acc);
          return acc;
        },
        better);
  }
  DeepestOverlap d;
  if (best.pair == guard_none) return d;
  d.ratio = best.ratio;
  d.step = w.step;
  d.i = c.i[best.pair];
  d.j = c.j[best.pair];
  return d;
}

void check_overlaps(const World& w, const GuardSettings& s, DeepestOverlap& seen) {
  const DeepestOverlap d = deepest_overlap(w);
  if (d.ratio > seen.ratio) seen = d;
  if (!(d.ratio > s.max_overlap)) return;
  char buf[200];
  std::snprintf(buf, sizeof buf, "particles %u and %u overlap by %.3g of the smaller radius (watchdog limit %.3g)",
                d.i, d.j, d.ratio, s.max_overlap);
  fail(w, "contact_forces", buf);
}

}  // namespace hydem
