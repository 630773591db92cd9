// Leapfrog rotation of spheres: omega += dt T / I_inertial (I = 2/5 m r^2). Allocates
// the spin, torque and inertia arrays; without it the contact kernel computes no torque.
#pragma once
#include "core/stage.hpp"

namespace hydem {

class Rotation final : public Stage {
 public:
  std::string name() const override { return "rotation"; }
  Phase phase() const override { return Phase::integrate; }
  void run(World& w) override { run_per_particle(*this, w); }
  bool per_particle() const override { return true; }
  void run_particles(World& w, std::size_t begin, std::size_t end) override;
};

}  // namespace hydem
