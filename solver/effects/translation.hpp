// Leapfrog translation of the fluctuating motion: v' += dt F / m_inertial; x += v' dt.
#pragma once
#include "core/stage.hpp"

namespace hydem {

class Translation final : public Stage {
 public:
  std::string name() const override { return "translation"; }
  Phase phase() const override { return Phase::integrate; }
  void run(World& w) override { run_per_particle(*this, w); }
  bool per_particle() const override { return true; }
  void run_particles(World& w, std::size_t begin, std::size_t end) override;
};

}  // namespace hydem
