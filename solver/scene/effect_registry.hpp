// THE table of effects. One row per effect: its name, the phase it runs in ("setup" for
// effects that only configure the world), what it requires, what it allocates, and how
// it is made from its parameters. Assembly builds only the declared effects, in table
// order within each phase, and allocates only what they need.
#pragma once
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "core/pipeline.hpp"
#include "laws/contact_law.hpp"
#include "scene/params.hpp"

namespace hydem {

struct World;
struct Scene;

struct EffectRow {
  const char* name;
  const char* phase;
  std::vector<const char*> requires_effects;
  const char* allocates;  // human-readable, for `hydem effects` and docs
  const char* summary;
  // Reads parameters (every key must be read, or finish() rejects it) and returns the
  // stage, or nullptr for setup-only effects (which act on the world's materials or on the
  // declared contact law right away; assembly hands the law to the stages that use it).
  std::function<std::unique_ptr<Stage>(Params&, World&, ContactLaw&)> make;
};

const std::vector<EffectRow>& effect_table();
const EffectRow* find_effect(const std::string& name);

struct AssembleOptions {
  // Continuing a run from its own checkpoint: keep the stored dt and the cell's
  // current L; effects do not re-apply their initial conditions.
  bool resume = false;
};

// Validates the declared set (requirements), allocates the world's arrays the effects need,
// applies setup effects, chooses dt and returns the pipeline (already set up).
Pipeline assemble(const Scene& scene, World& w, const AssembleOptions& opt = {});

}  // namespace hydem
