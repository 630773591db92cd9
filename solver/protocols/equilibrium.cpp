#include "protocols/equilibrium.hpp"

#include <algorithm>
#include <cmath>

#include "core/world.hpp"
#include "observables/sample_state.hpp"
#include "observables/stress.hpp"

namespace hydem {

EquilibriumCheck check_equilibrium(const World& w, const std::array<bool, 3>& axes, const Vec3& target,
                                   const EquilibriumRule& rule) {
  EquilibriumCheck c;
  c.sigma = love_weber_stress(w).sigma;
  for (int k = 0; k < 3; ++k)
    if (axes[k]) c.worst_stress_error = std::max(c.worst_stress_error, std::abs(c.sigma(k, k) - target[k]) / target[k]);
  c.unbalanced_ratio = unbalanced_force_ratio(w);
  c.stress_ok = c.worst_stress_error < rule.stress_tolerance;
  c.unbalanced_ok = c.unbalanced_ratio < rule.unbalanced;
  return c;
}

}  // namespace hydem
