#include "effects/servo_control.hpp"

#include <algorithm>

#include "core/world.hpp"

namespace hydem {

void ServoControl::run(World& w) {
  last_ = stress_of_this_step(w, sums_);
  for (int k = 0; k < 3; ++k) {
    if (!s_.controlled[k]) continue;
    const double err = last_.sigma(k, k) - s_.target[k];
    const double K = last_.stiffness[k];
    double rate = K > 0 ? s_.gain * err / (K * w.dt) : (err > 0 ? 1.0 : -1.0) * s_.max_strain_rate;
    rate = std::clamp(rate, -s_.max_strain_rate, s_.max_strain_rate);
    w.cell.L(k, k) = rate;
  }
}

}  // namespace hydem
