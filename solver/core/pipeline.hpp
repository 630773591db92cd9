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
  // The part of the above spent in a fused stage's prepare() (the contact stage's pair
  // loop, a region of its own), so that its balance can be told from the fused region's.
  const std::vector<double>& stage_prepare_seconds() const { return prepare_seconds_; }
  const std::vector<std::vector<double>>& stage_prepare_thread_busy_seconds() const { return prepare_busy_; }
  void reset_timers();

  GuardSettings guards;
  // Run consecutive particle stages in one parallel region (ParticleStage).
  // Off only to compare against (tests, timing): the bits are the same either way.
  bool fuse_per_particle = true;
  // Deepest overlap met by the watchdog's checks since this pipeline was built.
  DeepestOverlap deepest_seen;

 private:
  // Runs particle stage k and the particle stages that follow it in one parallel region;
  // returns the index after them. Their units check the guards the run passes or ends at
  // (unit_bad_*): the force phase's finite-force guard (fused_force_stage_) and the
  // integrate phase's finite-motion guard (fused_motion_stage_).
  std::size_t run_fused(World& w, std::size_t k);
  // Adds share of each thread's busy time since busy_before_ to stage m (and, for a
  // prepare(), to its prepare's too).
  void add_busy(std::size_t m, double share, bool prepare = false);

  std::vector<std::unique_ptr<Stage>> stages_;
  std::vector<ParticleStage*> particle_stages_;  // per stage: itself if a ParticleStage
  std::vector<double> seconds_;
  double guard_seconds_ = 0;
  std::vector<double> fused_share_;  // per fused stage: its time on this step's sampled unit
  std::vector<std::size_t> unit_bad_force_, unit_bad_motion_;  // per unit: first bad particle
  // The last run's stages whose guards it checked in its units, or guard_none.
  std::size_t fused_force_stage_ = guard_none, fused_motion_stage_ = guard_none;
  std::vector<std::vector<double>> busy_, prepare_busy_;
  std::vector<double> prepare_seconds_;
  std::vector<double> busy_before_, busy_after_;  // snapshots around a stage
  std::vector<std::string> setup_effects_;
};

}  // namespace hydem
