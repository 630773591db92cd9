// Leapfrog rotation of spheres: omega += dt T / I_inertial (I = 2/5 m r^2). Allocates
// the spin, torque and inertia arrays; without it the contact kernel computes no torque.
#pragma once
#include "core/stage.hpp"

namespace hydem {

class Rotation final : public ParticleStage {
 public:
  std::string name() const override { return "rotation"; }
  Phase phase() const override { return Phase::integrate; }
  void run_particles(World& w, std::size_t begin, std::size_t end) override;
};

}  // namespace hydem
