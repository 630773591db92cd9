#include "stepping/stiffness_time_step.hpp"

#include <algorithm>
#include <cmath>

#include "core/parallel.hpp"
#include "core/pipeline.hpp"
#include "core/world.hpp"
#include "effects/contact_damping.hpp"
#include "effects/contact_forces.hpp"
#include "laws/hertz_mindlin.hpp"
#include "laws/viscous_dashpot.hpp"

namespace hydem {
namespace {

// The time sqrt(m / k) of a particle, shrunk by its dashpots' stability factor.
double damped_time(double inv_mass, double k, double c) {
  const double t = std::sqrt(1.0 / (inv_mass * k));
  if (c == 0) return t;
  return t * viscous_dashpot::stable_step_factor(0.5 * c * std::sqrt(inv_mass / k));
}

struct Smallest {
  double t = StiffnessTimes::none;
  std::size_t particle = 0;
};

Smallest smaller(const Smallest& a, const Smallest& b) {
  return b.t < a.t || (b.t == a.t && b.particle < a.particle) ? b : a;
}

}  // namespace

std::vector<const PairStiffnessSource*> pair_stiffness_sources(const Pipeline& pipeline) {
  std::vector<const PairStiffnessSource*> sources;
  for (const auto& name : pipeline.stage_names())
    if (const PairStiffnessSource* s = pipeline.find(name)->pair_stiffness_source()) sources.push_back(s);
  return sources;
}

StiffnessTimes stiffness_times(const World& w, const Pipeline& pipeline) {
  return stiffness_times(w, contact_law_of(pipeline), pair_stiffness_sources(pipeline));
}

StiffnessTimes stiffness_times(const World& w, const ContactLaw& law,
                               const std::vector<const PairStiffnessSource*>& sources) {
  const bool friction = law.friction;
  const double zeta = law.dashpot_ratio;
  const Particles& p = w.particles;
  const Pairs& c = w.pairs;
  const std::size_t n_mat = w.table.materials.size();
  const std::vector<hertz_mindlin::PairConstants> table = ContactForces::pair_table(w);
  const bool spin = friction && p.has_rotation();

  const World::Carriers carriers = w.carriers();
  std::vector<PairStiffness> pair(c.size());
  parallel::for_range(c.size(), parallel::pair_grain, [&](std::size_t b, std::size_t e) {
    for (std::size_t q = b; q < e; ++q) {
      const Index i = c.i[q], j = c.j[q];
      const Vec3 d = branch_of_slot(w, q);
      const double ri = p.radius[i], rj = p.radius[j];
      const double overlap = hertz_mindlin::overlap(ri, rj, d.norm());
      if (!(overlap > 0)) {
        pair[q] = {};
        for (const PairStiffnessSource* source : sources) source->add_pair_stiffness(w, q, overlap, pair[q]);
        continue;
      }
      const auto& pc = table[p.material[i] * n_mat + p.material[j]];
      const hertz_mindlin::Normal hz = hertz_mindlin::normal(pc, hertz_mindlin::effective_radius(ri, rj), overlap);
      const double kt = spin ? hertz_mindlin::tangential_stiffness(pc, hz.a) : 0.0;
      const double li = hertz_mindlin::lever(ri, overlap), lj = hertz_mindlin::lever(rj, overlap);
      pair[q] = {hz.kn, kt * li * li, kt * lj * lj};
      if (zeta > 0) {
        const double m_star = dashpot_mass(w, carriers, i, j);
        const double ct = spin && law.dashpot_tangential ? viscous_dashpot::coefficient(zeta, m_star, kt) : 0.0;
        pair[q].cn = viscous_dashpot::coefficient(zeta, m_star, hz.kn);
        pair[q].ct_li2 = ct * li * li;
        pair[q].ct_lj2 = ct * lj * lj;
      }
      for (const PairStiffnessSource* source : sources) source->add_pair_stiffness(w, q, overlap, pair[q]);
    }
  });

  // Each particle sums its own slots in ascending order; min is exact in any grouping.
  struct Both {
    Smallest tr, rot;
  };
  const Both both = parallel::reduce_exact_over_particles(
      p.size(), Both{},
      [&](std::size_t b, std::size_t e) {
        Both out;
        for (std::size_t k = b; k < e; ++k) {
          double kn = 0, ktl2 = 0, cn = 0, ctl2 = 0;
          for (Index s = c.offset[k]; s < c.offset[k + 1]; ++s) {
            const Index entry = c.incident[s];
            const PairStiffness& ps = pair[entry & ~Pairs::j_side];
            const bool j_side = entry & Pairs::j_side;
            kn += ps.kn;
            ktl2 += j_side ? ps.kt_lj2 : ps.kt_li2;
            cn += ps.cn;
            ctl2 += j_side ? ps.ct_lj2 : ps.ct_li2;
          }
          if (kn > 0) out.tr = smaller(out.tr, {damped_time(p.inv_mass[k], kn, cn), k});
          if (ktl2 > 0) out.rot = smaller(out.rot, {damped_time(p.inv_inertia[k], ktl2, ctl2), k});
        }
        return out;
      },
      [](const Both& a, const Both& b) { return Both{smaller(a.tr, b.tr), smaller(a.rot, b.rot)}; });
  const Smallest& tr = both.tr;
  const Smallest& rot = both.rot;
  return {tr.t, rot.t, tr.particle, rot.particle};
}

double stiffness_time_step(const World& w, const ContactLaw& law, const std::vector<const PairStiffnessSource*>& sources,
                           const TimeStepSettings& s) {
  const double cap = choose_time_step(w, s);  // max_rayleigh x the Rayleigh time
  return std::min(cap, s.safety * stiffness_times(w, law, sources).smallest());
}

void StiffnessTimeStep::run(World& w) {
  if ((w.step + 1) % static_cast<std::uint64_t>(settings_.every) == 0)
    w.dt = stiffness_time_step(w, law_, sources_, settings_);
}

}  // namespace hydem
