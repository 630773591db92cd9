// Rotation lock (paper 3.3.5, "omega = 0"): the spheres of the named groups translate
// only. Runs after `rotation` in the integrate phase and sets their spin to exactly zero
// every step, so the contact kernel sees no spin for them.
#pragma once
#include <string>
#include <vector>

#include "core/stage.hpp"
#include "core/types.hpp"

namespace hydem {

class RotationLock final : public Stage {
 public:
  explicit RotationLock(std::vector<std::string> groups) : group_names_(std::move(groups)) {}
  std::string name() const override { return "rotation_lock"; }
  Phase phase() const override { return Phase::integrate; }
  void setup(World& w) override;
  void run(World& w) override;
  const std::vector<Index>& locked() const { return locked_; }

 private:
  std::vector<std::string> group_names_;
  std::vector<Index> locked_;  // particle ids, ascending
};

}  // namespace hydem
