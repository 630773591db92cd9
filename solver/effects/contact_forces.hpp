// The one contact loop: geometry with periodic image shift -> Hertz normal force ->
// Mindlin tangential spring with Coulomb cap (when friction is declared) -> torques
// (when rotation is declared). Each pair writes only its own slot; particles then
// gather their slots in ascending order. As a particle stage, the pair loop is its
// prepare() (a parallel region of its own, over pairs) and the gather its per-particle
// part, so the pipeline runs the gather unit by unit in one region with the damping and
// integration that read the forces next.
#pragma once
#include <cstdint>
#include <vector>

#include "core/run_balance.hpp"
#include "core/stage.hpp"
#include "effects/hertz_mindlin.hpp"

namespace hydem {

struct World;

// What the contact stage learns from step to step to choose its loops and cuts; neither
// ever changes a result.
struct ContactCaches {
  // Per unit of parallel::particle_unit particles: 1 when more than an eighth of the
  // unit's incident entries touched at the last gather, which then sums them without
  // branches (effects/force_gather.cpp).
  std::vector<std::uint8_t> gather_dense;
  // Where the pair loop cuts the pairs into the threads' runs, learnt from their times
  // (core/run_balance.hpp).
  parallel::RunBalance pair_balance;
};

class ContactForces final : public ParticleStage {
 public:
  std::string name() const override { return "contact_forces"; }
  Phase phase() const override { return Phase::force; }
  void setup(World& w) override;
  void prepare(World& w) override;
  void run_particles(World& w, std::size_t begin, std::size_t end) override;

  // Exposed for tests: evaluate all pairs and gather, using the world's flags (with
  // caches of their own unless given).
  static void evaluate(World& w, const std::vector<hertz_mindlin::PairConstants>& table);
  static void evaluate(World& w, const std::vector<hertz_mindlin::PairConstants>& table, ContactCaches& caches);
  // The pair loop alone: every pair's slot, no gather.
  static void evaluate_pairs(World& w, const std::vector<hertz_mindlin::PairConstants>& table,
                             parallel::RunBalance& balance);
  static std::vector<hertz_mindlin::PairConstants> pair_table(const World& w);

 private:
  std::vector<hertz_mindlin::PairConstants> table_;
  ContactCaches caches_;
};

}  // namespace hydem
