// Rolling resistance (`rolling_resistance`): an elastic-plastic spring against the
// relative rolling of two touching spheres, whose moment is capped at mu_r R* F_n — the
// EPSD type of Iwashita & Oda (1998) and Ai et al. (2011), as PFC's rrlinear and
// LIGGGHTS' epsd. Per touching pair and step:
//   theta = (omega_i - omega_j) dt without its twist part along n;
//   M <- M carried onto the new contact plane (projected, magnitude kept) - k_r theta,
//        k_r = 2.25 k_n mu_r^2 R*^2 (stiffness: normal, the default; Ai et al., LIGGGHTS
//        epsd2) or k_t R*^2 (stiffness: shear; Iwashita & Oda, PFC rrlinear), with k_n, k_t
//        the contact's Hertz-Mindlin stiffnesses at its current overlap;
//   |M| <= mu_r R* F_n, mu_r the smaller of the two materials' coefficients;
//   optionally a viscous moment -C_r omega_roll while the spring is below its cap,
//        C_r = 2 eta sqrt(I_r k_r), I_r = 1 / (1/(I_i + m_i r_i^2) + 1/(I_j + m_j r_j^2));
//   +M (+ the viscous moment) on i, the negative on j: added to the pair's torque slots,
//        which the force_gather stage sums with the contact torques.
// The spring and the stiffness it was stored with are the pair history field
// rolling_spring; the energy ledger books the spring's energy, its changes without work
// and what the cap and the viscous part dissipate.
#pragma once
#include <vector>

#include "core/stage.hpp"
#include "core/types.hpp"
#include "laws/hertz_mindlin.hpp"

namespace hydem {

struct RollingSettings {
  std::vector<double> coefficient;  // mu_r per material [-]
  double damping_ratio = 0;         // eta of the viscous part; 0 = none
  bool shear_stiffness = false;     // k_r = k_t R*^2 instead of 2.25 k_n mu_r^2 R*^2
};

class RollingResistance final : public Stage, public PairStiffnessSource {
 public:
  explicit RollingResistance(RollingSettings s) : s_(std::move(s)) {}
  std::string name() const override { return "rolling_resistance"; }
  Phase phase() const override { return Phase::force; }
  void setup(World& w) override;
  void run(World& w) override;  // the pair loop: every touching pair's spring and moment
  PairSlotWrites pair_slot_writes() const override { return {.force = false, .torque = true}; }
  // Each rolling spring stiffens both spheres' spin by the k_r it was last stored with.
  const PairStiffnessSource* pair_stiffness_source() const override { return this; }
  void add_pair_stiffness(const World& w, std::size_t q, double overlap, PairStiffness& k) const override;

 private:
  RollingSettings s_;
  std::vector<hertz_mindlin::PairConstants> table_;
  std::vector<double> mu_r_;  // per material pair: the smaller coefficient
};

}  // namespace hydem
