// The gather half of contact_forces: each particle sums the force (and torque) of its
// pair slots in ascending slot order, so the sums are thread-count independent by
// construction; the thread that owns a range of particles walks the slots of its
// particles' pairs in that order (force_gather.cpp says how). It runs as its own stage,
// force_gather, after every force-phase pair loop (the contact kernel's, rolling
// resistance's), so those add to the pairs' slots and the particles' sums are formed
// once. Assembled whenever contact_forces is declared.
#pragma once
#include <cstddef>

#include "core/stage.hpp"

namespace hydem {

struct World;

void gather_pair_forces(World& w);
// Particles [b, e) only, after check_touching_listed.
void gather_pair_forces_of(World& w, std::size_t b, std::size_t e);
// Throws unless the contact kernel listed the touching slots at this step.
void check_touching_listed(const World& w);

class ForceGather final : public ParticleStage {
 public:
  std::string name() const override { return "force_gather"; }
  Phase phase() const override { return Phase::gather; }
  void prepare(World& w) override { check_touching_listed(w); }
  void run_particles(World& w, std::size_t b, std::size_t e) override { gather_pair_forces_of(w, b, e); }
};

}  // namespace hydem
