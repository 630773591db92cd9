// Progress line on stderr for runs longer than a few seconds: fraction done, step rate
// and ETA, refreshed at most every `interval` seconds. Silent when quiet.
#pragma once
#include <chrono>
#include <string>

namespace hydem {

class Progress {
 public:
  Progress(std::string label, bool quiet, double delay = 3.0, double interval = 2.0);
  // fraction in [0, 1]; `detail` is appended (e.g. "eps_a 1.2 %").
  void update(double fraction, std::uint64_t steps, const std::string& detail = "");
  void done();

 private:
  using clock = std::chrono::steady_clock;
  std::string label_;
  bool quiet_;
  double delay_, interval_;
  clock::time_point start_, last_;
  bool shown_ = false;
};

}  // namespace hydem
