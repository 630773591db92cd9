// A stage is one piece of physics run once per step in a fixed phase order. The
// registry creates only the stages a scene declares.
#pragma once
#include <cstddef>
#include <string>

#include "core/pair_stiffness.hpp"

namespace hydem {

struct World;

// force: the pair loops, each writing its pairs' slots; gather: each particle sums its
// slots (after every pair loop, so that any of them may add to a pair's force or torque).
enum class Phase { neighbor = 0, force = 1, gather = 2, post_force = 3, integrate = 4, cell = 5 };

const char* phase_name(Phase p);

// What a force-phase pair loop after the contact kernel writes of the pair slots
// (loops/slot_loops.hpp runs such loops; assembly reads it to wire the readers).
struct PairSlotWrites {
  bool force = false;
  bool torque = false;
};

class Stage {
 public:
  virtual ~Stage() = default;
  virtual std::string name() const = 0;
  virtual Phase phase() const = 0;
  // Called once after the world is assembled (and again after a resume).
  virtual void setup(World&) {}
  virtual void run(World& w) = 0;
  // A force-phase pair loop's declaration; nothing for every other stage.
  virtual PairSlotWrites pair_slot_writes() const { return {}; }
  // The springs this stage adds to the pairs beyond the contact law (null: none).
  virtual const PairStiffnessSource* pair_stiffness_source() const { return nullptr; }
};

// A stage whose work is a part before the particles, then per-particle work for particle
// k that reads and writes only particle k's entries (plus state that nothing writes while
// the chunks run, such as the pair slots its own prepare() filled), run over the
// particles in parallel chunks.
class ParticleStage : public Stage {
 public:
  void run(World& w) final;
  // The part before the particles: serial (sizing arrays), or a parallel region of its
  // own over other items (the contact stage's pair loop, whose slots its gather reads).
  virtual void prepare(World&) {}
  virtual void run_particles(World& w, std::size_t begin, std::size_t end) = 0;
};

}  // namespace hydem
