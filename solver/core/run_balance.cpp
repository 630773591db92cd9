#include "core/run_balance.hpp"

#include <algorithm>
#include <cmath>

namespace hydem::parallel {

std::vector<std::size_t> RunBalance::cuts(std::size_t n, std::size_t grain, std::size_t runs) {
  if (runs == 0) runs = 1;
  if (grain == 0) grain = 1;
  if (share.size() != runs) share.assign(runs, 1.0 / double(runs));
  std::vector<std::size_t> cut(runs + 1, 0);
  cut[runs] = n;
  double run_up = 0;
  for (std::size_t p = 1; p < runs; ++p) {
    run_up += share[p - 1];
    const double at = std::round(run_up * double(n) / double(grain)) * double(grain);
    const std::size_t c = at <= 0 ? 0 : std::min(n, static_cast<std::size_t>(at));
    cut[p] = std::max(cut[p - 1], c);
  }
  return cut;
}

void RunBalance::learn(const std::vector<std::size_t>& cut, const std::vector<double>& seconds) {
  const std::size_t runs = share.size();
  if (cut.size() != runs + 1 || seconds.size() != runs || runs < 2) return;
  // Shares that would have given equal times: proportional to items per second.
  std::vector<double> speed(runs);
  double total = 0;
  for (std::size_t p = 0; p < runs; ++p) {
    const std::size_t items = cut[p + 1] - cut[p];
    // A run without items or time says nothing about its thread's speed.
    if (items == 0 || !(seconds[p] > 0) || !std::isfinite(seconds[p])) return;
    speed[p] = double(items) / seconds[p];
    total += speed[p];
  }
  double sum = 0;
  for (std::size_t p = 0; p < runs; ++p) {
    const double target = speed[p] / total;
    const double step = std::clamp(gain * (target - share[p]), -limit * share[p], limit * share[p]);
    share[p] += step;
    sum += share[p];
  }
  for (double& s : share) s /= sum;
}

}  // namespace hydem::parallel
