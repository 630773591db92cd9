#include "protocols/seeding.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/error.hpp"
#include "core/parallel.hpp"
#include "core/spatial_order.hpp"
#include "protocols/hydrate_ring.hpp"
#include "protocols/ring_arcs.hpp"

namespace hydem {
namespace {

// A sand grain near a ring (minimum image, relative to the ring's frame).
struct Obstacle {
  Vec3 c;
  double r;
};

struct PairRing {
  Index a = 0, b = 0;  // local sand ids
  bool in_range = false;
  hydrate_ring::Ring ring;
  std::vector<Obstacle> thirds;              // every sand grain that can touch a hydrate of the ring
  std::vector<ring_arcs::Arc> sand_arcs;     // the arcs those grains block
  double target = 0;                         // ring angle nearest the closest third grain
};

// Periodic hash of equal spheres in fractional coordinates (general cell).
class HydrateHash {
 public:
  HydrateHash(const PeriodicCell& cell, double radius)
      : H_(cell.H), Hinv_(cell.inverse()), widths_(cell.widths()), r_(radius) {
    const Vec3 w = widths_;
    for (int a = 0; a < 3; ++a) n_[a] = std::max(1, static_cast<int>(std::floor(w[a] / (2 * radius))));
    bins_.resize(static_cast<std::size_t>(n_[0]) * n_[1] * n_[2]);
  }
  // True when a sphere at x overlaps one stored (beyond the relative tolerance).
  bool overlaps(const Vec3& x, double tol) const {
    bool hit = false;
    for_each_near(x, 2 * r_ * (1 - tol), [&](const Vec3&) { hit = true; });
    return hit;
  }
  // Calls f(y) for every stored sphere within `radius` of x, y the image nearest x.
  template <class F>
  void for_each_near(const Vec3& x, double radius, F&& f) const {
    const Vec3 s = frac(x), w = widths_;
    int b[3], lo[3], cnt[3];
    for (int a = 0; a < 3; ++a) {
      b[a] = static_cast<int>(std::floor(s[a] * n_[a]));
      const int span = static_cast<int>(std::ceil(radius / (w[a] / n_[a])));
      lo[a] = 2 * span + 1 >= n_[a] ? -b[a] : -span;  // a query wider than the grid visits each bin once
      cnt[a] = 2 * span + 1 >= n_[a] ? n_[a] : 2 * span + 1;
    }
    for (int dz = lo[2]; dz < lo[2] + cnt[2]; ++dz)
      for (int dy = lo[1]; dy < lo[1] + cnt[1]; ++dy)
        for (int dx = lo[0]; dx < lo[0] + cnt[0]; ++dx)
          for (const Vec3& y : bins_[index(b[0] + dx, b[1] + dy, b[2] + dz)]) {
            Vec3 ds = Hinv_ * (y - x);
            for (int a = 0; a < 3; ++a) ds[a] -= std::round(ds[a]);
            const Vec3 d = H_ * ds;
            if (d.squaredNorm() < radius * radius) f(Vec3(x + d));
          }
  }
  void insert(const Vec3& x) {
    const Vec3 s = frac(x);
    bins_[index(static_cast<int>(std::floor(s[0] * n_[0])), static_cast<int>(std::floor(s[1] * n_[1])),
                static_cast<int>(std::floor(s[2] * n_[2])))]
        .push_back(x);
  }

 private:
  Vec3 frac(const Vec3& x) const {
    Vec3 s = Hinv_ * x;
    for (int a = 0; a < 3; ++a) s[a] -= std::floor(s[a]);
    return s;
  }
  std::size_t index(int x, int y, int z) const {
    x = ((x % n_[0]) + n_[0]) % n_[0];
    y = ((y % n_[1]) + n_[1]) % n_[1];
    z = ((z % n_[2]) + n_[2]) % n_[2];
    return (static_cast<std::size_t>(z) * n_[1] + y) * n_[0] + x;
  }
  Mat3 H_, Hinv_;
  Vec3 widths_;
  double r_;
  int n_[3];
  std::vector<std::vector<Vec3>> bins_;
};

double quantile(std::vector<double> v, double q) {
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  const double pos = q * static_cast<double>(v.size() - 1);
  const std::size_t lo = static_cast<std::size_t>(std::floor(pos));
  const std::size_t hi = std::min(v.size() - 1, lo + 1);
  return v[lo] + (pos - static_cast<double>(lo)) * (v[hi] - v[lo]);
}

// Interleaves the hydrates [first, n) with the particles before them by Morton code,
// keeping those particles' relative order: every stored pair keeps i < j and its slot, so
// contact history stays as it was. A hydrate then sits in memory among the grains around
// it, and a thread's range of particles holds its share of the pairs (appended hydrates
// put most of the pairs in the first half's slots).
void merge_in_space_order(World& w, StateData& meta, std::size_t first) {
  const std::size_t n = w.particles.size();
  const std::vector<std::uint64_t> code = morton_codes(w.particles, w.cell);
  std::vector<Index> hydrates(n - first);
  for (std::size_t k = first; k < n; ++k) hydrates[k - first] = static_cast<Index>(k);
  std::stable_sort(hydrates.begin(), hydrates.end(), [&](Index a, Index b) { return code[a] < code[b]; });
  std::vector<Index> order;
  order.reserve(n);
  std::size_t h = 0;
  for (std::size_t k = 0; k < first; ++k) {
    while (h < hydrates.size() && code[hydrates[h]] < code[k]) order.push_back(hydrates[h++]);
    order.push_back(static_cast<Index>(k));
  }
  order.insert(order.end(), hydrates.begin() + static_cast<std::ptrdiff_t>(h), hydrates.end());
  apply_order(w, order);  // renames the stored pairs too
  std::vector<Index> new_id(n);
  for (std::size_t k = 0; k < n; ++k) new_id[order[k]] = static_cast<Index>(k);
  for (auto& r : meta.hydrates) {
    r.particle = new_id[r.particle];
    r.parent_i = new_id[r.parent_i];
    r.parent_j = new_id[r.parent_j];
  }
}

}  // namespace

double hydrate_saturation(const World& w, int hydrate_group) {
  double vh = 0, vs = 0;
  for (std::size_t k = 0; k < w.particles.size(); ++k) {
    const double r = w.particles.radius[k];
    (w.particles.group[k] == hydrate_group ? vh : vs) += 4.0 / 3.0 * std::numbers::pi * r * r * r;
  }
  return vh / (w.cell.volume() - vs);
}

SeedingStats seed_hydrates(World& w, StateData& meta, int sand_group, int hydrate_group, const SeedingSettings& s) {
  if (!(s.k > 0) || !std::isfinite(s.k))
    throw Error(ExitCode::bad_input, "seed: --k must be positive (allowed: (0, inf)); R_hyd = k * 0.1 mm");
  const double Rh = s.k * s.radius_unit;
  SeedingStats st;
  st.hydrate_radius = Rh;

  // Sand-only copy for the pair search (the world itself is not touched until the end).
  std::vector<Index> global;
  World sand;
  sand.cell = w.cell;
  for (std::size_t k = 0; k < w.particles.size(); ++k)
    if (w.particles.group[k] == sand_group) {
      global.push_back(static_cast<Index>(k));
      sand.particles.add(w.particles.x[k], w.particles.radius[k], 0, 0);
    }
  st.sand = global.size();
  if (global.empty()) throw Error(ExitCode::bad_input, "seed: the state holds no sand grains (group 'sand' is empty)");
  // Cutoff R_a + R_b + 2 R_h = Gamma: exactly the pairs that can hold a ring, and every
  // grain that can touch a hydrate of a pair's ring is a neighbour of one of the two.
  const double r_max = *std::max_element(sand.particles.radius.begin(), sand.particles.radius.end());
  const double min_width = sand.cell.widths().minCoeff();
  if (2 * (2 * r_max + 2 * Rh) >= min_width)
    throw Error(ExitCode::bad_input, "seed: --k " + std::to_string(s.k) + " makes hydrates too large for this cell "
                                     "(allowed: k < " + std::to_string((min_width / 4 - r_max) / s.radius_unit) + ")");
  NeighborList nl;
  nl.skin = 2 * Rh;
  Pairs pairs;
  nl.rebuild(sand.particles, sand.cell, pairs, false);
  const Particles& sp = sand.particles;
  const Mat3 H = sand.cell.H;

  // Phase 1 (parallel, per pair): the ring, the sand grains that can touch it, the arcs
  // they block and the angle nearest the closest of them.
  std::vector<PairRing> rings(pairs.size());
  parallel::for_range(pairs.size(), 64, [&](std::size_t b0, std::size_t b1) {
    for (std::size_t q = b0; q < b1; ++q) {
      PairRing& pr = rings[q];
      pr.a = pairs.i[q];
      pr.b = pairs.j[q];
      const Vec3 c1 = sp.x[pr.a];
      const Vec3 c2 = c1 + (sp.x[pr.b] + H * pairs.shift[q].cast<double>() - sp.x[pr.a]);
      const double R1 = sp.radius[pr.a], R2 = sp.radius[pr.b];
      // Two members of one clump are bonded: no hydrate around that bond (paper 3.3.4).
      if (!w.clump_of.empty() && w.clump_of[global[pr.a]] >= 0 && w.clump_of[global[pr.a]] == w.clump_of[global[pr.b]])
        continue;
      pr.in_range = (c2 - c1).norm() < R1 + R2 + 2 * Rh;
      pr.ring = hydrate_ring::ring(c1, R1, c2, R2, Rh);
      if (!pr.ring.exists) continue;
      // Third grains: neighbours of a (images relative to c1) and of b (relative to c2).
      const auto gather = [&](Index p, const Vec3& cp) {
        for (Index e = pairs.offset[p]; e < pairs.offset[p + 1]; ++e) {
          const Index entry = pairs.incident[e];
          const Index qq = entry & ~Pairs::j_side;
          const bool j_side = entry & Pairs::j_side;
          const Index other = j_side ? pairs.i[qq] : pairs.j[qq];
          if (other == pr.a || other == pr.b) continue;
          const Vec3 d = sp.x[pairs.j[qq]] + H * pairs.shift[qq].cast<double>() - sp.x[pairs.i[qq]];
          pr.thirds.push_back({cp + (j_side ? Vec3(-d) : d), sp.radius[other]});
        }
      };
      gather(pr.a, c1);
      gather(pr.b, c2);
      // "As close as possible to an additional soil grain": the third grain whose surface
      // comes nearest the ring (most overlapping first), aimed at its nearest ring point.
      // No third grain: theta = 0, the direction u.
      double best = INFINITY;
      for (const Obstacle& t : pr.thirds) {
        const double th = hydrate_ring::nearest_angle(pr.ring, t.c);
        const double gap = (hydrate_ring::point(pr.ring, th) - t.c).norm() - t.r - Rh;
        if (gap < best) {
          best = gap;
          pr.target = th;
        }
        ring_arcs::Arc arc;
        if (ring_arcs::blocked_arc(pr.ring, t.c, t.r + Rh, arc)) pr.sand_arcs.push_back(arc);
      }
    }
  });

  // Phase 2 (sequential, fixed order): theta0 is the free angle nearest the target, free
  // of sand and of hydrates placed before; then a chain each way from theta0 at dtheta,
  // each direction going on until its next slot is blocked or the ring is full (or, with
  // lattice filling, every free slot of the lattice theta0 + m dtheta).
  HydrateHash hash(sand.cell, Rh);
  const std::size_t first = w.particles.size();
  const auto overlaps_sand = [&](const PairRing& pr, const Vec3& h) {
    for (const Obstacle& t : pr.thirds) {
      const double lim = (t.r + Rh) * (1 - s.overlap_tolerance);
      if ((h - t.c).squaredNorm() < lim * lim) return true;
    }
    return false;
  };
  const auto touches_third = [&](const PairRing& pr, const Vec3& h) {
    for (const Obstacle& t : pr.thirds) {
      const double lim = (t.r + Rh) * (1 + s.overlap_tolerance);
      if ((h - t.c).squaredNorm() <= lim * lim) return true;
    }
    return false;
  };
  std::vector<ring_arcs::Arc> arcs;
  for (const PairRing& pr : rings) {
    st.pairs_in_range += pr.in_range;
    if (!pr.ring.exists) continue;
    const hydrate_ring::Ring& ring = pr.ring;
    ++st.qualifying_pairs;
    st.single_rings += ring.single;
    arcs = pr.sand_arcs;
    hash.for_each_near(ring.centre, ring.radius + 2 * Rh, [&](const Vec3& y) {
      ring_arcs::Arc arc;
      if (ring_arcs::blocked_arc(ring, y, 2 * Rh, arc)) arcs.push_back(arc);
    });
    double theta0 = 0;
    if (!ring_arcs::nearest_free(arcs, pr.target, theta0)) continue;
    std::size_t placed = 0;
    const auto place = [&](double th) {
      const Vec3 h = hydrate_ring::point(ring, th);
      if (overlaps_sand(pr, h) || hash.overlaps(h, s.overlap_tolerance)) return false;
      hash.insert(h);
      meta.hydrates.push_back(
          {static_cast<Index>(w.particles.size()), global[pr.a], global[pr.b], ring_arcs::wrap(th), ring.tan_alpha});
      w.particles.add(h, Rh, 0, static_cast<std::uint16_t>(hydrate_group));
      st.touching_third += touches_third(pr, h);
      st.on_single_rings += ring.single;
      ++placed;
      return true;
    };
    // theta0 is free by construction; the direct check guards the closed form.
    if (!place(theta0)) continue;
    if (s.filling == HydrateFilling::lattice) {
      for (int c = 1; c < ring.slots; ++c) {
        const int m = (c % 2 == 1) ? (c + 1) / 2 : -(c / 2);  // +1, -1, +2, -2, ...
        place(theta0 + m * ring.dtheta);
      }
    } else {
      // Each direction goes on until its next slot is blocked or the ring is full, so a
      // ring blocked on one side fills around the other (+1, -1, +2, -2, ... while both
      // are open). The two chains meet as the ring fills: the slot past the last one
      // overlaps the other chain's end, and `slots` bounds the count anyway.
      int up = 1, down = -1;
      bool up_open = true, down_open = true;
      while ((up_open || down_open) && placed < static_cast<std::size_t>(ring.slots)) {
        if (up_open) up_open = place(theta0 + (up++) * ring.dtheta);
        if (down_open && placed < static_cast<std::size_t>(ring.slots)) down_open = place(theta0 + (down--) * ring.dtheta);
      }
    }
    st.rings_seeded += placed > 0;
  }
  st.hydrates = w.particles.size() - first;
  if (!w.clump_of.empty()) w.clump_of.resize(w.particles.size(), -1);  // hydrates are single bodies
  if (st.hydrates == 0)
    throw Error(ExitCode::bad_input, "seed: no hydrate of radius " + std::to_string(Rh) + " m (k = " + std::to_string(s.k) +
                                         ") fits: " + std::to_string(st.qualifying_pairs) +
                                         " rings, every position overlaps sand (lower --k)");
  if (st.hydrates > 0) w.neighbors.built = false;  // the next scene rebuilds, keeping sand history

  if (s.remove_pore_filling) st.removed_pore_filling = remove_pore_filling(w, meta, s.delta);
  merge_in_space_order(w, meta, first);
  st.hydrates = 0;
  std::vector<double> ta;
  for (const auto& h : meta.hydrates) ta.push_back(h.tan_alpha);
  st.hydrates = ta.size();
  for (double q : {0.0, 0.1, 0.25, 0.5, 0.75, 0.9, 1.0}) st.tan_alpha_quantiles.push_back(quantile(ta, q));
  st.saturation = hydrate_saturation(w, hydrate_group);
  return st;
}

double delta_for_participation(const std::vector<double>& sorted, double P) {
  if (sorted.empty()) throw Error(ExitCode::bad_input, "participation: no hydrates");
  const std::size_t n = sorted.size();
  const std::size_t idx = std::min(n - 1, static_cast<std::size_t>(std::ceil(P * static_cast<double>(n))) - (P > 0 ? 1 : 0));
  return sorted[idx];
}

std::size_t remove_pore_filling(World& w, StateData& meta, double delta) {
  std::vector<char> drop(w.particles.size(), 0);
  std::size_t removed = 0;
  for (const auto& h : meta.hydrates)
    if (h.tan_alpha > delta) {
      drop[h.particle] = 1;
      ++removed;
    }
  if (removed == 0) return 0;
  // Monotone old -> new map keeps every order (particles, pairs sorted by (i, j)).
  std::vector<Index> map(w.particles.size());
  std::vector<Index> keep;
  for (Index k = 0; k < w.particles.size(); ++k) {
    map[k] = static_cast<Index>(keep.size());
    if (!drop[k]) keep.push_back(k);
  }
  Particles& p = w.particles;
  const auto filter = [&](auto& v) {
    if (v.empty()) return;
    std::remove_reference_t<decltype(v)> out;
    out.reserve(keep.size());
    for (Index k : keep) out.push_back(v[k]);
    v.swap(out);
  };
  p.for_each_array(filter);
  filter(w.clump_of), filter(w.body_offset);  // only hydrates (never clump members) are removed
  Pairs& c = w.pairs;
  std::vector<std::size_t> kept_pairs;
  for (std::size_t q = 0; q < c.size(); ++q)
    if (!drop[c.i[q]] && !drop[c.j[q]]) kept_pairs.push_back(q);
  Pairs next;
  for (std::size_t q : kept_pairs) {
    next.i.push_back(map[c.i[q]]);
    next.j.push_back(map[c.j[q]]);
    next.shift.push_back(c.shift[q]);
  }
  size_history(next, kept_pairs.size(), c);
  for (std::size_t k = 0; k < kept_pairs.size(); ++k) carry_history(c, kept_pairs[k], next, k);
  c = std::move(next);
  NeighborList::finish_pairs(keep.size(), c, p.has_rotation());
  std::vector<HydrateRecord> kept;
  for (auto h : meta.hydrates) {
    if (drop[h.particle]) continue;
    h.particle = map[h.particle];
    h.parent_i = map[h.parent_i];
    h.parent_j = map[h.parent_j];
    kept.push_back(h);
  }
  meta.hydrates.swap(kept);
  w.neighbors.built = false;
  w.neighbors.s_ref.clear();
  return removed;
}

}  // namespace hydem
