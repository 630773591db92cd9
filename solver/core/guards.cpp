#include "core/guards.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "core/error.hpp"
#include "core/parallel.hpp"
#include "core/world.hpp"

namespace hydem {
namespace {

constexpr std::size_t none = std::numeric_limits<std::size_t>::max();

template <class Bad>
std::size_t first_bad(std::size_t n, Bad bad) {
  return parallel::reduce_exact_over_particles(
      n, none,
      [&](std::size_t b, std::size_t e) {
        for (std::size_t k = b; k < e; ++k)
          if (bad(k)) return k;
        return none;
      },
      [](std::size_t a, std::size_t b) { return std::min(a, b); });
}

bool finite(const Vec3& v) { return std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2]); }

[[noreturn]] void fail(const World& w, const std::string& stage, const std::string& what) {
  char buf[160];
  std::snprintf(buf, sizeof buf, " (dt %.4g s; a time step too large for the contacts is the usual cause)", w.dt);
  throw Error(ExitCode::unstable, "numerical instability at step " + std::to_string(w.step) + " after stage '" + stage +
                                      "': " + what + buf);
}

}  // namespace

void check_forces_finite(const World& w, const std::string& stage) {
  const Particles& p = w.particles;
  const std::size_t k = first_bad(p.size(), [&](std::size_t i) { return !finite(p.f[i]); });
  if (k != none) fail(w, stage, "particle " + std::to_string(k) + " has a non-finite force");
}

void check_motion_finite(const World& w, const std::string& stage) {
  const Particles& p = w.particles;
  const std::size_t k = first_bad(p.size(), [&](std::size_t i) { return !finite(p.x[i]) || !finite(p.v[i]); });
  if (k != none) fail(w, stage, "particle " + std::to_string(k) + " has a non-finite position or velocity");
}

DeepestOverlap deepest_overlap(const World& w) {
  const Pairs& c = w.pairs;
  const Particles& p = w.particles;
  struct Best {
    double ratio;
    std::size_t pair;
  };
  // Larger ratio wins; on a tie the lower pair index, so the result is thread-invariant.
  const auto better = [](const Best& a, const Best& b) {
    return (b.ratio > a.ratio || (b.ratio == a.ratio && b.pair < a.pair)) ? b : a;
  };
  const Best best = parallel::reduce(
      c.size(), Best{0.0, none},
      [&](std::size_t b, std::size_t e) {
        Best acc{0.0, none};
        for (std::size_t k = b; k < e; ++k) {
          if (c.fn[k] <= 0) continue;
          const double ri = p.radius[c.i[k]], rj = p.radius[c.j[k]];
          const double ratio = (ri + rj - c.branch[k].norm()) / std::min(ri, rj);
          if (ratio > acc.ratio) acc = Best{ratio, k};
        }
        return acc;
      },
      better);
  DeepestOverlap d;
  if (best.pair == none) return d;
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
