// `hydem pack`: the packing protocol (protocols/packing.hpp).
#include <cstdio>

#include "app/commands.hpp"
#include "app/data_paths.hpp"
#include "core/error.hpp"
#include "io/atomic_output.hpp"
#include "io/csv_series.hpp"
#include "observables/record.hpp"
#include "protocols/packing.hpp"

namespace hydem::app {

std::function<int()> register_pack(CLI::App& app) {
  auto* cmd = app.add_subcommand("pack", "make a periodic sand sample: random gas, isotropic compaction, target porosity");
  static CommonOptions common;
  static PackingSettings s;
  static std::string scene, out, series;
  static double porosity = -1;
  static CLI::Option* porosity_opt = nullptr;
  add_common(cmd, common);
  cmd->add_option("--scene", scene, "compaction scene (servo on x, y, z; default: the shipped packing.yaml)");
  cmd->add_option("--out", out, "state file to write")->required();
  cmd->add_option("--series", series, "compaction path CSV");
  cmd->add_option("--count", s.count, "number of spheres")->check(CLI::Range(2, 100000000));
  cmd->add_option("--d-min", s.d_min, "smallest diameter [m]")->check(CLI::PositiveNumber);
  cmd->add_option("--d-max", s.d_max, "largest diameter [m]")->check(CLI::PositiveNumber);
  cmd->add_option("--seed", s.seed, "random seed");
  cmd->add_option("--stress", s.stress, "isotropic target stress sigma_iso [Pa], > 0");
  // Given or not is what matters (a negative value is an error, not "no target").
  porosity_opt = cmd->add_option("--porosity", porosity, "target porosity after re-equilibration, in (0, 1)");
  cmd->add_option("--porosity-tolerance", s.porosity_tolerance, "accepted band around the target")
      ->check(CLI::Range(1e-5, 0.1));
  cmd->add_option("--initial-porosity", s.initial_porosity, "porosity of the random gas");
  cmd->add_option("--clump-fraction", s.clump_fraction,
                  "fraction of spheres paired into rigid two-sphere clumps (paper 3.3.4: 0.88; the scene must declare clumps)");
  cmd->add_option("--friction-max", s.friction_max, "upper end of the compaction-friction search (default: material)");
  cmd->add_option("--unbalanced", s.final_rule.unbalanced, "unbalanced-force ratio of the final equilibrium")
      ->check(CLI::Range(1e-8, 1.0));
  cmd->add_option("--max-steps", s.limits.max_steps, "step budget per compaction stage");
  cmd->add_option("--record-every", s.limits.record_every, "steps between compaction-path rows")->check(CLI::PositiveNumber);
  return [] {
    refuse_overwrite(out, common.overwrite);
    if (!series.empty()) refuse_overwrite(series, common.overwrite);
    check_writable(out);
    apply_threads(common);
    s.has_target = porosity_opt->count() > 0;
    s.target_porosity = porosity;
    // The standard record columns (packing books no energy ledger), counted once.
    const std::vector<std::string> record_cols = record_columns(World{});
    CsvSeries csv;
    if (!series.empty()) {
      std::vector<std::string> cols = {"trial", "compaction_friction"};
      for (const auto& c : record_cols) cols.push_back(c);
      csv = CsvSeries(series, cols);
    }
    const auto record = [&](int trial, double friction, const World& w) {
      if (!csv.open()) return;
      std::vector<double> row = {double(trial), friction};
      const auto values = record_values(w);
      row.insert(row.end(), values.begin(), values.begin() + static_cast<long>(record_cols.size()));
      csv.row(row);
    };
    if (scene.empty()) scene = shipped_scene("packing.yaml");
    if (!common.quiet) std::printf("scene     %s\n", scene.c_str());
    PackingResult r = run_packing(scene, common.overrides, s, record, common.quiet);
    csv.finish();
    auto& pm = r.sim.meta.protocol;
    pm["count"] = static_cast<double>(s.count);
    pm["stress"] = s.stress;
    pm["porosity"] = r.porosity;
    pm["target_porosity"] = s.has_target ? s.target_porosity : -1.0;
    pm["compaction_friction"] = r.compaction_friction;
    pm["trials"] = static_cast<double>(r.trials.size());
    pm["unbalanced"] = r.final_check.unbalanced_ratio;
    pm["stress_error"] = r.final_check.worst_stress_error;
    pm["clump_fraction"] = s.clump_fraction;
    pm["clumps"] = static_cast<double>(r.sim.world.clumps.size());
    r.sim.save(out, "pack", command_line(), static_cast<std::int64_t>(s.seed));
    const auto& w = r.sim.world;
    if (!common.quiet) {
      std::printf("pipeline  %s\n", r.sim.pipeline.describe().c_str());
      std::printf("packed %zu spheres: porosity %.4f at %.4g Pa (compaction friction %.4f, %zu trials), "
                  "stress error %.2e, unbalanced %.2e, dt %.4g s\n",
                  w.particles.size(), r.porosity, s.stress, r.compaction_friction, r.trials.size(),
                  r.final_check.worst_stress_error, r.final_check.unbalanced_ratio, w.dt);
    }
    return 0;
  };
}

}  // namespace hydem::app
