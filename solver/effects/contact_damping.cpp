#include "effects/contact_damping.hpp"

#include <cmath>

#include "core/parallel.hpp"
#include "core/world.hpp"
#include "effects/contact_forces.hpp"
#include "effects/contact_kinematics.hpp"
#include "laws/coulomb_friction.hpp"
#include "laws/viscous_dashpot.hpp"
#include "loops/slot_loops.hpp"

namespace hydem {

double dashpot_dissipation_of_step(const World& w) {
  const EnergyLedger& L = w.ledger;
  const Pairs& c = w.pairs;
  const Particles& p = w.particles;
  if (L.dashpot_force.size() != c.size()) return 0.0;
  const bool spin = p.has_rotation() && c.torque_i.size() == c.size();
  const double dt = w.dt;
  const World::Carriers carriers = w.carriers();
  return parallel::reduce(
      c.size(), 0.0,
      [&](std::size_t b, std::size_t e) {
        double s = 0;
        for (std::size_t q = b; q < e; ++q) {
          if (!(c.fn[q] > 0)) continue;
          const Index i = c.i[q], j = c.j[q];
          const Vec3& d = c.branch[q];
          const double dist = d.norm();
          const double overlap = hertz_mindlin::overlap(p.radius[i], p.radius[j], dist);
          const Vec3 v = contact_point_velocity(w, carriers, i, j, d, d / dist, hertz_mindlin::lever(p.radius[i], overlap),
                                           hertz_mindlin::lever(p.radius[j], overlap), spin);
          s += 0.5 * (L.viscous_loss[q] + dt * L.dashpot_force[q].dot(v));
        }
        return s;
      },
      [](double a, double b) { return a + b; });
}

void ContactDamping::setup(World& w) {
  table_ = ContactForces::pair_table(w);
  w.ledger.books_viscous = true;
}

void ContactDamping::run(World& w) {
  Pairs& c = w.pairs;
  const Particles& p = w.particles;
  const std::size_t m = c.size();
  const std::size_t n_mat = w.table.materials.size();
  const double dt = w.dt;
  const double zeta = zeta_;
  const bool tangential = tangential_;
  const bool spin = p.has_rotation() && c.torque_i.size() == m;
  const World::Carriers carriers = w.carriers();
  EnergyLedger& ledger = w.ledger;
  if (ledger.active && ledger.viscous_loss.size() != m) {
    ledger.viscous_loss.assign(m, 0.0);
    ledger.dashpot_force.assign(m, Vec3::Zero());
  }
  double* const loss = ledger.active ? ledger.viscous_loss.data() : nullptr;
  const auto pairs = [&](std::size_t b, std::size_t e) {
    Vec3 viscous = Vec3::Zero();
    for (std::size_t q = b; q < e; ++q) {
      const double fn = c.fn[q];
      if (!(fn > 0)) continue;  // apart: the gather skips the slot
      const Index i = c.i[q], j = c.j[q];
      const Vec3& d = c.branch[q];  // this step's, written by the contact kernel
      const double dist = d.norm();
      const Vec3 n = d / dist;
      const double ri = p.radius[i], rj = p.radius[j];
      const double overlap = hertz_mindlin::overlap(ri, rj, dist);
      const double m_star = dashpot_mass(w, carriers, i, j);
      const double li = hertz_mindlin::lever(ri, overlap), lj = hertz_mindlin::lever(rj, overlap);
      const Vec3 v = contact_point_velocity(w, carriers, i, j, d, n, li, lj, spin);
      const double vn = v.dot(n);
      const double cn = viscous_dashpot::coefficient(zeta, m_star, c.kn[q]);
      viscous += (cn / (dist * dist)) * d.array().square().square().matrix();
      const double fdn = viscous_dashpot::normal_force(cn, vn, fn);
      Vec3 force = fdn * n;
      if (tangential && !c.sliding[q]) {
        const auto& pc = table_[p.material[i] * n_mat + p.material[j]];
        const double kt = hertz_mindlin::tangential_stiffness(
            pc, hertz_mindlin::contact_radius(hertz_mindlin::effective_radius(ri, rj), overlap));
        const Vec3 vt = v - vn * n;
        const Vec3 fdt = viscous_dashpot::coefficient(zeta, m_star, kt) * vt;
        const double share = viscous_dashpot::tangential_share(c.ft[q], fdt, pc.friction * fn);
        force += share * fdt;
        if (spin) {
          const auto tq = coulomb_friction::torques<Vec3>(n, share * fdt, li, lj);
          c.torque_i[q] += tq.on_i;
          c.torque_j[q] += tq.on_j;
        }
      }
      c.force[q] += force;
      if (loss) {  // its work over the velocities before the step; the ledger adds the rest
        loss[q] = force.dot(v) * dt;
        ledger.dashpot_force[q] = force;
      }
    }
    return viscous;
  };
  viscous_stiffness_ = loops::reduce_over_slots(w, pair_slot_writes(), Vec3(Vec3::Zero()), pairs,
                                                     [](const Vec3& a, const Vec3& b) { return Vec3(a + b); });
}

}  // namespace hydem
