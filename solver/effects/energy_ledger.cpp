#include "effects/energy_ledger.hpp"

#include <array>
#include <cmath>

#include "core/error.hpp"
#include "core/parallel.hpp"
#include "core/world.hpp"
#include "effects/contact_damping.hpp"
#include "effects/contact_forces.hpp"

namespace hydem {
namespace {
const auto plus = [](double a, double b) { return a + b; };

struct KD {
  double k = 0, d = 0;  // kinetic energy at the whole step, damping work of the step
  std::array<double, ledger_parts> ks{}, ds{};  // the same by part (LedgerPart)
  void add_translation(bool hydrate, double kinetic, double damping) {
    const int part = hydrate ? hydrate_translation : sand_translation;
    k += kinetic, d += damping, ks[part] += kinetic, ds[part] += damping;
  }
  void add_spin(bool hydrate, double kinetic, double damping) {
    const int part = hydrate ? hydrate_spin : sand_spin;
    k += kinetic, d += damping, ks[part] += kinetic, ds[part] += damping;
  }
};

KD sum(const KD& a, const KD& b) {
  KD s{a.k + b.k, a.d + b.d, {}, {}};
  for (int m = 0; m < ledger_parts; ++m) s.ks[m] = a.ks[m] + b.ks[m], s.ds[m] = a.ds[m] + b.ds[m];
  return s;
}

// Rigid clumps: K = 1/2 M V0.V1 + 1/2 L0.(I_s^-1 L1) with the space-frame inverse inertia
// of the current orientation (the leapfrog's energy at the whole step, as for spheres);
// damping work over the mid-step velocities.
KD clump_kinetic_and_damping(const World& w) {
  const Clumps& c = w.clumps;
  const EnergyLedger& L = w.ledger;
  if (c.empty()) return {};
  const double dt = w.dt;
  return parallel::reduce(
      c.size(), KD{},
      [&](std::size_t b, std::size_t e) {
        KD s;
        for (std::size_t k = b; k < e; ++k) {
          const Vec3& V1 = c.V[k];
          const Vec3 V0 = V1 - (dt * c.inv_mass[k]) * c.F[k];
          const Vec3& L1 = c.L[k];
          const Vec3 L0 = L1 - dt * c.T[k];
          const Mat3 R = c.q[k].toRotationMatrix();
          const Vec3 w0 = R * c.inv_inertia[k].cwiseProduct(R.transpose() * L0);
          const Vec3 w1 = R * c.inv_inertia[k].cwiseProduct(R.transpose() * L1);
          // clumps are sand grains
          s.add_translation(false, 0.5 / c.inv_mass[k] * V0.dot(V1), -0.5 * dt * L.clump_damping_force[k].dot(V0 + V1));
          s.add_spin(false, 0.5 * L0.dot(w1), -0.5 * dt * L.clump_damping_torque[k].dot(w0 + w1));
        }
        return s;
      },
      sum);
}
}  // namespace

double contact_elastic_energy(const World& w, bool friction, const std::vector<hertz_mindlin::PairConstants>& table) {
  const Pairs& c = w.pairs;
  const Particles& p = w.particles;
  const std::size_t n_mat = w.table.materials.size();
  const bool tangential = friction && c.ft.size() == c.size();
  return parallel::reduce(
      c.size(), 0.0,
      [&](std::size_t b, std::size_t e) {
        double s = 0;
        for (std::size_t q = b; q < e; ++q) {
          if (c.fn[q] <= 0) continue;
          const Index i = c.i[q], j = c.j[q];
          const double ri = p.radius[i], rj = p.radius[j];
          const double overlap = hertz_mindlin::overlap(ri, rj, c.branch[q].norm());
          s += hertz_mindlin::normal_energy(c.fn[q], overlap);
          if (tangential) {
            const auto& pc = table[p.material[i] * n_mat + p.material[j]];
            const double kt = hertz_mindlin::tangential_stiffness(
                pc, hertz_mindlin::contact_radius(hertz_mindlin::effective_radius(ri, rj), overlap));
            if (kt > 0) s += hertz_mindlin::tangential_energy(c.ft[q].squaredNorm(), kt);
          }
        }
        return s;
      },
      plus);
}

void EnergyAccounting::setup(World& w) {
  table_ = ContactForces::pair_table(w);
  EnergyLedger& L = w.ledger;
  L.clump_damping_force.assign(w.clumps.size(), Vec3::Zero());
  L.clump_damping_torque.assign(w.clumps.size(), Vec3::Zero());
  L.active = true;
  if (!w.resumed) L.reset_accumulators();
  L.H_prev = w.cell.H;
}

void EnergyAccounting::run(World& w) {
  EnergyLedger& L = w.ledger;
  const Particles& p = w.particles;
  const Pairs& c = w.pairs;
  const double dt = w.dt;
  const bool rot = p.has_rotation();
  const bool damped = L.damping_force.size() == p.size();
  const bool spin_damped = rot && L.damping_torque.size() == p.size();
  const std::int32_t* const body = w.has_clumps() ? w.clump_of.data() : nullptr;  // members: booked per clump
  const int hydrate_group = w.table.group_index("hydrate");  // -1: none, everything is sand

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
  const double viscous = L.books_viscous ? dashpot_dissipation_of_step(w) : 0.0;
  std::fill(L.viscous_loss.begin(), L.viscous_loss.end(), 0.0);
  std::fill(L.dashpot_force.begin(), L.dashpot_force.end(), Vec3::Zero());

  // Kinetic energy at the whole step and the damping work, from the velocities before
  // (recovered from the step's total force) and after the leapfrog update.
  const KD kd_particles = parallel::reduce(
      p.size(), KD{},
      [&](std::size_t b, std::size_t e) {
        KD s;
        for (std::size_t k = b; k < e; ++k) {
          if (body && body[k] >= 0) continue;
          const bool hydrate = p.group[k] == hydrate_group;
          const Vec3& v1 = p.v[k];
          const Vec3 v0 = v1 - (dt * p.inv_mass[k]) * p.f[k];
          s.add_translation(hydrate, 0.5 / p.inv_mass[k] * v0.dot(v1),
                            damped ? -0.5 * dt * L.damping_force[k].dot(v0 + v1) : 0.0);
          if (rot && p.omega[k].squaredNorm() > 0) {  // exactly 0: locked (or at rest)
            const Vec3& w1 = p.omega[k];
            const Vec3 w0 = w1 - (dt * p.inv_inertia[k]) * p.torque[k];
            s.add_spin(hydrate, 0.5 / p.inv_inertia[k] * w0.dot(w1),
                       spin_damped ? -0.5 * dt * L.damping_torque[k].dot(w0 + w1) : 0.0);
          }
        }
        return s;
      },
      sum);
  const KD kd = sum(kd_particles, clump_kinetic_and_damping(w));

  const double elastic = contact_elastic_energy(w, friction_, table_) + L.effect_elastic;
  L.effect_elastic = 0;  // each contact effect adds its springs' again at the next step
  if (!L.started) {
    L.started = true;
    L.start_energy = elastic + kd.k;
  } else {
    L.friction_dissipation += friction;
    L.damping_dissipation += kd.d;
    L.viscous_dissipation += viscous;
    for (int m = 0; m < ledger_parts; ++m) L.damping_split[m] += kd.ds[m];
    L.spring_change += spring;
  }
  L.elastic = elastic;
  L.kinetic = kd.k;
  L.kinetic_split = kd.ks;
  L.residual = L.boundary_work - (elastic + kd.k - L.start_energy) - L.friction_dissipation - L.damping_dissipation -
               L.viscous_dissipation + L.spring_change;

  // This step's affine move of every branch vector, against the contact force.
  // A clump member's branch is carried by its clump's centre: its rigid arm does no work.
  const Mat3 M = w.cell.H * L.H_prev.inverse() - Mat3::Identity();
  const World::Carriers carriers = w.carriers();
  L.boundary_work += parallel::reduce(
      c.size(), 0.0,
      [&](std::size_t b, std::size_t e) {
        double s = 0;
        for (std::size_t q = b; q < e; ++q) {
          if (c.fn[q] <= 0 && !held_apart(c, q)) continue;
          s += c.force[q].dot(M * carried_branch(c.branch[q], c.i[q], c.j[q], carriers.clump_of, carriers.arm));
        }
        return s;
      },
      plus);
  L.H_prev = w.cell.H;
}

}  // namespace hydem
