#include "effects/rolling_resistance.hpp"

#include <algorithm>
#include <cmath>

#include "core/parallel.hpp"
#include "core/world.hpp"
#include "effects/contact_forces.hpp"
#include "laws/coulomb_friction.hpp"
#include "loops/slot_loops.hpp"

namespace hydem {
namespace {

// Energy of a stored rolling spring: |M|^2 / (2 k_r), the stiffness it was stored with in w.
inline double spring_energy(const Vec4& s) {
  return s[3] > 0 ? hertz_mindlin::tangential_energy(s.head<3>().squaredNorm(), s[3]) : 0.0;
}

}  // namespace

void RollingResistance::setup(World& w) {
  table_ = ContactForces::pair_table(w);
  const std::size_t n_mat = w.table.materials.size();
  mu_r_.assign(n_mat * n_mat, 0.0);
  for (std::size_t a = 0; a < n_mat; ++a)
    for (std::size_t b = 0; b < n_mat; ++b) mu_r_[a * n_mat + b] = std::min(s_.coefficient[a], s_.coefficient[b]);
}

void RollingResistance::add_pair_stiffness(const World& w, std::size_t q, double overlap, PairStiffness& k) const {
  const Pairs& c = w.pairs;
  if (!(overlap > 0) || c.rolling_spring.size() != c.size()) return;
  const double kr = c.rolling_spring[q][3];
  k.kt_li2 += kr;
  k.kt_lj2 += kr;
}

void RollingResistance::run(World& w) {
  Pairs& c = w.pairs;
  const Particles& p = w.particles;
  const std::size_t m = c.size();
  // Sized here, not in setup: setup runs before the first neighbor build. Once sized,
  // the rebuilds carry it (a when_used history field).
  if (c.rolling_spring.size() != m) c.rolling_spring.assign(m, Vec4::Zero());
  const std::size_t n_mat = w.table.materials.size();
  const double dt = w.dt;
  const double eta = s_.damping_ratio;
  EnergyLedger& L = w.ledger;
  double* const loss = L.active && L.friction_loss.size() == m ? L.friction_loss.data() : nullptr;
  double* const change = L.active && L.pair_spring_change.size() == m ? L.pair_spring_change.data() : nullptr;
  loops::for_slot_ranges(w, pair_slot_writes(), [&](std::size_t b, std::size_t e) {
    for (std::size_t q = b; q < e; ++q) {
      Vec4& s = c.rolling_spring[q];
      // Apart pairs (most listed pairs in hydrate scenes) read only fn and the spring.
      const bool touching = c.fn[q] > 0;
      const double mu_r = touching ? mu_r_[p.material[c.i[q]] * n_mat + p.material[c.j[q]]] : 0.0;
      if (mu_r == 0) {  // apart, or no rolling resistance between these materials
        if (s[3] > 0) {  // the spring of a contact that opened goes, without work
          if (change) change[q] -= spring_energy(s);
          s.setZero();
        }
        continue;
      }
      const Index i = c.i[q], j = c.j[q];
      const Vec3& n = c.normal[q];  // this step's, written by the contact kernel
      const double ri = p.radius[i], rj = p.radius[j];
      const double r_star = hertz_mindlin::effective_radius(ri, rj);
      const double overlap = hertz_mindlin::overlap(ri, rj, c.branch[q].norm());
      const double k = s_.shear_stiffness ? hertz_mindlin::tangential_stiffness(
                                                  table_[p.material[i] * n_mat + p.material[j]],
                                                  hertz_mindlin::contact_radius(r_star, std::max(0.0, overlap)))
                                            : 2.25 * mu_r * mu_r * c.kn[q];  // k_n: the kernel's, this step
      const double kr = k * r_star * r_star;
      const Vec3 w_rel = p.omega[i] - p.omega[j];
      const Vec3 w_roll = w_rel - w_rel.dot(n) * n;
      const Vec3 carried = coulomb_friction::carry_projected<Vec3>(s.head<3>(), n);
      if (change) change[q] += hertz_mindlin::tangential_energy(carried.squaredNorm(), kr) - spring_energy(s);
      // The tangential spring's elastic-plastic update (coulomb_friction.hpp) in moments:
      // the moment on i resists i rolling over j, the rate -w_roll.
      const auto spring = coulomb_friction::increment_and_cap<Vec3>(carried, -w_roll, kr, dt, mu_r * r_star * c.fn[q]);
      const Vec3& moment = spring.ft;
      const bool capped = spring.sliding;
      double lost = spring.loss;
      s.head<3>() = moment;
      s[3] = kr;
      Vec3 total = moment;
      if (eta > 0 && !capped) {  // the viscous part, while the spring holds
        const double Ii = 1.0 / p.inv_inertia[i] + ri * ri / p.inv_mass[i];
        const double Ij = 1.0 / p.inv_inertia[j] + rj * rj / p.inv_mass[j];
        const double c_r = 2.0 * eta * std::sqrt(kr * Ii * Ij / (Ii + Ij));
        total -= c_r * w_roll;
        lost += c_r * w_roll.squaredNorm() * dt;
      }
      if (loss) loss[q] += lost;
      // The contact kernel wrote this step's torques into the slots; the gather sums them.
      c.torque_i[q] += total;
      c.torque_j[q] -= total;
    }
  });
  if (L.active)
    L.effect_elastic += parallel::reduce(
        m, 0.0,
        [&](std::size_t b, std::size_t e) {
          double sum = 0;
          for (std::size_t q = b; q < e; ++q) sum += spring_energy(c.rolling_spring[q]);
          return sum;
        },
        [](double a, double b) { return a + b; });
}

}  // namespace hydem
