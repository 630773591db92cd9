// Energy ledger (the `energy_ledger` effect): the work the cell deformation puts into the
// contacts, and where it goes. With W the boundary work, E_el the elastic energy stored in
// the contacts, K the kinetic energy and D_f, D_d the friction and damping dissipation,
//     W = (E_el + K) - (E_el + K)_start + D_f + D_d + residual,
// and the residual measures how well the discrete scheme conserves energy.
//  * W: per step, sum over touching pairs of force_i . (F - I) d, with F = H_new H_old^-1
//    the step's affine map (the fluctuating part of the motion does work on the
//    particles, which shows up in K);
//  * E_el: Hertz 2/5 F_n delta plus the Mindlin spring |F_t|^2 / (2 k_t), plus what the
//    springs of other contact effects hold (rolling resistance, bonds: effect_elastic);
//  * K: 1/2 m v(n-1/2).v(n+1/2) (and the spin analogue) with the inertial (scaled) mass:
//    the leapfrog's own energy at whole steps;
//  * D_f: per sliding contact (|F_t trial| - mu F_n) mu F_n / k_t, plus what other contact
//    effects lose at their caps and in their viscous parts (booked per pair, like it);
//  * D_d: the work of the local-damping force over the step's mid-step velocity;
//  * D_v: what the contact dashpots dissipate (contact_damping): per pair, their force
//    over the mean of the relative velocities before and after the step (the leapfrog's
//    own energy, as for D_d);
//  * clumps: K and D_d of a clump from its centre velocity and angular momentum (members
//    are skipped), and W moves each branch with the affine map of the bodies' centres:
//    a member's arm is rigid (the clumps effect undoes the cell's stretch of it), so
//    its share of the affine move does no work;
//  * S: the incremental Mindlin spring is not derived from a potential: when k_t changes
//    with the overlap, or the contact plane turns, |F_t|^2/(2 k_t) changes without work,
//    and a separating contact drops its spring. S books those changes, so that
//    W = dE_el + dK + D_f + D_d + D_v - S + residual; the residual is then the scheme's own error.
//  * the split (records only): K and D_d of the grains (sand and clumps) and of the
//    hydrates, translation and spin apart, to see which motion the damping takes.
#pragma once
#include <array>
#include <string>
#include <vector>

#include "core/types.hpp"

namespace hydem {

// The parts of K and D_d the ledger books apart, in this order.
enum LedgerPart { sand_translation, sand_spin, hydrate_translation, hydrate_spin, ledger_parts };
inline const std::array<std::string, ledger_parts> ledger_part_names = {"sand_translation", "sand_spin",
                                                                        "hydrate_translation", "hydrate_spin"};

struct EnergyLedger {
  bool active = false;   // set by the effect; nothing below is touched otherwise
  bool started = false;  // the first step of a run fixes the starting energy
  double boundary_work = 0;         // [J], accumulated
  double friction_dissipation = 0;  // [J], accumulated
  double spring_change = 0;         // [J], accumulated (see below)
  double damping_dissipation = 0;   // [J], accumulated
  bool books_viscous = false;       // contact_damping is declared: D_v has a column
  double viscous_dissipation = 0;   // D_v [J], accumulated
  double start_energy = 0;          // E_el + K at the first step [J]
  std::array<double, ledger_parts> damping_split{};  // D_d by part [J], accumulated
  // Values of the last step (for records).
  double elastic = 0, kinetic = 0, residual = 0;
  std::array<double, ledger_parts> kinetic_split{};  // K by part [J]
  Mat3 H_prev = Mat3::Identity();

  // Per-step scratch, sized only while active. The contact kernel writes the per-pair
  // entries first; a contact effect that runs after it in the force phase adds its own.
  std::vector<double> friction_loss;  // per pair: energy lost to sliding this step [J]
  std::vector<double> pair_spring_change;  // per pair: change of spring energy not done by work [J]
  std::vector<double> viscous_loss;   // per pair: the dashpots' force . relative velocity before the step x dt [J]
  Vec3Array dashpot_force;            // per pair: the dashpots' force on i this step [N]
  double effect_elastic = 0;  // elastic energy the other contact effects' springs hold this step, each adding its own [J]
  Vec3Array damping_force;            // per particle: local-damping force this step [N]
  Vec3Array damping_torque;           // per particle: local-damping torque this step [N m]
  Vec3Array clump_damping_force;      // per clump: damping force on the centre this step [N]
  Vec3Array clump_damping_torque;     // per clump: damping torque this step [N m]

  void reset_accumulators() {
    started = false;
    boundary_work = friction_dissipation = damping_dissipation = viscous_dissipation = spring_change = start_energy = 0;
    elastic = kinetic = residual = 0;
    damping_split.fill(0);
    kinetic_split.fill(0);
  }
};

}  // namespace hydem
