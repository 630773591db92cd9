// Neighbor phase: rebuild the Verlet list when the displacement bound says so.
#pragma once
#include "core/stage.hpp"

namespace hydem {

class NeighborUpdate final : public Stage {
 public:
  explicit NeighborUpdate(double skin_factor) : skin_factor_(skin_factor) {}
  std::string name() const override { return "neighbor_list"; }
  Phase phase() const override { return Phase::neighbor; }
  void setup(World& w) override;
  void run(World& w) override;
  double skin_factor() const { return skin_factor_; }

 private:
  double skin_factor_;  // skin = factor * smallest radius
};

}  // namespace hydem
