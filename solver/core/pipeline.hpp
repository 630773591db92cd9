// The assembled step: stages sorted by phase (registry order within a phase), each timed.
#pragma once
#include <chrono>
#include <memory>
#include <string>
#include <vector>

#include "core/guards.hpp"
#include "core/stage.hpp"

namespace hydem {

class Pipeline {
 public:
  void add(std::unique_ptr<Stage> s);
  // Effects that only configure the world at assembly (listed in describe()).
  void add_setup_effect(const std::string& name) { setup_effects_.push_back(name); }
  const std::vector<std::string>& setup_effects() const { return setup_effects_; }
  void setup(World& w);
  void step(World& w);

  // "neighbor:neighbor_list -> force:contact_forces -> ..."
  std::string describe() const;
  std::vector<std::string> stage_names() const;
  bool has(const std::string& name) const;
  Stage* find(const std::string& name) const;

  // Accumulated wall time per stage [s], same order as stage_names().
  const std::vector<double>& stage_seconds() const { return seconds_; }
  // Accumulated wall time of the guards' checks between stages [s].
  double guard_seconds() const { return guard_seconds_; }
  // With parallel::set_part_timing on: per stage, each thread's busy time inside the
  // stage's parallel regions [s].
  const std::vector<std::vector<double>>& stage_thread_busy_seconds() const { return busy_; }
  void reset_timers();

  GuardSettings guards;
  // Deepest overlap met by the watchdog's checks since this pipeline was built.
  DeepestOverlap deepest_seen;

 private:
  // Adds each thread's busy time since busy_before_ to stage m.
  void add_busy(std::size_t m);

  std::vector<std::unique_ptr<Stage>> stages_;
  std::vector<double> seconds_;
  double guard_seconds_ = 0;
  std::vector<std::vector<double>> busy_;
  std::vector<double> busy_before_, busy_after_;  // snapshots around a stage
  std::vector<std::string> setup_effects_;
};

}  // namespace hydem
