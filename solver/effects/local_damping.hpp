// Local non-viscous (Cundall) damping: each force (and torque) component is reduced by
// c |F_k| in the direction of the fluctuating velocity (spin) component. Always the
// last force modifier; it acts on the fluctuating motion only. `acts_on: translation`
// leaves the torques alone, so spin is damped by nothing but the contacts.
#pragma once
#include "core/stage.hpp"

namespace hydem {

class LocalDamping final : public ParticleStage {
 public:
  explicit LocalDamping(double coefficient, bool damps_rotation = true)
      : c_(coefficient), damps_rotation_(damps_rotation) {}
  std::string name() const override { return "local_damping"; }
  Phase phase() const override { return Phase::post_force; }
  void prepare(World& w) override;
  void run_particles(World& w, std::size_t begin, std::size_t end) override;
  double coefficient() const { return c_; }
  bool damps_rotation() const { return damps_rotation_; }

 private:
  double c_;
  bool damps_rotation_;
};

}  // namespace hydem
