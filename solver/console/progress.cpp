#include "console/progress.hpp"

#include <cstdint>
#include <cstdio>

namespace hydem {

Progress::Progress(std::string label, bool quiet, double delay, double interval)
    : label_(std::move(label)), quiet_(quiet), delay_(delay), interval_(interval), start_(clock::now()), last_(start_) {}

void Progress::update(double fraction, std::uint64_t steps, const std::string& detail) {
  if (quiet_) return;
  const auto now = clock::now();
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  if (elapsed < delay_ || std::chrono::duration<double>(now - last_).count() < interval_) return;
  last_ = now;
  shown_ = true;
  const double rate = elapsed > 0 ? static_cast<double>(steps) / elapsed : 0.0;
  const double eta = fraction > 0 ? elapsed * (1.0 - fraction) / fraction : 0.0;
  std::fprintf(stderr, "\r%s: %5.1f %%  %.0f steps/s  elapsed %.0f s  ETA %.0f s  %s   ", label_.c_str(),
               100.0 * fraction, rate, elapsed, eta, detail.c_str());
  std::fflush(stderr);
}

void Progress::done() {
  if (shown_ && !quiet_) std::fprintf(stderr, "\n");
}

}  // namespace hydem
