#include "effects/energy_accounting.hpp"

#include <cmath>

#include "core/error.hpp"
#include "core/parallel.hpp"
#include "core/world.hpp"
#include "effects/contact_forces.hpp"

namespace hydem {
namespace {
const auto plus = [](double a, double b) { return a + b; };
}

double contact_elastic_energy(const World& w, const std::vector<hertz_mindlin::PairConstants>& table) {
  const Pairs& c = w.pairs;
  const Particles& p = w.particles;
  const std::size_t n_mat = w.table.materials.size();
  const bool tangential = w.friction && c.ft.size() == c.size();
  return parallel::reduce(
      c.size(), 0.0,
      [&](std::size_t b, std::size_t e) {
        double s = 0;
        for (std::size_t q = b; q < e; ++q) {
          if (c.fn[q] <= 0) continue;
          const Index i = c.i[q], j = c.j[q];
          const double ri = p.radius[i], rj = p.radius[j];
          const double overlap = ri + rj - c.branch[q].norm();
          s += 0.4 * c.fn[q] * overlap;  // Hertz: integral of (4/3) E* sqrt(R*) u^1.5 du
          if (tangential) {
            const double a = std::sqrt(ri * rj / (ri + rj) * overlap);
            const double kt = 8.0 * table[p.material[i] * n_mat + p.material[j]].g_star * a;
            if (kt > 0) s += 0.5 * c.ft[q].squaredNorm() / kt;
          }
        }
        return s;
      },
      plus);
}

void EnergyAccounting::setup(World& w) {
  if (w.has_clumps())
    throw Error(ExitCode::bad_input, "effects.energy_ledger: not available with clumps yet (rigid-body damping and "
                                     "kinetic energy are not booked); remove it from the scene");
  table_ = ContactForces::pair_table(w);
  EnergyLedger& L = w.ledger;
  L.active = true;
  if (!w.resumed) L.reset_accumulators();
  L.H_prev = w.cell.H;
}

void EnergyAccounting::run(World& w) {
  EnergyLedger& L = w.ledger;
  const Particles& p = w.particles;
  const Pairs& c = w.pairs;
  const double dt = w.dt;
  const bool rot = w.rotation && p.has_rotation();
  const bool damped = L.damping_force.size() == p.size();
  const bool spin_damped = rot && L.damping_torque.size() == p.size();

  // The kernel writes these per-pair entries only for the pairs concerned this step;
  // they are summed and cleared here.
  const auto take = [&](std::vector<double>& v) {
    if (v.size() != c.size()) return 0.0;
    const double s = parallel::reduce(
        v.size(), 0.0,
        [&](std::size_t b, std::size_t e) {
          double t = 0;
          for (std::size_t q = b; q < e; ++q) t += v[q];
          return t;
        },
        plus);
    std::fill(v.begin(), v.end(), 0.0);
    return s;
  };
  const double friction = take(L.friction_loss);
  const double spring = take(L.pair_spring_change);

  // Kinetic energy at the whole step and the damping work, from the velocities before
  // (recovered from the step's total force) and after the leapfrog update.
  struct KD {
    double k = 0, d = 0;
  };
  const KD kd = parallel::reduce(
      p.size(), KD{},
      [&](std::size_t b, std::size_t e) {
        KD s;
        for (std::size_t k = b; k < e; ++k) {
          const Vec3& v1 = p.v[k];
          const Vec3 v0 = v1 - (dt * p.inv_mass[k]) * p.f[k];
          s.k += 0.5 / p.inv_mass[k] * v0.dot(v1);
          if (damped) s.d -= 0.5 * dt * L.damping_force[k].dot(v0 + v1);
          if (rot && p.omega[k].squaredNorm() > 0) {  // exactly 0: locked (or at rest)
            const Vec3& w1 = p.omega[k];
            const Vec3 w0 = w1 - (dt * p.inv_inertia[k]) * p.torque[k];
            s.k += 0.5 / p.inv_inertia[k] * w0.dot(w1);
            if (spin_damped) s.d -= 0.5 * dt * L.damping_torque[k].dot(w0 + w1);
          }
        }
        return s;
      },
      [](const KD& a, const KD& b) { return KD{a.k + b.k, a.d + b.d}; });

  const double elastic = contact_elastic_energy(w, table_);
  if (!L.started) {
    L.started = true;
    L.start_energy = elastic + kd.k;
  } else {
    L.friction_dissipation += friction;
    L.damping_dissipation += kd.d;
    L.spring_change += spring;
  }
  L.elastic = elastic;
  L.kinetic = kd.k;
  L.residual = L.boundary_work - (elastic + kd.k - L.start_energy) - L.friction_dissipation - L.damping_dissipation +
               L.spring_change;

  // This step's affine move of every branch vector, against the contact force.
  const Mat3 M = w.cell.H * L.H_prev.inverse() - Mat3::Identity();
  L.boundary_work += parallel::reduce(
      c.size(), 0.0,
      [&](std::size_t b, std::size_t e) {
        double s = 0;
        for (std::size_t q = b; q < e; ++q)
          if (c.fn[q] > 0) s += c.force[q].dot(M * c.branch[q]);
        return s;
      },
      plus);
  L.H_prev = w.cell.H;
}

}  // namespace hydem
