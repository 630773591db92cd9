// Viscous contact damping (`contact_damping`): a normal and, with coulomb_friction, a
// tangential dashpot on every touching pair (laws/viscous_dashpot.hpp has the law).
// A pair loop of the force phase after the contact kernel: it adds the dashpot's force
// to the pair's force slot and the torques of its tangential part to the torque slots,
// which the force_gather stage sums. The stiffness time step shrinks each particle's
// step by the dashpots' stability factor (stepping/stiffness_time_step.hpp). The energy
// ledger books what the dashpots dissipate (viscous_dissipation).
#pragma once
#include <vector>

#include "core/stage.hpp"
#include "core/world.hpp"
#include "laws/hertz_mindlin.hpp"

namespace hydem {

// m* = m_i m_j / (m_i + m_j) of a pair's dashpots, with the inertial (scaled) masses; a
// clump member oscillates with its clump's mass, not its sphere's (carriers: w.carriers(),
// taken once per pair loop).
inline double dashpot_mass(const World& w, const World::Carriers& carriers, Index i, Index j) {
  const auto inv = [&](Index k) {
    return carriers.clump_of && carriers.clump_of[k] >= 0 ? w.clumps.inv_mass[carriers.clump_of[k]]
                                                          : w.particles.inv_mass[k];
  };
  return 1.0 / (inv(i) + inv(j));
}

// What the dashpots took this step [J], as the leapfrog's energy counts it: their force
// over the mean of the relative velocities before and after the step's update (the run
// books the first half; this adds the second from the velocities the integrators left).
// The energy ledger calls it once per step.
double dashpot_dissipation_of_step(const World& w);

class ContactDamping final : public Stage {
 public:
  ContactDamping(double damping_ratio, bool tangential) : zeta_(damping_ratio), tangential_(tangential) {}
  std::string name() const override { return "contact_damping"; }
  Phase phase() const override { return Phase::force; }
  void setup(World& w) override;
  void run(World& w) override;
  PairSlotWrites pair_slot_writes() const override { return {.force = true, .torque = tangential_}; }

  // Sum over touching pairs of c_n d_k^4 / |d|^2 this step [N s m]: per unit volume, how
  // much the stress sigma_kk the dashpots carry changes with the strain rate along k at
  // once (the elastic part changes only as the strain accumulates). The stress servo adds
  // it to its stiffness, or it would overshoot on every step and ring.
  const Vec3& viscous_stiffness() const { return viscous_stiffness_; }

 private:
  double zeta_;
  bool tangential_;
  Vec3 viscous_stiffness_ = Vec3::Zero();
  std::vector<hertz_mindlin::PairConstants> table_;
};

}  // namespace hydem
