#include "protocols/triaxial.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>

#include <sys/resource.h>

#include "core/error.hpp"
#include "console/format.hpp"
#include "console/interrupt.hpp"
#include "console/progress.hpp"
#include "core/time_step.hpp"
#include "effects/contact_forces.hpp"
#include "stepping/stiffness_time_step.hpp"
#include "io/atomic_output.hpp"
#include "io/csv_series.hpp"
#include "observables/record.hpp"
#include "protocols/simulation.hpp"

namespace hydem {
namespace {
// User + system CPU time of the process so far (all threads) [s].
double process_cpu_seconds() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  const auto sec = [](const timeval& t) { return double(t.tv_sec) + 1e-6 * double(t.tv_usec); };
  return sec(u.ru_utime) + sec(u.ru_stime);
}

// Settings stored in a checkpoint; a resume must use the same ones.
std::map<std::string, double> settings_map(const TriaxialSettings& s) {
  return {{"sigma3", s.sigma3},
          {"strain_rate", s.strain_rate},
          {"end_strain", s.end_strain},
          {"record_every", s.record_every},
          {"checkpoint_every", s.checkpoint_every},
          {"servo_rate_factor", s.servo_rate_factor},
          {"stop_after_peak", s.stop_after_peak}};
}

double inertial_number(const World& w, double strain_rate, double sigma3) {
  // I = rate * d_mean * sqrt(rho / sigma3) over the spheres of group "sand" (or all).
  const int sand = w.table.group_index("sand");
  double dsum = 0, rho = 0;
  std::size_t n = 0;
  for (std::size_t k = 0; k < w.particles.size(); ++k) {
    if (sand >= 0 && w.particles.group[k] != sand) continue;
    dsum += 2 * w.particles.radius[k];
    rho = w.table.materials[w.particles.material[k]].density;
    ++n;
  }
  return n ? strain_rate * (dsum / n) * std::sqrt(rho / sigma3) : 0.0;
}

void validate(const TriaxialSettings& s) {
  const auto bad = [](const std::string& key, double v, const std::string& range) {
    return Error(ExitCode::bad_input, "triaxial: " + key + " = " + exact_number(v) + " out of range (allowed: " + range + ")");
  };
  if (!(s.sigma3 > 0) || !std::isfinite(s.sigma3)) throw bad("--sigma3", s.sigma3, "(0, inf) Pa");
  if (!(s.strain_rate > 0) || !std::isfinite(s.strain_rate)) throw bad("--strain-rate", s.strain_rate, "(0, inf) 1/s");
  if (!(s.end_strain > 0 && s.end_strain < 1)) throw bad("--end-strain", s.end_strain, "(0, 1)");
  if (!(s.record_every > 0 && s.record_every <= s.end_strain)) throw bad("--record-every", s.record_every, "(0, end strain]");
  if (!(s.checkpoint_every > 0)) throw bad("--checkpoint-every", s.checkpoint_every, "(0, inf)");
  if (!(s.stop_after_peak >= 0 && s.stop_after_peak < s.end_strain))
    throw bad("--stop-after-peak", s.stop_after_peak, "0 (off) or (0, end strain)");
}

}  // namespace

std::vector<std::string> triaxial_columns(const World& w) {
  std::vector<std::string> c = record_columns(w);
  c.push_back("record");
  return c;
}

TriaxialSummary run_triaxial(const TriaxialFiles& f, const std::vector<std::string>& overrides,
                             const TriaxialSettings& s, bool resume, bool quiet, const std::string& command) {
  validate(s);
  std::vector<std::string> ov = overrides;
  ov.push_back("effects.servo_control.stress={x: " + exact_number(s.sigma3) + ", y: " + exact_number(s.sigma3) + "}");
  ov.push_back("effects.servo_control.max_strain_rate=" + exact_number(s.servo_rate_factor * s.strain_rate));
  ov.push_back("effects.cell_deformation.velocity_gradient=[[0, 0, 0], [0, 0, 0], [0, 0, " + exact_number(-s.strain_rate) + "]]");

  TriaxialSummary sum;
  const bool from_checkpoint = resume && std::filesystem::exists(f.checkpoint());
  Simulation sim = from_checkpoint ? Simulation::from_files(f.checkpoint(), f.scene, ov, true)
                                   : Simulation::from_files(f.input, f.scene, ov, false);
  World& w = sim.world;
  std::int64_t next_record = 1, next_checkpoint = 1;
  CsvSeries csv;
  if (from_checkpoint) {
    const auto& pm = sim.meta.protocol;
    for (const auto& [k, v] : settings_map(s))
      if ((!pm.count(k) && !(k == "stop_after_peak" && v == 0)) || (pm.count(k) && pm.at(k) != v))
        throw Error(ExitCode::bad_input, f.checkpoint() + ": checkpoint was written with " + k + " = " +
                                             (pm.count(k) ? exact_number(pm.at(k)) : "(missing)") + ", this run asks " +
                                             exact_number(v) + "; resume with the same settings or start anew");
    next_record = static_cast<std::int64_t>(pm.at("next_record"));
    next_checkpoint = static_cast<std::int64_t>(pm.at("next_checkpoint"));
    if (pm.count("peak_q")) {
      sum.peak_q = pm.at("peak_q");
      sum.peak_strain = pm.at("peak_strain");
    }
    // Cost of the earlier sittings up to this checkpoint (work after it was lost and is redone).
    if (pm.count("elapsed_wall_seconds")) {
      sum.earlier_wall_seconds = pm.at("elapsed_wall_seconds");
      sum.earlier_cpu_seconds = pm.at("elapsed_cpu_seconds");
      sum.sittings = static_cast<int>(pm.at("sittings")) + 1;
    }
    if (!f.series.empty()) {
      CsvSeries::truncate_partial(f.series, static_cast<long>(pm.at("csv_bytes")));
      csv = CsvSeries(f.series, triaxial_columns(w), true);
    }
    sum.resumed = true;
  } else {
    if (!f.series.empty()) csv = CsvSeries(f.series, triaxial_columns(w));
    w.cell.H0 = w.cell.H;  // strains from the start of the test
  }

  sum.dt = w.dt;
  sum.inertial_number = inertial_number(w, s.strain_rate, s.sigma3);
  if (!quiet) {
    std::printf("pipeline  %s\n", sim.pipeline.describe().c_str());
    std::printf("triaxial  sigma3 %.4g Pa, strain rate %.4g 1/s, inertial number I = %.3g, to eps_a %.4g%s\n",
                s.sigma3, s.strain_rate, sum.inertial_number, s.end_strain,
                from_checkpoint ? " (resumed from checkpoint)" : "");
    const TimeStepSettings& ts = sim.scene.timestep;
    const int lim = rayleigh_limiting_material(w);
    if (ts.method == "stiffness") {
      const StiffnessTimes st = stiffness_times(w, sim.pipeline);
      std::printf("time step %.4g s = safety %.3g x the contacts' estimate (translational %.4g s, rotational %.4g s), "
                  "recomputed every %d steps, at most %.3g x the Rayleigh time of '%s' spheres (%.4g s)",
                  w.dt, ts.safety, st.translational, st.rotational, ts.every, ts.max_rayleigh,
                  lim >= 0 ? w.table.materials[lim].name.c_str() : "?", rayleigh_time_step(w));
    } else {
      std::printf("time step %.4g s = %s; limited by the Rayleigh time of '%s' spheres (%.4g s)", w.dt,
                  ts.method == "fixed" ? "fixed" : ("safety " + std::to_string(ts.safety).substr(0, 5)).c_str(),
                  lim >= 0 ? w.table.materials[lim].name.c_str() : "?", rayleigh_time_step(w));
    }
    for (const Material& m : w.table.materials)
      if (m.mass_scale != 1.0) std::printf("; mass of '%s' scaled x%.4g", m.name.c_str(), m.mass_scale);
    std::printf("\n");
    std::fflush(stdout);
  }

  const std::vector<std::string> columns = triaxial_columns(w);
  const auto q_column = static_cast<std::size_t>(std::find(columns.begin(), columns.end(), "q") - columns.begin());
  // Records, and the highest q among them (what stop_after_peak measures from).
  const auto emit = [&](std::int64_t index) {
    if (!csv.open() && s.stop_after_peak == 0) return;
    std::vector<double> row = record_values(w);
    if (index == 0 || row[q_column] > sum.peak_q) {
      sum.peak_q = row[q_column];
      sum.peak_strain = w.cell.axial_strain();
    }
    if (!csv.open()) return;
    row.push_back(static_cast<double>(index));
    csv.row(row);
  };
  const auto t0 = std::chrono::steady_clock::now();
  const double cpu0 = process_cpu_seconds();
  const auto checkpoint = [&] {
    sim.meta.protocol = settings_map(s);
    sim.meta.protocol["next_record"] = static_cast<double>(next_record);
    sim.meta.protocol["next_checkpoint"] = static_cast<double>(next_checkpoint);
    sim.meta.protocol["csv_bytes"] = csv.open() ? static_cast<double>(csv.bytes()) : 0.0;
    sim.meta.protocol["peak_q"] = sum.peak_q;
    sim.meta.protocol["peak_strain"] = sum.peak_strain;
    // Checkpoints only (never the final state, which stays reproducible): the cost so far
    // over all sittings, so a run resumed across sessions still reports its whole time.
    sim.meta.protocol["elapsed_wall_seconds"] =
        sum.earlier_wall_seconds + std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    sim.meta.protocol["elapsed_cpu_seconds"] = sum.earlier_cpu_seconds + process_cpu_seconds() - cpu0;
    sim.meta.protocol["sittings"] = sum.sittings;
    sim.save(f.checkpoint(), "triaxial-checkpoint", command);
  };
  if (!from_checkpoint) emit(0);

  Progress progress("triaxial", quiet);
  const double eps_tol = 1e-12;
  while (true) {
    const double ea = w.cell.axial_strain();
    if (ea >= s.end_strain - eps_tol) break;
    sum.dt_min = sum.steps ? std::min(sum.dt_min, w.dt) : w.dt;
    sum.dt_max = sum.steps ? std::max(sum.dt_max, w.dt) : w.dt;
    sim.pipeline.step(w);
    ++sum.steps;
    const double e = w.cell.axial_strain();
    if (e >= next_record * s.record_every - eps_tol || e >= s.end_strain - eps_tol) {
      emit(next_record);
      while (next_record * s.record_every <= e + eps_tol) ++next_record;
      if (s.stop_after_peak > 0 && e >= sum.peak_strain + s.stop_after_peak - eps_tol && e < s.end_strain - eps_tol) {
        sum.stopped_after_peak = true;
        break;
      }
    }
    if (e >= next_checkpoint * s.checkpoint_every - eps_tol && e < s.end_strain - eps_tol) {
      while (next_checkpoint * s.checkpoint_every <= e + eps_tol) ++next_checkpoint;
      checkpoint();
    }
    if (interrupt_requested()) {
      checkpoint();
      sum.interrupted = true;
      break;
    }
    char detail[48];
    std::snprintf(detail, sizeof detail, "eps_a %.2f %%", 100 * e);
    progress.update(e / s.end_strain, sum.steps, detail);
  }
  progress.done();
  sum.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  sum.cpu_seconds = process_cpu_seconds() - cpu0;
  sum.particles = w.particles.size();
  const auto names = sim.pipeline.stage_names();
  for (std::size_t k = 0; k < names.size(); ++k) sum.stage_seconds.emplace_back(names[k], sim.pipeline.stage_seconds()[k]);
  sum.deepest_overlap = sim.pipeline.deepest_seen;
  sum.max_overlap = sim.pipeline.guards.max_overlap;
  if (sum.interrupted) {
    csv.flush();
    throw Error(ExitCode::interrupted, "triaxial: interrupted; checkpoint " + f.checkpoint() +
                                           " written, continue with --resume");
  }
  csv.finish();
  sim.meta.protocol = settings_map(s);
  sim.meta.protocol["inertial_number"] = sum.inertial_number;
  sim.meta.protocol["dt"] = w.dt;  // (wall time is printed, not stored: files stay reproducible)
  sim.meta.protocol["peak_q"] = sum.peak_q;
  sim.meta.protocol["peak_strain"] = sum.peak_strain;
  if (sum.stopped_after_peak) sim.meta.protocol["stopped_at_strain"] = w.cell.axial_strain();
  sim.save(f.output, "triaxial", command);
  std::filesystem::remove(f.checkpoint());
  std::string ck_xmf = f.checkpoint();
  ck_xmf.replace(ck_xmf.size() - 3, 3, ".xmf");
  std::filesystem::remove(ck_xmf);
  return sum;
}

void write_timing_csv(const std::string& path, const TriaxialSummary& r, int threads) {
  const std::string tmp = temporary_name(path);
  {
    std::FILE* out = std::fopen(tmp.c_str(), "w");
    if (!out) throw Error(ExitCode::io, path + ": cannot write the timing file");
    double staged = 0;
    for (const auto& [name, sec] : r.stage_seconds) staged += sec;
    const auto share = [&](double sec) { return r.wall_seconds > 0 ? sec / r.wall_seconds : 0.0; };
    std::fprintf(out, "stage,seconds,share\n");
    for (const auto& [name, sec] : r.stage_seconds) std::fprintf(out, "%s,%.6g,%.6g\n", name.c_str(), sec, share(sec));
    // Records, checkpoints, guards and the loop itself.
    const double other = std::max(0.0, r.wall_seconds - staged);
    std::fprintf(out, "other,%.6g,%.6g\n", other, share(other));
    std::fprintf(out, "total,%.6g,1\n", r.wall_seconds);
    // CPU time next to wall time: cpu / (wall x threads) well below 1 says the run shared
    // the machine (or waited at barriers).
    std::fprintf(out, "# steps %llu, particles %zu, particle_steps %.6g, threads %d, dt %.6g, cpu_seconds %.6g\n",
                 static_cast<unsigned long long>(r.steps), r.particles,
                 static_cast<double>(r.steps) * static_cast<double>(r.particles), threads, r.dt, r.cpu_seconds);
    // A resumed run: the whole run's cost (earlier sittings up to their last checkpoint + this one).
    std::fprintf(out, "# sittings %d, wall_seconds_all_sittings %.6g, cpu_seconds_all_sittings %.6g\n", r.sittings,
                 r.earlier_wall_seconds + r.wall_seconds, r.earlier_cpu_seconds + r.cpu_seconds);
    if (std::fclose(out) != 0) throw Error(ExitCode::io, path + ": cannot write the timing file");
  }
  commit_output(tmp, path);
}

}  // namespace hydem
