// Runs a simulation until a stop rule holds or a step budget is spent, recording a row
// every `record_every` steps and checking the rule every `check_every` steps.
#pragma once
#include <cstdint>
#include <functional>
#include <string>

#include "protocols/equilibrium.hpp"
#include "protocols/simulation.hpp"

namespace hydem {

struct StageLimits {
  std::uint64_t max_steps = 2000000;
  std::uint64_t check_every = 200;
  std::uint64_t record_every = 1000;
};

struct StageOutcome {
  bool converged = false;
  bool interrupted = false;
  std::uint64_t steps = 0;
  EquilibriumCheck last;
};

using RecordFn = std::function<void(const World&)>;
using ProgressFn = std::function<void(std::uint64_t steps, const EquilibriumCheck&)>;

StageOutcome run_to_equilibrium(Simulation& sim, const std::array<bool, 3>& axes, const Vec3& target,
                                const EquilibriumRule& rule, const StageLimits& limits, const RecordFn& record,
                                const ProgressFn& progress = {});

}  // namespace hydem
