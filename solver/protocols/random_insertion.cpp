#include "protocols/random_insertion.hpp"

#include <algorithm>
#include <cmath>

#include "core/error.hpp"
#include "core/random.hpp"

namespace hydem {
namespace {

struct BinGrid {
  Vec3 len;
  Vec3i n;
  std::vector<std::vector<Index>> bins;

  BinGrid(const Vec3& cell, double h) : len(cell) {
    for (int a = 0; a < 3; ++a) n[a] = std::max(1, static_cast<int>(std::floor(cell[a] / h)));
    bins.resize(static_cast<std::size_t>(n[0]) * n[1] * n[2]);
  }
  int wrap(int b, int a) const { return ((b % n[a]) + n[a]) % n[a]; }
  // Visits each distinct bin touched by the box [x - r, x + r].
  template <class F>
  void for_bins(const Vec3& x, double r, F&& f) const {
    int lo[3], cnt[3];
    for (int a = 0; a < 3; ++a) {
      lo[a] = static_cast<int>(std::floor((x[a] - r) / len[a] * n[a]));
      cnt[a] = std::min(n[a], static_cast<int>(std::floor((x[a] + r) / len[a] * n[a])) - lo[a] + 1);
    }
    for (int dz = 0; dz < cnt[2]; ++dz)
      for (int dy = 0; dy < cnt[1]; ++dy)
        for (int dx = 0; dx < cnt[0]; ++dx)
          f((static_cast<std::size_t>(wrap(lo[2] + dz, 2)) * n[1] + wrap(lo[1] + dy, 1)) * n[0] + wrap(lo[0] + dx, 0));
  }
};

}  // namespace

namespace {

// Shared loop: next_radius() is asked once per sphere, before its first attempt.
template <class NextRadius>
InsertionResult insert_impl(World& w, std::size_t count, double r_max, std::uint16_t group, Random& rng,
                            std::size_t max_attempts, NextRadius next_radius) {
  const Mat3& H = w.cell.H;
  if (H(0, 1) != 0 || H(0, 2) != 0 || H(1, 0) != 0 || H(1, 2) != 0 || H(2, 0) != 0 || H(2, 1) != 0)
    throw Error(ExitCode::bad_input, "random insertion needs a rectangular cell");
  const Vec3 len = H.diagonal();
  Particles& p = w.particles;
  BinGrid grid(len, 2.0 * r_max);
  const auto reg = [&](Index k) {
    grid.for_bins(p.x[k], p.radius[k], [&](std::size_t b) {
      auto& v = grid.bins[b];
      if (v.empty() || v.back() != k) v.push_back(k);
    });
  };
  for (Index k = 0; k < p.size(); ++k) reg(k);
  InsertionResult res;
  double r = count ? next_radius() : 0.0;
  while (res.placed < count && res.attempts < max_attempts) {
    ++res.attempts;
    const Vec3 x(rng.uniform() * len[0], rng.uniform() * len[1], rng.uniform() * len[2]);
    bool free = true;
    grid.for_bins(x, r, [&](std::size_t b) {
      if (!free) return;
      for (Index k : grid.bins[b]) {
        Vec3 d = p.x[k] - x;
        for (int a = 0; a < 3; ++a) d[a] -= len[a] * std::round(d[a] / len[a]);
        const double s = r + p.radius[k];
        if (d.squaredNorm() < s * s) {
          free = false;
          return;
        }
      }
    });
    if (!free) continue;
    p.add(x, r, 0, group);
    if (!w.clump_of.empty()) w.clump_of.push_back(-1);
    reg(static_cast<Index>(p.size() - 1));
    ++res.placed;
    if (res.placed < count) r = next_radius();
  }
  return res;
}

}  // namespace

InsertionResult insert_sphere_pairs(World& w, const std::vector<std::pair<double, double>>& radii, std::uint16_t group,
                                    std::uint64_t seed, std::size_t max_attempts) {
  const Mat3& H = w.cell.H;
  if (H(0, 1) != 0 || H(0, 2) != 0 || H(1, 0) != 0 || H(1, 2) != 0 || H(2, 0) != 0 || H(2, 1) != 0)
    throw Error(ExitCode::bad_input, "random insertion needs a rectangular cell");
  const Vec3 len = H.diagonal();
  Particles& p = w.particles;
  double r_max = 0;
  for (const auto& [a, b] : radii) r_max = std::max({r_max, a, b});
  BinGrid grid(len, 2.0 * r_max);
  const auto reg = [&](Index k) {
    grid.for_bins(p.x[k], p.radius[k], [&](std::size_t b) {
      auto& v = grid.bins[b];
      if (v.empty() || v.back() != k) v.push_back(k);
    });
  };
  const auto is_free = [&](const Vec3& x, double r) {
    bool free = true;
    grid.for_bins(x, r, [&](std::size_t b) {
      if (!free) return;
      for (Index k : grid.bins[b]) {
        Vec3 d = p.x[k] - x;
        for (int a = 0; a < 3; ++a) d[a] -= len[a] * std::round(d[a] / len[a]);
        const double s = r + p.radius[k];
        if (d.squaredNorm() < s * s) {
          free = false;
          return;
        }
      }
    });
    return free;
  };
  for (Index k = 0; k < p.size(); ++k) reg(k);
  w.clump_of.resize(p.size(), -1);
  Random rng(seed);
  InsertionResult res;
  std::size_t next = 0;
  while (next < radii.size() && res.attempts < max_attempts) {
    ++res.attempts;
    const auto [r1, r2] = radii[next];
    const Vec3 a(rng.uniform() * len[0], rng.uniform() * len[1], rng.uniform() * len[2]);
    // Uniform direction on the sphere (z uniform in [-1, 1], azimuth uniform).
    const double z = rng.uniform(-1, 1), phi = rng.uniform(0, 2 * 3.141592653589793);
    const double s = std::sqrt(std::max(0.0, 1 - z * z));
    const Vec3 b = a + (r1 + r2) * Vec3(s * std::cos(phi), s * std::sin(phi), z);
    if (!is_free(a, r1) || !is_free(b, r2)) continue;
    const Index i = static_cast<Index>(p.size());
    p.add(a, r1, 0, group);
    p.add(b, r2, 0, group);  // unwrapped beside its partner: the clump is never split
    reg(i);
    reg(i + 1);
    w.clump_of.resize(p.size(), -1);
    w.clumps.add({i, i + 1}, w.clump_of);
    ++res.placed;
    ++next;
  }
  return res;
}

InsertionResult insert_random_spheres(World& w, std::size_t count, double r_min, double r_max, std::uint16_t group,
                                      std::uint64_t seed, std::size_t max_attempts) {
  Random rng(seed);
  return insert_impl(w, count, r_max, group, rng, max_attempts,
                     [&] { return r_min == r_max ? r_min : rng.uniform(r_min, r_max); });
}

InsertionResult insert_spheres(World& w, const std::vector<double>& radii, std::uint16_t group, std::uint64_t seed,
                               std::size_t max_attempts) {
  Random rng(seed);
  const double r_max = radii.empty() ? 0.0 : *std::max_element(radii.begin(), radii.end());
  std::size_t k = 0;
  return insert_impl(w, radii.size(), r_max, group, rng, max_attempts, [&] { return radii[k++]; });
}

}  // namespace hydem
