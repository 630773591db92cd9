#include "effects/servo_control.hpp"

#include <algorithm>

#include "core/world.hpp"
#include "effects/contact_damping.hpp"

namespace hydem {

void ServoControl::run(World& w) {
  last_ = stress_of_this_step(w, sums_);
  for (int k = 0; k < 3; ++k) {
    if (!s_.controlled[k]) continue;
    const double err = last_.sigma(k, k) - s_.target[k];
    const double K = last_.stiffness[k];
    // The dashpots' stress -eta L follows the rate at once: of the rate that takes gain x
    // the error off in one step, eta L_old / (K dt + eta) keeps what they already carry.
    const double eta = dashpots_ ? dashpots_->viscous_stiffness()[k] / w.cell.volume() : 0.0;
    double rate = K > 0 ? (s_.gain * err + eta * w.cell.L(k, k)) / (K * w.dt + eta)
                        : (err > 0 ? 1.0 : -1.0) * s_.max_strain_rate;
    rate = std::clamp(rate, -s_.max_strain_rate, s_.max_strain_rate);
    w.cell.L(k, k) = rate;
  }
}

}  // namespace hydem
