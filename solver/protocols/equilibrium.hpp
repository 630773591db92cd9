// The equilibrium stop rule (SPEC "Sand sample"): every controlled stress component
// within `stress_tolerance` (relative) of its target and the unbalanced-force ratio
// below `unbalanced`, at `consecutive` successive checks.
#pragma once
#include <array>

#include "core/types.hpp"

namespace hydem {

struct World;

struct EquilibriumRule {
  double stress_tolerance = 0.005;
  double unbalanced = 1e-3;
  int consecutive = 3;
};

struct EquilibriumCheck {
  bool stress_ok = false;
  bool unbalanced_ok = false;
  double worst_stress_error = 0;  // max relative |sigma_kk - target| / target
  double unbalanced_ratio = 0;
  Mat3 sigma = Mat3::Zero();
};

EquilibriumCheck check_equilibrium(const World& w, const std::array<bool, 3>& axes, const Vec3& target,
                                   const EquilibriumRule& rule);

}  // namespace hydem
