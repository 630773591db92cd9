#include "protocols/stage_runner.hpp"

#include "console/interrupt.hpp"

namespace hydem {

StageOutcome run_to_equilibrium(Simulation& sim, const std::array<bool, 3>& axes, const Vec3& target,
                                const EquilibriumRule& rule, const StageLimits& limits, const RecordFn& record,
                                const ProgressFn& progress) {
  StageOutcome out;
  int streak = 0;
  while (out.steps < limits.max_steps) {
    sim.pipeline.step(sim.world);
    ++out.steps;
    if (record && out.steps % limits.record_every == 0) record(sim.world);
    if (out.steps % limits.check_every == 0) {
      out.last = check_equilibrium(sim.world, axes, target, rule);
      streak = out.last.stress_ok && out.last.unbalanced_ok ? streak + 1 : 0;
      if (progress) progress(out.steps, out.last);
      if (streak >= rule.consecutive) {
        out.converged = true;
        break;
      }
      if (interrupt_requested()) {
        out.interrupted = true;
        break;
      }
    }
  }
  if (record && out.steps % limits.record_every != 0) record(sim.world);
  return out;
}

}  // namespace hydem
