#include "core/pipeline.hpp"

#include <algorithm>

#include "core/parallel.hpp"
#include "core/world.hpp"

namespace hydem {

const char* phase_name(Phase p) {
  switch (p) {
    case Phase::neighbor: return "neighbor";
    case Phase::force: return "force";
    case Phase::gather: return "gather";
    case Phase::post_force: return "post_force";
    case Phase::integrate: return "integrate";
    case Phase::cell: return "cell";
  }
  return "?";
}

void Pipeline::add(std::unique_ptr<Stage> s) {
  // Stable insertion by phase: registry order is kept within a phase.
  auto pos = std::upper_bound(stages_.begin(), stages_.end(), s->phase(),
                              [](Phase ph, const std::unique_ptr<Stage>& st) { return ph < st->phase(); });
  stages_.insert(pos, std::move(s));
  seconds_.assign(stages_.size(), 0.0);
  busy_.assign(stages_.size(), {});
}

void Pipeline::setup(World& w) {
  for (auto& s : stages_) s->setup(w);
}

namespace {
// A guard runs after the last stage of the gather (the particles' forces) and of the
// integrate phase.
bool guard_after(const std::vector<std::unique_ptr<Stage>>& stages, std::size_t k) {
  const bool phase_end = k + 1 == stages.size() || stages[k + 1]->phase() != stages[k]->phase();
  return phase_end && (stages[k]->phase() == Phase::gather || stages[k]->phase() == Phase::integrate);
}
}  // namespace

void Pipeline::step(World& w) {
  using clock = std::chrono::steady_clock;
  const bool part_timing = parallel::part_timing();
  const double dt = w.dt;  // the step's own: a stage may set the next step's (stiffness time step)
  const bool overlap_due = guards.every > 0 && w.step % static_cast<std::uint64_t>(guards.every) == 0;
  // The contact kernel forms the overlap check's answer on the steps it is due.
  if (guards.enabled && overlap_due) w.kernel_overlap.wanted_step = w.step;
  for (std::size_t k = 0; k < stages_.size(); ++k) {
    if (part_timing) parallel::part_busy_seconds(busy_before_);
    const auto t0 = clock::now();
    stages_[k]->run(w);
    seconds_[k] += std::chrono::duration<double>(clock::now() - t0).count();
    if (part_timing) add_busy(k);
    // Guards at the end of the gather and integrate phases, in this order: finite forces,
    // overlaps, finite motion.
    if (!guards.enabled || !guard_after(stages_, k)) continue;
    const auto g0 = clock::now();
    if (stages_[k]->phase() == Phase::gather) {
      check_forces_finite(w, stages_[k]->name());
      if (overlap_due) check_overlaps(w, guards, deepest_seen);
    } else {
      check_motion_finite(w, stages_[k]->name());
    }
    guard_seconds_ += std::chrono::duration<double>(clock::now() - g0).count();
  }
  w.time += dt;
  ++w.step;
}

void Pipeline::add_busy(std::size_t m) {
  parallel::part_busy_seconds(busy_after_);
  busy_[m].resize(busy_after_.size(), 0.0);
  for (std::size_t t = 0; t < busy_after_.size(); ++t) busy_[m][t] += busy_after_[t] - busy_before_[t];
}

std::string Pipeline::describe() const {
  std::string out;
  for (const auto& s : setup_effects_) {
    if (!out.empty()) out += " -> ";
    out += "setup:" + s;
  }
  for (const auto& s : stages_) {
    if (!out.empty()) out += " -> ";
    out += std::string(phase_name(s->phase())) + ":" + s->name();
  }
  return out;
}

std::vector<std::string> Pipeline::stage_names() const {
  std::vector<std::string> v;
  for (const auto& s : stages_) v.push_back(s->name());
  return v;
}

bool Pipeline::has(const std::string& name) const { return find(name) != nullptr; }

Stage* Pipeline::find(const std::string& name) const {
  for (const auto& s : stages_)
    if (s->name() == name) return s.get();
  return nullptr;
}

void Pipeline::reset_timers() {
  std::fill(seconds_.begin(), seconds_.end(), 0.0);
  guard_seconds_ = 0;
  busy_.assign(stages_.size(), {});
}

}  // namespace hydem
