// Leapfrog translation of the fluctuating motion: v' += dt F / m_inertial; x += v' dt.
#pragma once
#include "core/stage.hpp"

namespace hydem {

class Translation final : public ParticleStage {
 public:
  std::string name() const override { return "translation"; }
  Phase phase() const override { return Phase::integrate; }
  void run_particles(World& w, std::size_t begin, std::size_t end) override;
};

}  // namespace hydem
