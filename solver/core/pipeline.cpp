#include "core/pipeline.hpp"

#include <algorithm>

#include "core/world.hpp"

namespace hydem {

const char* phase_name(Phase p) {
  switch (p) {
    case Phase::neighbor: return "neighbor";
    case Phase::force: return "force";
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
}

void Pipeline::setup(World& w) {
  for (auto& s : stages_) s->setup(w);
}

void Pipeline::step(World& w) {
  using clock = std::chrono::steady_clock;
  for (std::size_t k = 0; k < stages_.size(); ++k) {
    const auto t0 = clock::now();
    stages_[k]->run(w);
    seconds_[k] += std::chrono::duration<double>(clock::now() - t0).count();
    // Guards at the end of the force and integrate phases (cheap: one pass over particles).
    if (!guards.enabled) continue;
    const bool phase_end = k + 1 == stages_.size() || stages_[k + 1]->phase() != stages_[k]->phase();
    if (!phase_end) continue;
    if (stages_[k]->phase() == Phase::force) {
      check_forces_finite(w, stages_[k]->name());
      if (guards.every > 0 && w.step % static_cast<std::uint64_t>(guards.every) == 0) check_overlaps(w, guards, deepest_seen);
    } else if (stages_[k]->phase() == Phase::integrate) {
      check_motion_finite(w, stages_[k]->name());
    }
  }
  w.time += w.dt;
  ++w.step;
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

void Pipeline::reset_timers() { std::fill(seconds_.begin(), seconds_.end(), 0.0); }

}  // namespace hydem
