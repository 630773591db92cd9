#include "core/pipeline.hpp"

#include <algorithm>
#include <stdexcept>

#include "core/parallel.hpp"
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
  particle_stages_.insert(particle_stages_.begin() + (pos - stages_.begin()), dynamic_cast<ParticleStage*>(s.get()));
  stages_.insert(pos, std::move(s));
  seconds_.assign(stages_.size(), 0.0);
  prepare_seconds_.assign(stages_.size(), 0.0);
  busy_.assign(stages_.size(), {});
  prepare_busy_.assign(stages_.size(), {});
}

void Pipeline::setup(World& w) {
  for (auto& s : stages_) s->setup(w);
}

namespace {
// A guard runs after the last stage of the force and of the integrate phase.
bool guard_after(const std::vector<std::unique_ptr<Stage>>& stages, std::size_t k) {
  const bool phase_end = k + 1 == stages.size() || stages[k + 1]->phase() != stages[k]->phase();
  return phase_end && (stages[k]->phase() == Phase::force || stages[k]->phase() == Phase::integrate);
}

// The shortest interval two back-to-back clock reads show, over a thousand tries: the
// part of a timed interval that is the clock itself, which is not small against a small
// stage's work on one 64-particle unit. Measured once per process.
double shortest_clock_interval() {
  static const double seconds = [] {
    using clock = std::chrono::steady_clock;
    auto shortest = clock::duration::max();
    for (int k = 0; k < 1000; ++k) {
      const auto t0 = clock::now();
      shortest = std::min(shortest, clock::now() - t0);
    }
    return std::chrono::duration<double>(shortest).count();
  }();
  return seconds;
}

// The lowest bad particle over the units' answers, or guard_none.
std::size_t first_bad_unit(const std::vector<std::size_t>& unit_bad) {
  std::size_t k = guard_none;
  for (std::size_t u : unit_bad) k = std::min(k, u);
  return k;
}
}  // namespace

std::size_t Pipeline::run_fused(World& w, std::size_t k) {
  using clock = std::chrono::steady_clock;
  const bool part_timing = parallel::part_timing();
  // The run: stage k and the particle stages after it. The guards it passes or ends at
  // (the force phase's finite forces, the integrate phase's finite motion; at most one
  // of each in a step) are checked in each unit right after the phase's last stage.
  // step() reports what the units found, in the guards' order.
  std::size_t force_check_at = guard_none;  // the check runs before this stage (end: after the last)
  std::size_t motion_check_at = guard_none;
  fused_force_stage_ = guard_none;
  fused_motion_stage_ = guard_none;
  std::size_t end = k + 1;
  for (;; ++end) {
    if (guards.enabled && guard_after(stages_, end - 1)) {
      const bool force = stages_[end - 1]->phase() == Phase::force;
      std::size_t& at = force ? force_check_at : motion_check_at;
      if (at != guard_none) throw std::logic_error("pipeline: two " + std::string(force ? "force" : "motion") +
                                                   " guards in one fused run");
      at = end;
      (force ? fused_force_stage_ : fused_motion_stage_) = end - 1;
    }
    if (end == stages_.size() || !particle_stages_[end]) break;
  }
  const Particles& p = w.particles;
  const std::size_t units = std::max<std::size_t>(1, (p.size() + parallel::particle_unit - 1) / parallel::particle_unit);
  unit_bad_force_.assign(force_check_at != guard_none ? units : 0, guard_none);
  unit_bad_motion_.assign(motion_check_at != guard_none ? units : 0, guard_none);
  // Each prepare is timed as its own stage's (the contact stage's is its pair loop, a
  // parallel region of its own; the servo's is all its work).
  for (std::size_t m = k; m < end; ++m) {
    if (part_timing) parallel::part_busy_seconds(busy_before_);
    const auto t0 = clock::now();
    particle_stages_[m]->prepare(w);
    const double took = std::chrono::duration<double>(clock::now() - t0).count();
    seconds_[m] += took;
    prepare_seconds_[m] += took;
    if (part_timing) add_busy(m, 1.0, true);
  }
  if (part_timing) parallel::part_busy_seconds(busy_before_);
  const auto t0 = clock::now();
  // Unit by unit (64 particles: a unit's arrays stay in L1 from one stage to the next).
  // Each stage's share of the region's wall time is read off one unit, so that timing
  // costs a few clock reads per step, not a few per unit. The unit changes from step to
  // step, so over a run the shares are those of all units on both threads, and each
  // stage's sample drops the clock read it contains (read off the first unit alone, with
  // the read, the small stages would read high).
  fused_share_.assign(end - k, 0.0);
  const std::size_t sampled = (w.step % units) * parallel::particle_unit;
  const double clock_read = shortest_clock_interval();
  const auto check = [&](std::size_t m, std::size_t u0, std::size_t u1) {
    if (m == force_check_at) unit_bad_force_[u0 / parallel::particle_unit] = first_nonfinite_force(p, u0, u1);
    if (m == motion_check_at) unit_bad_motion_[u0 / parallel::particle_unit] = first_nonfinite_motion(p, u0, u1);
  };
  parallel::for_particle_units(p.size(), [&](std::size_t u0, std::size_t u1) {
    for (std::size_t m = k; m < end; ++m) {
      check(m, u0, u1);
      ParticleStage& stage = *particle_stages_[m];
      if (!stage.per_particle()) continue;
      if (u0 != sampled) {
        stage.run_particles(w, u0, u1);
        continue;
      }
      const auto s0 = clock::now();
      stage.run_particles(w, u0, u1);
      fused_share_[m - k] = std::max(0.0, std::chrono::duration<double>(clock::now() - s0).count() - clock_read);
    }
    check(end, u0, u1);
  });
  const double wall = std::chrono::duration<double>(clock::now() - t0).count();
  double total = 0;
  for (double s : fused_share_) total += s;
  for (std::size_t m = k; m < end; ++m) {
    const double share = total > 0 ? fused_share_[m - k] / total : 1.0 / double(end - k);
    seconds_[m] += wall * share;
    if (part_timing) add_busy(m, share);
  }
  return end;
}

void Pipeline::step(World& w) {
  using clock = std::chrono::steady_clock;
  const bool part_timing = parallel::part_timing();
  const double dt = w.dt;  // the step's own: a stage may set the next step's (stiffness time step)
  const bool overlap_due = guards.every > 0 && w.step % static_cast<std::uint64_t>(guards.every) == 0;
  // The contact kernel forms the overlap check's answer on the steps it is due.
  if (guards.enabled && overlap_due) w.kernel_overlap.wanted_step = w.step;
  for (std::size_t k = 0; k < stages_.size();) {
    const bool fused = fuse_per_particle && particle_stages_[k];
    if (fused) {
      k = run_fused(w, k);
    } else {
      if (part_timing) parallel::part_busy_seconds(busy_before_);
      const auto t0 = clock::now();
      stages_[k]->run(w);
      seconds_[k] += std::chrono::duration<double>(clock::now() - t0).count();
      if (part_timing) add_busy(k, 1.0);
      ++k;
    }
    // Guards at the end of the force and integrate phases, in this order: finite forces,
    // overlaps, finite motion. A fused run checked those it passed in its units.
    if (!guards.enabled) continue;
    const auto t0 = clock::now();
    if (fused) {
      if (fused_force_stage_ != guard_none) {
        report_nonfinite_force(w, stages_[fused_force_stage_]->name(), first_bad_unit(unit_bad_force_));
        if (overlap_due) check_overlaps(w, guards, deepest_seen);
      }
      if (fused_motion_stage_ != guard_none)
        report_nonfinite_motion(w, stages_[fused_motion_stage_]->name(), first_bad_unit(unit_bad_motion_));
    } else if (guard_after(stages_, k - 1)) {
      if (stages_[k - 1]->phase() == Phase::force) {
        check_forces_finite(w, stages_[k - 1]->name());
        if (overlap_due) check_overlaps(w, guards, deepest_seen);
      } else {
        check_motion_finite(w, stages_[k - 1]->name());
      }
    }
    guard_seconds_ += std::chrono::duration<double>(clock::now() - t0).count();
  }
  w.time += dt;
  ++w.step;
}

void Pipeline::add_busy(std::size_t m, double share, bool prepare) {
  parallel::part_busy_seconds(busy_after_);
  busy_[m].resize(busy_after_.size(), 0.0);
  if (prepare) prepare_busy_[m].resize(busy_after_.size(), 0.0);
  for (std::size_t t = 0; t < busy_after_.size(); ++t) {
    const double d = share * (busy_after_[t] - busy_before_[t]);
    busy_[m][t] += d;
    if (prepare) prepare_busy_[m][t] += d;
  }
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
  std::fill(prepare_seconds_.begin(), prepare_seconds_.end(), 0.0);
  guard_seconds_ = 0;
  busy_.assign(stages_.size(), {});
  prepare_busy_.assign(stages_.size(), {});
}

}  // namespace hydem
