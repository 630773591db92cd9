// `hydem run`: a scene + an input state, for a number of steps or to an axial strain;
// writes the final state, an optional CSV series, and prints the stress path.
#include <cmath>
#include <cstdio>
#include <limits>

#include "app/commands.hpp"
#include "core/error.hpp"
#include "console/interrupt.hpp"
#include "console/progress.hpp"
#include "core/time_step.hpp"
#include "io/atomic_output.hpp"
#include "io/csv_series.hpp"
#include "observables/record.hpp"
#include "protocols/simulation.hpp"

namespace hydem::app {

std::function<int()> register_run(CLI::App& app) {
  auto* cmd = app.add_subcommand("run", "run a scene on a state: fixed steps or until an axial strain");
  static CommonOptions common;
  static std::string scene, in, out, series;
  static std::uint64_t steps = 0;
  static double until_strain = std::numeric_limits<double>::quiet_NaN();
  static std::uint64_t every = 0;
  static bool reset_strain = false;
  add_common(cmd, common);
  cmd->add_option("--scene", scene, "scene YAML")->required();
  cmd->add_option("--in", in, "input state file")->required();
  cmd->add_option("--out", out, "output state file")->required();
  cmd->add_option("--steps", steps, "number of steps");
  cmd->add_option("--until-axial-strain", until_strain, "stop when eps_a reaches this value")
      ->check(CLI::Range(-1.0, 1.0));
  cmd->add_option("--series", series, "CSV series to write");
  cmd->add_option("--every", every, "record every N steps (default: 20 records over the run)");
  cmd->add_flag("--reset-strain", reset_strain, "measure strains from the input cell (H0 = H)");
  return [] {
    if (steps == 0 && std::isnan(until_strain))
      throw Error(ExitCode::bad_input, "run: give --steps N or --until-axial-strain E");
    refuse_overwrite(out, common.overwrite);
    if (!series.empty()) refuse_overwrite(series, common.overwrite);
    check_writable(out);
    apply_threads(common);
    Simulation sim = Simulation::from_files(in, scene, common.overrides);
    World& w = sim.world;
    if (reset_strain) w.cell.H0 = w.cell.H;
    if (!common.quiet) {
      std::printf("pipeline  %s\n", sim.pipeline.describe().c_str());
      std::printf("dt        %.6g s (%s, safety %.3g; Rayleigh %.6g s)\n", w.dt, sim.scene.timestep.method.c_str(),
                  sim.scene.timestep.safety, rayleigh_time_step(w));
    }
    const std::uint64_t budget = steps ? steps : std::numeric_limits<std::uint64_t>::max();
    const std::uint64_t cadence = every ? every : std::max<std::uint64_t>(1, steps ? steps / 20 : 1000);
    CsvSeries csv;
    if (!series.empty()) csv = CsvSeries(series, record_columns(w));
    const auto& cols = record_columns(w);
    const auto col = [&](const char* name) {
      return static_cast<std::size_t>(std::find(cols.begin(), cols.end(), name) - cols.begin());
    };
    const auto emit = [&] {
      const auto r = record_values(w);
      if (csv.open()) csv.row(r);
      if (!common.quiet)
        std::printf("%10.0f  eps_a %8.5f  eps_v %8.5f  sxx %10.4g  syy %10.4g  szz %10.4g  q %10.4g  Z %5.2f\n",
                    r[col("step")], r[col("eps_a")], r[col("eps_v")], r[col("sigma_xx")], r[col("sigma_yy")],
                    r[col("sigma_zz")], r[col("q")], r[col("coordination")]);
    };
    if (!common.quiet)
      std::printf("%10s  %-14s %-14s %-15s %-15s %-15s %-12s %s\n", "step", "eps_a", "eps_v", "sigma_xx [Pa]",
                  "sigma_yy", "sigma_zz", "q", "Z");
    Progress progress("run", common.quiet);
    const double e0 = w.cell.axial_strain();
    std::uint64_t done = 0;
    bool interrupted = false;
    while (done < budget) {
      if (!std::isnan(until_strain) && w.cell.axial_strain() >= until_strain) break;
      sim.pipeline.step(w);
      ++done;
      if (done % cadence == 0) emit();
      if (interrupt_requested()) {
        interrupted = true;
        break;
      }
      const double frac = steps ? double(done) / double(steps)
                                : (w.cell.axial_strain() - e0) / (until_strain - e0);
      progress.update(std::clamp(frac, 0.0, 1.0), done);
    }
    progress.done();
    if (done % cadence != 0) emit();
    csv.finish();
    sim.save(out, "run", command_line());
    const auto& secs = sim.pipeline.stage_seconds();
    const auto names = sim.pipeline.stage_names();
    double total = 0;
    for (double s : secs) total += s;
    if (!common.quiet) {
      std::printf("steps %llu, %.3f s in stages (%.3g particle-steps/s)\n", static_cast<unsigned long long>(done), total,
                  total > 0 ? double(done) * double(w.particles.size()) / total : 0.0);
      for (std::size_t k = 0; k < names.size(); ++k)
        std::printf("  %-18s %8.3f s  %5.1f %%\n", names[k].c_str(), secs[k], total > 0 ? 100 * secs[k] / total : 0.0);
    }
    if (interrupted) {
      std::fprintf(stderr, "hydem: interrupted at step %llu; state saved to %s\n",
                   static_cast<unsigned long long>(w.step), out.c_str());
      return static_cast<int>(ExitCode::interrupted);
    }
    return 0;
  };
}

}  // namespace hydem::app
