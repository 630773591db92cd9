// Rigid-body motion of clumps (paper 3.3.4). Per step, in the integrate phase before
// translation: gather member forces and torques onto each clump in ascending member
// order; apply local damping to the clump's force and torque (members are skipped by
// the particle damping); leapfrog the centre (V, X) and the angular momentum L in the
// space frame; turn the orientation by exp(omega dt), omega = R I^-1 R^T L taken at the
// half-turned body (explicit midpoint: second order, L exact without torque); place the
// members rigidly (positions, velocities, spins). Translation and rotation skip members.
#pragma once
#include "core/stage.hpp"
#include "core/types.hpp"

namespace hydem {

class ClumpDynamics final : public Stage {
 public:
  std::string name() const override { return "clumps"; }
  Phase phase() const override { return Phase::integrate; }
  void setup(World& w) override;
  void run(World& w) override;
  // The scene's local-damping coefficient, which a rigid body applies to its gathered
  // force and torque (set at assembly; 0 without local_damping).
  void set_local_damping(double coefficient, bool damps_rotation = true) {
    local_damping_ = coefficient;
    rotational_damping_ = damps_rotation ? coefficient : 0.0;
  }

 private:
  double local_damping_ = 0;
  double rotational_damping_ = 0;  // the coefficient on the torque (0: translation only)
};

}  // namespace hydem
