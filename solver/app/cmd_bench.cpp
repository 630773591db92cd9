// `hydem bench`: throughput of the engine, first on the workload the paper spends its time
// on, the shipped 1300-grain packing seeded by hydem (k = 0.2 and 0.15 by default) under
// the paper preset's triaxial hydrate settings; then on (a) the bare packing under
// triaxial loading and (b) the same plus small spheres placed randomly in its pores.
// Prints particle-steps/s, contacts/s, time per step by stage, peak memory, at each
// thread count, and checks that the final states are bit-identical across counts.
#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <iomanip>
#include <sstream>

#include "app/commands.hpp"
#include "app/data_paths.hpp"
#include "core/error.hpp"
#include "console/format.hpp"
#include "core/parallel.hpp"
#include "core/spatial_order.hpp"
#include "io/atomic_output.hpp"
#include "io/state_file.hpp"
#include "io/xyzr_text.hpp"
#include "observables/sample_state.hpp"
#include "protocols/random_insertion.hpp"
#include "protocols/seeding.hpp"
#include "protocols/simulation.hpp"

namespace hydem::app {
namespace {

struct BenchResult {
  double seconds = 0;
  double particle_steps_per_s = 0;
  double contacts_per_s = 0;
  double mean_contacts = 0;
  std::vector<std::pair<std::string, double>> per_step_us;
  std::vector<std::vector<double>> busy_us;  // per stage, per thread (with --thread-busy)
  std::uint64_t hash = 0;
  std::size_t particles = 0, pairs = 0;
  double dt = 0, skin = 0;  // the scene's resolved time step and neighbor skin [s, m]
  std::size_t rebuilds = 0;  // neighbor-list rebuilds in the timed steps
};

std::uint64_t state_hash(const World& w) {
  std::uint64_t h = 1469598103934665603ull;
  const auto mix = [&](const void* data, std::size_t n) {
    const auto* b = static_cast<const unsigned char*>(data);
    for (std::size_t k = 0; k < n; ++k) h = (h ^ b[k]) * 1099511628211ull;
  };
  for (const auto& x : w.particles.x) mix(x.data(), sizeof(double) * 3);
  for (const auto& v : w.particles.v) mix(v.data(), sizeof(double) * 3);
  mix(w.cell.H.data(), sizeof(double) * 9);
  return h;
}

long peak_rss_kib() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_maxrss;
}

BenchResult measure(const World& start, const Scene& scene, int threads, std::uint64_t warmup, std::uint64_t steps,
                    bool thread_busy) {
  parallel::set_threads(threads);
  parallel::set_part_timing(thread_busy);
  Simulation sim = Simulation::from_world(start, scene);
  sim.run_steps(warmup);
  sim.pipeline.reset_timers();
  std::size_t contact_sum = 0;
  const std::size_t builds0 = sim.world.neighbors.stats.builds;
  // The contacts are sampled every 50 steps, off the clock: the sample is the bench's,
  // not the engine's (at 2 threads it reads the pair slots the other core wrote).
  using clock = std::chrono::steady_clock;
  clock::duration sampling{0};
  const auto t0 = clock::now();
  for (std::uint64_t k = 0; k < steps; ++k) {
    sim.pipeline.step(sim.world);
    if (k % 50 != 0) continue;
    const auto s0 = clock::now();
    contact_sum += count_contacts(sim.world).contacts;
    sampling += clock::now() - s0;
  }
  const double secs = std::chrono::duration<double>(clock::now() - t0 - sampling).count();
  BenchResult r;
  r.seconds = secs;
  r.particles = sim.world.particles.size();
  r.pairs = sim.world.pairs.size();
  r.mean_contacts = double(contact_sum) / double((steps + 49) / 50);
  r.particle_steps_per_s = double(r.particles) * double(steps) / secs;
  r.contacts_per_s = r.mean_contacts * double(steps) / secs;
  const auto names = sim.pipeline.stage_names();
  for (std::size_t k = 0; k < names.size(); ++k) {
    r.per_step_us.emplace_back(names[k], 1e6 * sim.pipeline.stage_seconds()[k] / double(steps));
    r.busy_us.push_back(sim.pipeline.stage_thread_busy_seconds()[k]);
    for (double& b : r.busy_us.back()) b *= 1e6 / double(steps);
  }
  r.per_step_us.emplace_back("guards", 1e6 * sim.pipeline.guard_seconds() / double(steps));
  parallel::set_part_timing(false);
  r.hash = state_hash(sim.world);
  r.dt = sim.world.dt;
  r.skin = sim.world.neighbors.skin;
  r.rebuilds = sim.world.neighbors.stats.builds - builds0;
  return r;
}

}  // namespace

std::function<int()> register_bench(CLI::App& app) {
  auto* cmd = app.add_subcommand("bench", "throughput benchmark: clean packing and packing + small spheres");
  static std::string packing, scene_path, seeded_scene_path;
  static std::vector<double> seeded_k = {0.2, 0.15};
  static bool skip_seeded = false, seeded_only = false;
  static std::string write_seeded;
  static std::uint64_t steps = 2000, warmup = 200, seed = 1;
  static std::size_t hydrates = 23000;
  static double hydrate_radius = 2.0e-5;
  static std::vector<int> thread_list = {1, 2};
  static std::vector<std::string> overrides;
  static bool thread_busy = false;
  static int rounds = 1;
  cmd->add_option("--packing", packing, "text packing (x y z r; default: the shipped sand1300_loose.txt)");
  cmd->add_option("--scene", scene_path, "scene with groups 'sand' and 'hydrate' (default: the shipped bench_triaxial.yaml)");
  cmd->add_option("--seeded", seeded_k, "hydrate sizes k of the seeded samples, measured first")
      ->delimiter(',')
      ->check(CLI::Range(0.01, 1.0));
  cmd->add_flag("--skip-seeded", skip_seeded, "measure scenes (a) and (b) only");
  cmd->add_flag("--seeded-only", seeded_only, "measure the seeded samples only")->excludes("--skip-seeded");
  cmd->add_option("--write-seeded", write_seeded,
                  "also save each seeded sample as a state file DIR/seeded_k<k>.h5, to run the same spheres in "
                  "another code (bench/liggghts_side_by_side.sh); an existing file is never replaced");
  cmd->add_option("--seeded-scene", seeded_scene_path,
                  "scene of the seeded samples (default: the shipped bench_seeded.yaml; the hydrate friction is set to "
                  "each seeding's delta for 50 % participation)");
  cmd->add_option("--steps", steps, "timed steps per measurement")->check(CLI::Range(1, 100000000));
  cmd->add_option("--warmup", warmup, "untimed steps first");
  cmd->add_option("--hydrates", hydrates, "small spheres for scene (b); 0 skips it");
  cmd->add_option("--hydrate-radius", hydrate_radius, "their radius [m]")->check(CLI::PositiveNumber);
  cmd->add_option("--threads", thread_list, "thread counts to measure")->delimiter(',');
  cmd->add_option("--seed", seed, "seed for the small spheres' positions");
  cmd->add_flag("--thread-busy", thread_busy,
                "also print each thread's busy time inside each stage's parallel regions (costs two clock reads per "
                "thread and region)");
  cmd->add_option("--rounds", rounds,
                  "measure each thread count this many times, interleaved (1, 2, 1, 2, ...), and print the median "
                  "run of each (single runs of scene (a) gave speed-ups of 1.39-1.64 within an hour on a busy VM)")
      ->check(CLI::Range(1, 99));
  cmd->add_option("--set", overrides, "scene override key.path=value (repeatable), e.g. to time an option");
  return [] {
    if (packing.empty()) packing = shipped_data("sand1300_loose.txt");
    if (scene_path.empty()) scene_path = shipped_scene("bench_triaxial.yaml");
    const Scene scene = load_scene(scene_path, overrides);
    const int sand = scene.table.group_index("sand");
    const int hyd = scene.table.group_index("hydrate");
    if (sand < 0 || hyd < 0) throw input_error(scene_path, "groups", "bench needs groups 'sand' and 'hydrate'");
    const TextPacking tp = read_xyzr(packing);
    World a;
    a.cell.H = tp.cell.asDiagonal();
    a.cell.H0 = a.cell.H;
    for (std::size_t k = 0; k < tp.x.size(); ++k)
      a.particles.add(tp.x[k], tp.radius[k], 0, static_cast<std::uint16_t>(sand));
    apply_order(a.particles, morton_order(a.particles, a.cell));
    // Each case: label, start, scene (the seeded samples have their own, with their delta).
    struct Case {
      std::string label;
      World world;
      Scene scene;
    };
    std::vector<Case> cases;
    if (!skip_seeded) {
      if (seeded_scene_path.empty()) seeded_scene_path = shipped_scene("bench_seeded.yaml");
      for (double k : seeded_k) {
        World s = a;
        StateData meta;
        meta.group_names = {"sand", "hydrate"};
        SeedingSettings set;
        set.k = k;
        const SeedingStats st = seed_hydrates(s, meta, sand, hyd, set);
        std::vector<double> ta;
        for (const auto& h : meta.hydrates) ta.push_back(h.tan_alpha);
        std::sort(ta.begin(), ta.end());
        const double delta = delta_for_participation(ta, 0.5);
        std::vector<std::string> ov = overrides;
        ov.push_back("materials.hydrate.friction=" + exact_number(delta));
        char label[160];
        std::snprintf(label, sizeof label, "(s%g) seeded k = %g, delta = %.4f (P = 50 %%), %zu hydrates", k, k, delta,
                      st.hydrates);
        if (!write_seeded.empty()) {
          char name[64];
          std::snprintf(name, sizeof name, "/seeded_k%g.h5", k);
          const std::string out = write_seeded + name;
          std::error_code made;
          std::filesystem::create_directories(write_seeded, made);
          if (made) throw io_error(write_seeded, "--write-seeded: cannot make the folder (" + made.message() + ")");
          refuse_overwrite(out, false);
          check_writable(out);
          meta.provenance.hydem_version = hydem_version();
          meta.provenance.command = command_line();
          meta.provenance.protocol = "seed";
          meta.protocol["k"] = k;
          meta.protocol["hydrates"] = static_cast<double>(st.hydrates);
          meta.protocol["delta_p50"] = delta;  // the hydrate friction this sample is measured with
          save_state(out, s, meta);
          std::printf("seeded sample written: %s (k = %g, hydrate friction %s)\n", out.c_str(), k,
                      exact_number(delta).c_str());
        }
        cases.push_back({label, std::move(s), load_scene(seeded_scene_path, ov)});
      }
    }
    if (!seeded_only) cases.push_back({"(a) sand packing", a, scene});
    if (hydrates > 0 && !seeded_only) {
      World b = a;
      const auto ins = insert_random_spheres(b, hydrates, hydrate_radius, hydrate_radius, static_cast<std::uint16_t>(hyd),
                                             seed, 200 * hydrates);
      std::printf("scene (b): placed %zu of %zu spheres of radius %.3g m in %zu attempts\n", ins.placed, hydrates,
                  hydrate_radius, ins.attempts);
      apply_order(b.particles, morton_order(b.particles, b.cell));
      cases.push_back({"(b) sand + small spheres", std::move(b), scene});
    }
    std::printf("hydem bench: %llu timed steps after %llu warm-up steps; scene %s%s%s\n",
                static_cast<unsigned long long>(steps), static_cast<unsigned long long>(warmup), scene_path.c_str(),
                skip_seeded ? "" : ", seeded samples ", skip_seeded ? "" : seeded_scene_path.c_str());
    for (const auto& o : overrides) std::printf("scene override: %s\n", o.c_str());
    std::vector<std::pair<std::string, double>> per_core_rate;  // case tag, particle-steps/s per thread
    for (const auto& [label, world, case_scene] : cases) {
      std::printf("\n%s: %zu particles\n", label.c_str(), world.particles.size());
      std::printf("%8s %14s %14s %10s %12s %10s %s\n", "threads", "particle-st/s", "contacts/s", "contacts",
                  "wall [s]", "speed-up", "stages [us/step]");
      double base = 0, dt = 0, skin = 0;
      std::size_t rebuilds = 0, pairs = 0;
      bool identical = true;
      // Rounds interleave the thread counts, so that a slow spell of the machine falls on
      // all of them; each thread count's row is then its median run (by wall time).
      std::vector<std::vector<BenchResult>> runs(thread_list.size());
      for (int round = 0; round < rounds; ++round)
        for (std::size_t k = 0; k < thread_list.size(); ++k)
          runs[k].push_back(measure(world, case_scene, thread_list[k], warmup, steps, thread_busy));
      for (const auto& of_t : runs)
        for (const BenchResult& r : of_t) identical = identical && r.hash == runs.front().front().hash;
      for (std::size_t k = 0; k < thread_list.size(); ++k) {
        const int t = thread_list[k];
        std::vector<BenchResult>& of_t = runs[k];
        std::sort(of_t.begin(), of_t.end(), [](const BenchResult& a, const BenchResult& b) { return a.seconds < b.seconds; });
        const BenchResult& r = of_t[of_t.size() / 2];
        if (k == 0) {
          base = r.seconds;
          dt = r.dt;
          skin = r.skin;
          rebuilds = r.rebuilds;
          pairs = r.pairs;
        }
        std::ostringstream st;
        for (const auto& [n, us] : r.per_step_us) st << n << " " << static_cast<int>(us + 0.5) << "  ";
        std::printf("%8d %14.4g %14.4g %10.0f %12.3f %10.2f %s\n", t, r.particle_steps_per_s, r.contacts_per_s,
                    r.mean_contacts, r.seconds, base / r.seconds, st.str().c_str());
        if (rounds > 1)
          std::printf("%8s median of %d runs; particle-st/s from %.4g to %.4g\n", "", rounds,
                      of_t.back().particle_steps_per_s, of_t.front().particle_steps_per_s);
        if (thread_busy) {
          // Wall time per stage against each thread's time inside its regions: the gap is
          // waiting (imbalance, hand-offs) and the stage's serial part.
          std::ostringstream bt;
          bt << std::fixed << std::setprecision(1);
          // At 1 thread the regions run inline and keep no busy times: walls only.
          const auto wall_and_busy = [&bt, t](double wall, const std::vector<double>& busy) {
            bt << wall;
            if (t == 1) return;
            bt << " [";
            for (std::size_t m = 0; m < busy.size(); ++m) bt << (m ? " " : "") << busy[m];
            bt << "]";
          };
          for (std::size_t k = 0; k < r.busy_us.size(); ++k) {  // stages (guards: not split)
            bt << r.per_step_us[k].first << " ";
            wall_and_busy(r.per_step_us[k].second, r.busy_us[k]);
            bt << "  ";
          }
          std::printf("%8s thread busy [us/step]: %s\n", "", bt.str().c_str());
        }
        if (t == thread_list.front()) per_core_rate.emplace_back(label.substr(0, label.find(')') + 1), r.particle_steps_per_s / t);
      }
      // Printed so that another code can run the same scene with the same step (bench/liggghts_side_by_side.sh).
      std::printf("time step %.6e s, neighbor skin %.6e m\n", dt, skin);
      std::printf("neighbor-list rebuilds in the timed steps (first thread count): %zu; listed pairs at the end: %zu\n",
                  rebuilds, pairs);
      std::printf("final states bit-identical across thread counts: %s\n", identical ? "yes" : "NO");
      std::printf("peak memory so far: %.1f MiB\n", peak_rss_kib() / 1024.0);
      if (!identical) return static_cast<int>(ExitCode::runtime);
    }
    // Cost per particle-step of each scene against the bare packing (a), at the first thread count.
    const auto a_rate = std::find_if(per_core_rate.begin(), per_core_rate.end(), [](const auto& c) { return c.first == "(a)"; });
    if (a_rate != per_core_rate.end()) {
      std::printf("\n");
      for (const auto& [tag, rate] : per_core_rate)
        if (tag != "(a)") std::printf("cost per particle-step, %s / (a): %.2f\n", tag.c_str(), a_rate->second / rate);
    }
    return 0;
  };
}

}  // namespace hydem::app
