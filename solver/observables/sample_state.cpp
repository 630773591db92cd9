#include "observables/sample_state.hpp"

#include <Eigen/LU>
#include <algorithm>
#include <numbers>

#include "core/parallel.hpp"
#include "core/world.hpp"

namespace hydem {

double porosity(const World& w, const std::vector<int>& groups) {
  const Particles& p = w.particles;
  const double vs = parallel::reduce(
      p.size(), 0.0,
      [&](std::size_t b, std::size_t e) {
        double s = 0;
        for (std::size_t k = b; k < e; ++k) {
          if (!groups.empty() && std::find(groups.begin(), groups.end(), p.group[k]) == groups.end()) continue;
          const double r = p.radius[k];
          s += r * r * r;
        }
        return s;
      },
      [](double a, double b) { return a + b; });
  return 1.0 - 4.0 / 3.0 * std::numbers::pi * vs / w.cell.volume();
}

ContactCounts count_contacts(const World& w) {
  const Pairs& c = w.pairs;
  const Particles& p = w.particles;
  const std::size_t ng = std::max<std::size_t>(1, w.table.groups.size());
  ContactCounts out;
  out.by_group_pair.assign(ng * ng, 0);
  for (std::size_t q = 0; q < c.size(); ++q) {
    if (c.fn[q] <= 0) continue;
    ++out.contacts;
    out.sliding += c.sliding[q];
    std::size_t a = p.group[c.i[q]], b = p.group[c.j[q]];
    if (a > b) std::swap(a, b);
    if (a < ng && b < ng) ++out.by_group_pair[a * ng + b];
  }
  return out;
}

GroupContacts group_contacts(const World& w, int sand_group, int hydrate_group) {
  const Pairs& c = w.pairs;
  const Particles& p = w.particles;
  GroupContacts g;
  std::vector<std::uint8_t> touching(hydrate_group >= 0 ? p.size() : 0, 0);
  for (std::size_t k = 0; k < p.size(); ++k) {
    g.n_sand += p.group[k] == sand_group;
    g.n_hydrate += p.group[k] == hydrate_group;
  }
  for (std::size_t q = 0; q < c.size(); ++q) {
    if (c.fn[q] <= 0) continue;
    const int a = p.group[c.i[q]], b = p.group[c.j[q]];
    const bool sa = a == sand_group, sb = b == sand_group, ha = a == hydrate_group, hb = b == hydrate_group;
    if (sa && sb) ++g.sand_sand;
    else if ((sa && hb) || (ha && sb)) ++g.sand_hydrate;
    else if (ha && hb) ++g.hydrate_hydrate;
    if (ha && touching[c.i[q]] < 2) ++touching[c.i[q]];
    if (hb && touching[c.j[q]] < 2) ++touching[c.j[q]];
  }
  for (auto t : touching) g.hydrates_loaded += t >= 2;
  return g;
}

double unbalanced_force_ratio(const World& w) {
  const Pairs& c = w.pairs;
  const Particles& p = w.particles;
  struct Acc {
    double sum = 0;
    double n = 0;
  };
  const auto add = [](const Acc& a, const Acc& b) { return Acc{a.sum + b.sum, a.n + b.n}; };
  const Acc contact = parallel::reduce(
      c.size(), Acc{},
      [&](std::size_t b, std::size_t e) {
        Acc a;
        for (std::size_t q = b; q < e; ++q)
          if (c.fn[q] > 0 || held_apart(c, q)) {
            a.sum += c.force[q].norm();
            a.n += 1;
          }
        return a;
      },
      add);
  // Resultant contact force of each particle (the slots that carry force).
  const auto resultant_of = [&](std::size_t k, bool& touching) {
    Vec3 f = Vec3::Zero();
    for (Index s = c.offset[k]; s < c.offset[k + 1]; ++s) {
      const Index entry = c.incident[s];
      const Index q = entry & ~Pairs::j_side;
      if (c.fn[q] <= 0 && !held_apart(c, q)) continue;
      touching = true;
      if (entry & Pairs::j_side) f -= c.force[q];
      else f += c.force[q];
    }
    return f;
  };
  // Per body: a clump's members share one resultant (their bond forces are internal).
  const bool clumped = w.has_clumps();
  const Acc singles = parallel::reduce(
      p.size(), Acc{},
      [&](std::size_t b, std::size_t e) {
        Acc a;
        for (std::size_t k = b; k < e; ++k) {
          if (clumped && w.clump_of[k] >= 0) continue;
          bool touching = false;
          const Vec3 f = resultant_of(k, touching);
          if (touching) {
            a.sum += f.norm();
            a.n += 1;
          }
        }
        return a;
      },
      add);
  const Clumps& cl = w.clumps;
  const Acc bodies = parallel::reduce(
      cl.size(), Acc{},
      [&](std::size_t b, std::size_t e) {
        Acc a;
        for (std::size_t k = b; k < e; ++k) {
          Vec3 f = Vec3::Zero();
          bool touching = false;
          for (Index m = cl.start[k]; m < cl.start[k + 1]; ++m) f += resultant_of(cl.member[m], touching);
          if (touching) {
            a.sum += f.norm();
            a.n += 1;
          }
        }
        return a;
      },
      add);
  const Acc resultant = add(singles, bodies);
  if (contact.n == 0 || contact.sum == 0) return 0.0;
  return (resultant.sum / resultant.n) / (contact.sum / contact.n);
}

double kinetic_energy(const World& w) {
  const Particles& p = w.particles;
  const bool rot = p.has_rotation();
  return parallel::reduce(
      p.size(), 0.0,
      [&](std::size_t b, std::size_t e) {
        double s = 0;
        for (std::size_t k = b; k < e; ++k) {
          s += 0.5 * p.mass[k] * p.v[k].squaredNorm();
          if (rot) s += 0.5 * 0.4 * p.mass[k] * p.radius[k] * p.radius[k] * p.omega[k].squaredNorm();
        }
        return s;
      },
      [](double a, double b) { return a + b; });
}

}  // namespace hydem
