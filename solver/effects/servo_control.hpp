// Stress servo on the diagonal of L. For each controlled axis k the strain rate that
// would take `gain` x the stress error off in one step, capped at `max_strain_rate`:
// gain (sigma_kk - target) / (K_k dt) with K_k the cell's current affine stiffness
// (observables/stress). With contact dashpots, whose stress -eta_k L_kk (eta_k their
// viscous stiffness) answers the rate at once, (gain (sigma_kk - target) + eta_k L_kk) /
// (K_k dt + eta_k), L_kk the rate of the step before: the same law when eta_k = 0. Axes not controlled keep the L set by cell_deformation or a
// protocol. Soil sign: sigma above target makes the cell expand along k.
#pragma once
#include <array>

#include "core/stage.hpp"
#include "observables/stress.hpp"

namespace hydem {

class ContactDamping;

struct ServoSettings {
  std::array<bool, 3> controlled{false, false, false};
  Vec3 target = Vec3::Zero();  // [Pa], compression positive
  double gain = 0.2;           // fraction of the one-step correction applied
  double max_strain_rate = 10; // [1/s]
};

// Reads the contact kernel's stress sums of this step (or, for clumped scenes, the pair
// slots and clump arms of this step) and writes L, which the cell deformation after it
// applies.
class ServoControl final : public Stage {
 public:
  explicit ServoControl(const ServoSettings& s) : s_(s) {}
  std::string name() const override { return "servo_control"; }
  Phase phase() const override { return Phase::cell; }
  void run(World& w) override;
  // The contact kernel's stress sums, which assembly asks it to form (saves a pass over
  // all pairs); without them the servo takes the full pass.
  void read_stress_sums(const KernelStress* sums) { sums_ = sums; }
  // Contact dashpots: their stress answers the strain rate at once, so K_k dt gains their
  // viscous stiffness (effects/contact_damping.hpp).
  void read_dashpots(const ContactDamping* dashpots) { dashpots_ = dashpots; }

  ServoSettings& settings() { return s_; }
  const StressState& last_stress() const { return last_; }

 private:
  ServoSettings s_;
  StressState last_;
  const KernelStress* sums_ = nullptr;
  const ContactDamping* dashpots_ = nullptr;
};

}  // namespace hydem
