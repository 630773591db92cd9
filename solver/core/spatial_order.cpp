#include "core/spatial_order.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "core/world.hpp"

namespace hydem {
namespace {

std::uint64_t spread_bits(std::uint64_t v) {  // 21 bits -> every third bit
  v &= 0x1fffff;
  v = (v | v << 32) & 0x1f00000000ffffull;
  v = (v | v << 16) & 0x1f0000ff0000ffull;
  v = (v | v << 8) & 0x100f00f00f00f00full;
  v = (v | v << 4) & 0x10c30c30c30c30c3ull;
  v = (v | v << 2) & 0x1249249249249249ull;
  return v;
}

template <class T>
void permute(std::vector<T>& a, const std::vector<Index>& order) {
  if (a.empty()) return;
  std::vector<T> b(a.size());
  for (std::size_t k = 0; k < order.size(); ++k) b[k] = a[order[k]];
  a.swap(b);
}

}  // namespace

std::vector<std::uint64_t> morton_codes(const Particles& p, const PeriodicCell& cell) {
  const Mat3 Hinv = cell.inverse();
  std::vector<std::uint64_t> code(p.size());
  for (std::size_t k = 0; k < p.size(); ++k) {
    Vec3 s = Hinv * p.x[k];
    std::uint64_t c = 0;
    for (int a = 0; a < 3; ++a) {
      const double f = s[a] - std::floor(s[a]);
      const auto b = static_cast<std::uint64_t>(std::min(f * 1048576.0, 1048575.0));
      c |= spread_bits(b) << a;
    }
    code[k] = c;
  }
  return code;
}

std::vector<Index> morton_order(const Particles& p, const PeriodicCell& cell) {
  const std::vector<std::uint64_t> code = morton_codes(p, cell);
  std::vector<Index> order(p.size());
  std::iota(order.begin(), order.end(), Index(0));
  std::stable_sort(order.begin(), order.end(), [&](Index a, Index b) { return code[a] < code[b]; });
  return order;
}

void apply_order(Particles& p, const std::vector<Index>& order) {
  p.for_each_array([&](auto& a) { permute(a, order); });
}

void apply_order(World& w, const std::vector<Index>& order) {
  apply_order(w.particles, order);
  std::vector<Index> new_id(order.size());
  for (std::size_t k = 0; k < order.size(); ++k) new_id[order[k]] = static_cast<Index>(k);
  Pairs& pairs = w.pairs;
  if (pairs.size() > 0 || !pairs.offset.empty()) {
    for (std::size_t q = 0; q < pairs.size(); ++q) {
      pairs.i[q] = new_id[pairs.i[q]];
      pairs.j[q] = new_id[pairs.j[q]];
    }
    NeighborList::finish_pairs(order.size(), pairs, w.particles.has_rotation());  // checks the order
  }
  w.neighbors.built = false;
  w.neighbors.s_ref.clear();
  if (w.clump_of.empty()) return;
  permute(w.clump_of, order);
  if (w.body_offset.size() == order.size()) permute(w.body_offset, order);
  Clumps& c = w.clumps;
  for (std::size_t b = 0; b < c.size(); ++b) {
    for (Index e = c.start[b]; e < c.start[b + 1]; ++e) c.member[e] = new_id[c.member[e]];
    // Keep members ascending (with their offsets and images) so gathers stay in id order.
    std::vector<Index> idx(c.start[b + 1] - c.start[b]);
    std::iota(idx.begin(), idx.end(), c.start[b]);
    std::sort(idx.begin(), idx.end(), [&](Index x, Index y) { return c.member[x] < c.member[y]; });
    std::vector<Index> m;
    Vec3Array off;
    std::vector<Vec3i> img;
    for (Index e : idx) {
      m.push_back(c.member[e]);
      off.push_back(c.offset[e]);
      img.push_back(c.image[e]);
    }
    std::copy(m.begin(), m.end(), c.member.begin() + c.start[b]);
    std::copy(off.begin(), off.end(), c.offset.begin() + c.start[b]);
    std::copy(img.begin(), img.end(), c.image.begin() + c.start[b]);
  }
}

}  // namespace hydem
