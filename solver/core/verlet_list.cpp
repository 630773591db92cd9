#include "core/verlet_list.hpp"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <numeric>
#include <string>

#include "core/error.hpp"
#include "core/parallel.hpp"

namespace hydem {
namespace {

struct Candidate {
  Index j;
  Vec3i shift;
};

// One bin grid over fractional coordinates for the spheres of one size class.
struct ClassGrid {
  double r_max = 0;
  Vec3i n = Vec3i::Ones();        // bins per axis
  std::vector<Index> bin_start;   // CSR over bins
  std::vector<Index> members;     // particle ids, ascending within a bin

  Index bin_of(const Vec3& s) const {
    Vec3i b;
    for (int k = 0; k < 3; ++k) {
      int v = static_cast<int>(std::floor(s[k] * n[k]));
      b[k] = std::clamp(v, 0, n[k] - 1);
    }
    return static_cast<Index>((b[2] * n[1] + b[1]) * n[0] + b[0]);
  }
};

int size_class(double r, double r_max) {
  // class c holds radii in (r_max / 2^(c+1), r_max / 2^c]
  int c = 0;
  double top = r_max;
  while (r <= 0.5 * top && c < 30) {
    top *= 0.5;
    ++c;
  }
  return c;
}

}  // namespace

bool NeighborList::needs_rebuild(const Particles& p, const PeriodicCell& cell) const {
  if (!built || s_ref.size() != p.size()) return true;
  const Mat3 strain = cell.H * H_ref.inverse() - Mat3::Identity();
  const Mat3 H = cell.H;
  // The largest radius comes from the same pass (each thread's own particles), not from a
  // serial one over all radii on the calling thread.
  struct Max {
    double disp2 = 0, radius = 0;
  };
  const Max m = parallel::reduce_exact_over_particles(
      p.size(), Max{},
      [&](std::size_t b, std::size_t e) {
        return with_product(H, [&](auto times_H) {
          Max acc;
          for (std::size_t k = b; k < e; ++k) {
            acc.disp2 = std::max(acc.disp2, (p.x[k] - times_H(s_ref[k])).squaredNorm());
            acc.radius = std::max(acc.radius, p.radius[k]);
          }
          return acc;
        });
      },
      [](const Max& a, const Max& b) { return Max{std::max(a.disp2, b.disp2), std::max(a.radius, b.radius)}; });
  const double affine = (2.0 * m.radius + skin) * strain.norm();
  return 2.0 * std::sqrt(m.disp2) + affine >= skin;
}

void NeighborList::rebuild(Particles& p, const PeriodicCell& cell, Pairs& pairs, bool with_torques,
                           const std::vector<std::int32_t>* same_body) {
  const std::size_t n = p.size();
  const Mat3 H = cell.H;
  const Mat3 Hinv = cell.inverse();
  const Vec3 w = cell.widths();

  // 1. Wrap into the cell and remember the fractional reference positions.
  s_ref.resize(n);
  parallel::for_particles(n, [&](std::size_t b, std::size_t e) {
    for (std::size_t k = b; k < e; ++k) {
      Vec3 s = Hinv * p.x[k];
      for (int a = 0; a < 3; ++a) {
        s[a] -= std::floor(s[a]);
        if (s[a] >= 1.0) s[a] = 0.0;  // floor round-off at the upper face
      }
      p.x[k] = H * s;
      s_ref[k] = s;
    }
  });
  H_ref = H;

  // 2. Size classes and one grid per class.
  const double r_max = n ? *std::max_element(p.radius.begin(), p.radius.end()) : 0.0;
  std::vector<int> cls(n);
  int n_classes = 0;
  for (std::size_t k = 0; k < n; ++k) {
    cls[k] = size_class(p.radius[k], r_max);
    n_classes = std::max(n_classes, cls[k] + 1);
  }
  std::vector<ClassGrid> grids(n_classes);
  for (std::size_t k = 0; k < n; ++k) grids[cls[k]].r_max = std::max(grids[cls[k]].r_max, p.radius[k]);

  // Minimum image must be unique: no sphere may reach two images of another.
  const double cutoff_max = 2.0 * r_max + skin;
  for (int a = 0; a < 3; ++a)
    if (w[a] <= 2.0 * cutoff_max)
      throw Error(ExitCode::bad_input,
                  "periodic cell too small: width " + std::to_string(w[a]) + " m along axis " +
                      std::to_string(a) + " must exceed twice the largest pair cutoff (" +
                      std::to_string(cutoff_max) + " m)");

  std::vector<std::size_t> class_count(n_classes, 0);
  for (int c : cls) ++class_count[c];
  for (int c = 0; c < n_classes; ++c) {
    ClassGrid& g = grids[c];
    if (class_count[c] == 0) continue;
    const double h = 2.0 * g.r_max + skin;
    for (int a = 0; a < 3; ++a) g.n[a] = std::max(1, static_cast<int>(std::floor(w[a] / h)));
    // Keep the grid no larger than ~2 bins per member so memory stays bounded.
    while (static_cast<double>(g.n[0]) * g.n[1] * g.n[2] > 2.0 * class_count[c] + 27) {
      const int a = static_cast<int>(std::max_element(g.n.data(), g.n.data() + 3) - g.n.data());
      g.n[a] = std::max(1, g.n[a] - 1);
    }
    const std::size_t nbins = static_cast<std::size_t>(g.n[0]) * g.n[1] * g.n[2];
    g.bin_start.assign(nbins + 1, 0);
    for (std::size_t k = 0; k < n; ++k)
      if (cls[k] == c) ++g.bin_start[g.bin_of(s_ref[k]) + 1];
    std::partial_sum(g.bin_start.begin(), g.bin_start.end(), g.bin_start.begin());
    g.members.resize(class_count[c]);
    std::vector<Index> fill(g.bin_start.begin(), g.bin_start.end() - 1);
    for (std::size_t k = 0; k < n; ++k)
      if (cls[k] == c) g.members[fill[g.bin_of(s_ref[k])]++] = static_cast<Index>(k);
  }

  // 3. Search, in fixed blocks of particles; blocks are concatenated in order.
  constexpr std::size_t block = 256;
  const std::size_t n_blocks = (n + block - 1) / block;
  std::vector<std::vector<Index>> blk_i(n_blocks), blk_j(n_blocks);
  std::vector<std::vector<Vec3i>> blk_shift(n_blocks);
  parallel::for_range(n_blocks, 1, [&](std::size_t b0, std::size_t b1) {
    std::vector<Candidate> found;
    for (std::size_t b = b0; b < b1; ++b) {
      auto& oi = blk_i[b];
      auto& oj = blk_j[b];
      auto& os = blk_shift[b];
      const std::size_t e = std::min(n, (b + 1) * block);
      for (std::size_t i = b * block; i < e; ++i) {
        found.clear();
        const Vec3& si = s_ref[i];
        for (int c = 0; c < n_classes; ++c) {
          const ClassGrid& g = grids[c];
          if (g.members.empty()) continue;
          const double reach = p.radius[i] + g.r_max + skin;
          int lo[3], cnt[3];
          for (int a = 0; a < 3; ++a) {
            const double ext = reach / w[a];
            lo[a] = static_cast<int>(std::floor((si[a] - ext) * g.n[a]));
            const int hi = static_cast<int>(std::floor((si[a] + ext) * g.n[a]));
            cnt[a] = hi - lo[a] + 1;
            if (cnt[a] >= g.n[a]) {
              lo[a] = 0;
              cnt[a] = g.n[a];
            }
          }
          for (int dz = 0; dz < cnt[2]; ++dz) {
            const int bz = ((lo[2] + dz) % g.n[2] + g.n[2]) % g.n[2];
            for (int dy = 0; dy < cnt[1]; ++dy) {
              const int by = ((lo[1] + dy) % g.n[1] + g.n[1]) % g.n[1];
              for (int dx = 0; dx < cnt[0]; ++dx) {
                const int bx = ((lo[0] + dx) % g.n[0] + g.n[0]) % g.n[0];
                const std::size_t bin = (static_cast<std::size_t>(bz) * g.n[1] + by) * g.n[0] + bx;
                for (Index m = g.bin_start[bin]; m < g.bin_start[bin + 1]; ++m) {
                  const Index j = g.members[m];
                  if (j <= i) continue;
                  if (same_body && (*same_body)[i] >= 0 && (*same_body)[i] == (*same_body)[j]) continue;
                  const Vec3 ds = s_ref[j] - si;
                  const Vec3i sh(-static_cast<int>(std::lround(ds[0])), -static_cast<int>(std::lround(ds[1])),
                                 -static_cast<int>(std::lround(ds[2])));
                  const Vec3 d = p.x[j] + H * sh.cast<double>() - p.x[i];
                  const double cut = p.radius[i] + p.radius[j] + skin;
                  if (d.squaredNorm() < cut * cut) found.push_back({j, sh});
                }
              }
            }
          }
        }
        std::sort(found.begin(), found.end(), [](const Candidate& a, const Candidate& c) { return a.j < c.j; });
        for (const Candidate& cd : found) {
          oi.push_back(static_cast<Index>(i));
          oj.push_back(cd.j);
          os.push_back(cd.shift);
        }
      }
    }
  });

  // 4. Concatenate and carry history over by merging sorted keys.
  Pairs next;
  std::size_t total = 0;
  for (const auto& v : blk_i) total += v.size();
  next.i.reserve(total);
  next.j.reserve(total);
  next.shift.reserve(total);
  for (std::size_t b = 0; b < n_blocks; ++b) {
    next.i.insert(next.i.end(), blk_i[b].begin(), blk_i[b].end());
    next.j.insert(next.j.end(), blk_j[b].begin(), blk_j[b].end());
    next.shift.insert(next.shift.end(), blk_shift[b].begin(), blk_shift[b].end());
  }
  size_history(next, total, pairs);
  {
    std::size_t a = 0;
    const std::size_t na = pairs.size();
    for (std::size_t q = 0; q < total && a < na; ++q) {
      const auto key = [](Index x, Index y) { return (static_cast<std::uint64_t>(x) << 32) | y; };
      const std::uint64_t kq = key(next.i[q], next.j[q]);
      while (a < na && key(pairs.i[a], pairs.j[a]) < kq) ++a;
      if (a < na && key(pairs.i[a], pairs.j[a]) == kq) carry_history(pairs, a, next, q);
    }
  }
  // Branch vectors of the new list (observables may be read before the next force step).
  next.branch.resize(total);
  parallel::for_range(total, parallel::pair_grain, [&](std::size_t b, std::size_t e) {
    for (std::size_t q = b; q < e; ++q)
      next.branch[q] = p.x[next.j[q]] + H * next.shift[q].cast<double>() - p.x[next.i[q]];
  });
  pairs = std::move(next);
  finish_pairs(n, pairs, with_torques);

  built = true;
  ++stats.builds;
  stats.classes = static_cast<std::size_t>(n_classes);
  stats.pairs = pairs.size();
}

void NeighborList::finish_pairs(std::size_t n_particles, Pairs& pairs, bool with_torques) {
  // Arrays already filled (history, fn) keep their values; new ones start at zero.
  const std::size_t m = pairs.size();
  // Every path that makes a pair store keeps its order (state files are checked when
  // read), so a break here is a bug, not bad input.
  if (const std::size_t q = first_slot_out_of_order(pairs, n_particles); q < m)
    throw Error(ExitCode::runtime, "pair store out of order at slot " + std::to_string(q) +
                                       " (want i < j, sorted by (i, j)): an internal error");
  size_history(pairs, m, pairs);
  pairs.branch.resize(m, Vec3::Zero());
  pairs.sliding.resize(m, 0);
  if (with_torques) {
    pairs.torque_i.resize(m, Vec3::Zero());
    pairs.torque_j.resize(m, Vec3::Zero());
  } else {
    Vec3Array().swap(pairs.torque_i);
    Vec3Array().swap(pairs.torque_j);
  }
  // Incidence CSR by counting sort in slot order: ascending slots per particle.
  pairs.offset.assign(n_particles + 1, 0);
  for (std::size_t q = 0; q < m; ++q) {
    ++pairs.offset[pairs.i[q] + 1];
    ++pairs.offset[pairs.j[q] + 1];
  }
  std::partial_sum(pairs.offset.begin(), pairs.offset.end(), pairs.offset.begin());
  pairs.incident.resize(2 * m);
  std::vector<Index> fill(pairs.offset.begin(), pairs.offset.end() - 1);
  for (std::size_t q = 0; q < m; ++q) {
    pairs.incident[fill[pairs.i[q]]++] = static_cast<Index>(q);
    pairs.incident[fill[pairs.j[q]]++] = static_cast<Index>(q) | Pairs::j_side;
  }
}

}  // namespace hydem
