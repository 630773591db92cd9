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
  std::size_t run_fused(World& w, std::size_t k);

  std::vector<std::unique_ptr<Stage>> stages_;
  std::vector<ParticleStage*> particle_stages_;  // per stage: itself if a ParticleStage
  std::vector<double> seconds_;
  std::vector<double> fused_share_;  // per fused stage: its time on the first unit
  std::vector<std::string> setup_effects_;
};

}  // namespace hydem
