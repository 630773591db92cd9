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
  // stage's parallel regions [s] (a fused region's split by the stages' shares).
  const std::vector<std::vector<double>>& stage_thread_busy_seconds() const { return busy_; }
  void reset_timers();

  GuardSettings guards;
  // Run consecutive particle stages in one parallel region (ParticleStage).
  // Off only to compare against (tests, timing): the bits are the same either way.
  bool fuse_per_particle = true;
  // Deepest overlap met by the watchdog's checks since this pipeline was built.
  DeepestOverlap deepest_seen;

 private:
  // Runs particle stage k and the particle stages that follow it without a guard between
  // them in one parallel region; returns the index after them.
  // With check_forces, the force phase's finite-force guard is checked in its units, and
  // the integrate phase's guard too when the run ends that phase (unit_bad_*).
  std::size_t run_fused(World& w, std::size_t k, bool check_forces);
  // Adds the busy time of stages [k, end) since busy_before_ (fused: by their shares).
  void add_busy(std::size_t k, std::size_t end, bool fused);

  std::vector<std::unique_ptr<Stage>> stages_;
  std::vector<ParticleStage*> particle_stages_;  // per stage: itself if a ParticleStage
  std::vector<double> seconds_;
  double guard_seconds_ = 0;
  std::vector<double> fused_share_;  // per fused stage: its time on the first unit
  std::vector<std::size_t> unit_bad_force_, unit_bad_motion_;  // per unit: first bad particle
  std::vector<std::vector<double>> busy_;
  std::vector<double> busy_before_, busy_after_;  // snapshots around a stage
  std::vector<std::string> setup_effects_;
};

}  // namespace hydem
