// `hydem triaxial`: the triaxial protocol (protocols/triaxial.hpp).
#include <cstdio>
#include <filesystem>

#include "app/commands.hpp"
#include "app/data_paths.hpp"
#include "core/parallel.hpp"
#include "io/atomic_output.hpp"
#include "protocols/triaxial.hpp"

namespace hydem::app {

std::function<int()> register_triaxial(CLI::App& app) {
  auto* cmd = app.add_subcommand("triaxial", "strain-controlled triaxial test with servo-held lateral stress");
  static CommonOptions common;
  static TriaxialSettings s;
  static TriaxialFiles f{"", "", "", ""};
  static bool resume = false;
  static std::string timing;
  add_common(cmd, common);
  cmd->add_option("--scene", f.scene, "triaxial scene (default: the shipped triaxial.yaml)");
  cmd->add_option("--in", f.input, "state to test (e.g. from hydem pack)")->required();
  cmd->add_option("--out", f.output, "final state")->required();
  cmd->add_option("--series", f.series, "CSV series, one row per record");
  cmd->add_option("--sigma3", s.sigma3, "lateral stress [Pa], > 0");
  cmd->add_option("--strain-rate", s.strain_rate, "axial strain rate [1/s], > 0");
  cmd->add_option("--end-strain", s.end_strain, "stop at this axial strain");
  cmd->add_option("--record-every", s.record_every, "axial strain between records");
  cmd->add_option("--checkpoint-every", s.checkpoint_every, "axial strain between checkpoints");
  cmd->add_option("--stop-after-peak", s.stop_after_peak,
                  "stop this far in axial strain past the record of highest q (0: run to the end strain)");
  cmd->add_flag("--resume", resume, "continue from <out>.checkpoint.h5 if it exists");
  cmd->add_option("--timing", timing, "CSV of wall time per pipeline stage, steps and particle-steps of this invocation");
  return [] {
    if (f.scene.empty()) f.scene = shipped_scene("triaxial.yaml");
    if (!common.quiet) std::printf("scene     %s\n", f.scene.c_str());
    if (!resume || !std::filesystem::exists(f.checkpoint())) {
      refuse_overwrite(f.output, common.overwrite);
      if (!f.series.empty()) refuse_overwrite(f.series, common.overwrite);
    }
    check_writable(f.output);
    apply_threads(common);
    const TriaxialSummary r = run_triaxial(f, common.overrides, s, resume, common.quiet, command_line());
    if (!common.quiet)
      std::printf("triaxial done: %llu steps, %.1f s wall, I = %.3g%s\n", static_cast<unsigned long long>(r.steps),
                  r.wall_seconds, r.inertial_number, r.resumed ? " (resumed)" : "");
    if (!common.quiet && r.stopped_after_peak)
      std::printf("stopped %.4g past the peak: q %.6g Pa at eps_a %.4g\n", s.stop_after_peak, r.peak_q, r.peak_strain);
    if (!common.quiet && r.dt_min != r.dt_max)
      std::printf("time step: %.4g to %.4g s over the run (stiffness estimate)\n", r.dt_min, r.dt_max);
    if (!common.quiet && r.sittings > 1)
      std::printf("whole run: %d sittings; earlier sittings %.1f s wall, %.1f s CPU (up to the checkpoint resumed from); "
                  "all sittings %.1f s wall, %.1f s CPU\n",
                  r.sittings, r.earlier_wall_seconds, r.earlier_cpu_seconds, r.earlier_wall_seconds + r.wall_seconds,
                  r.earlier_cpu_seconds + r.cpu_seconds);
    if (!common.quiet && r.deepest_overlap.ratio > 0)
      std::printf("deepest overlap: %.3g of the smaller radius (particles %u and %u, step %llu; watchdog limit %.3g)\n",
                  r.deepest_overlap.ratio, r.deepest_overlap.i, r.deepest_overlap.j,
                  static_cast<unsigned long long>(r.deepest_overlap.step), r.max_overlap);
    if (!timing.empty()) write_timing_csv(timing, r, parallel::threads());
    return 0;
  };
}

}  // namespace hydem::app
