#include "protocols/packing.hpp"

#include <cmath>
#include <cstdio>
#include <numbers>
#include <sstream>

#include "core/error.hpp"
#include "console/format.hpp"
#include "core/random.hpp"
#include "core/spatial_order.hpp"
#include "observables/sample_state.hpp"
#include "protocols/random_insertion.hpp"

namespace hydem {
namespace {

struct Compactor {
  const std::string& scene_path;
  std::vector<std::string> base;  // user overrides + servo targets
  std::string friction_key;       // materials.<sand material>.friction
  const PackingSettings& s;
  const PackingRecordFn& record;
  bool quiet;

  Simulation make(const World& start, double friction, bool set_friction) const {
    std::vector<std::string> ov = base;
    if (set_friction) ov.push_back(friction_key + "=" + exact_number(friction));
    return Simulation::from_world(start, load_scene(scene_path, ov));
  }

  StageOutcome settle(Simulation& sim, const EquilibriumRule& rule, int trial, double friction) const {
    const Vec3 target = Vec3::Constant(s.stress);
    return run_to_equilibrium(sim, {true, true, true}, target, rule, s.limits,
                              [&](const World& w) {
                                if (record) record(trial, friction, w);
                              });
  }
};

}  // namespace

World random_sand_gas(const PackingSettings& s, int sand_group) {
  if (s.count < 2) throw Error(ExitCode::bad_input, "pack: --count must be at least 2");
  if (!(s.d_min > 0) || !(s.d_max >= s.d_min))
    throw Error(ExitCode::bad_input, "pack: diameters must satisfy 0 < d_min <= d_max");
  Random rng(s.seed);
  std::vector<double> radii(s.count);
  double vs = 0;
  for (auto& r : radii) {
    r = 0.5 * rng.uniform(s.d_min, s.d_max);
    vs += 4.0 / 3.0 * std::numbers::pi * r * r * r;
  }
  const double edge = std::cbrt(vs / (1.0 - s.initial_porosity));
  World w;
  w.cell.H = Mat3::Identity() * edge;
  w.cell.H0 = w.cell.H;
  // Paired spheres first (radii drawn from the same distribution, consecutive draws
  // form a pair), inserted as rigid bodies; then the single spheres.
  const std::size_t paired = 2 * static_cast<std::size_t>(std::llround(s.clump_fraction * s.count / 2.0));
  std::vector<std::pair<double, double>> pairs;
  for (std::size_t k = 0; k + 1 < paired; k += 2) pairs.emplace_back(radii[k], radii[k + 1]);
  const std::vector<double> singles(radii.begin() + static_cast<long>(paired), radii.end());
  std::size_t placed = 0;
  if (!pairs.empty())
    placed += 2 * insert_sphere_pairs(w, pairs, static_cast<std::uint16_t>(sand_group), rng.next(), 5000 * s.count).placed;
  placed += insert_spheres(w, singles, static_cast<std::uint16_t>(sand_group), rng.next(), 5000 * s.count).placed;
  if (placed < s.count)
    throw Error(ExitCode::bad_input, "pack: could place only " + std::to_string(placed) + " of " +
                                         std::to_string(s.count) + " spheres at initial porosity " +
                                         exact_number(s.initial_porosity) + " (raise --initial-porosity)");
  apply_order(w, morton_order(w.particles, w.cell));
  return w;
}

PackingResult run_packing(const std::string& scene_path, const std::vector<std::string>& overrides,
                          const PackingSettings& s, const PackingRecordFn& record, bool quiet) {
  if (!(s.stress > 0)) throw Error(ExitCode::bad_input, "pack: --stress must be positive (allowed: (0, inf) Pa)");
  if (s.has_target && !(s.target_porosity > 0 && s.target_porosity < 1))
    throw Error(ExitCode::bad_input, "pack: --porosity " + exact_number(s.target_porosity) + " out of range (allowed: (0, 1))");
  if (!(s.clump_fraction >= 0 && s.clump_fraction <= 1))
    throw Error(ExitCode::bad_input, "pack: --clump-fraction out of range (allowed: [0, 1])");
  if (!(s.initial_porosity > 0 && s.initial_porosity < 1))
    throw Error(ExitCode::bad_input, "pack: --initial-porosity out of range (allowed: (0, 1))");

  const Scene probe = load_scene(scene_path, overrides);
  const int sand = probe.table.group_index("sand");
  if (sand < 0) throw input_error(scene_path, "groups", "the packing scene needs a group named 'sand'");
  if (!probe.declares("servo_control") || !probe.declares("cell_deformation"))
    throw input_error(scene_path, "effects", "the packing scene must declare servo_control and cell_deformation");
  const Material& sand_mat = probe.table.materials[probe.table.groups[sand].material];
  const double mu_final = sand_mat.friction;
  const double mu_hi = s.friction_max >= 0 ? s.friction_max : mu_final;

  Compactor c{scene_path, overrides, "materials." + sand_mat.name + ".friction", s, record, quiet};
  const std::string st = exact_number(s.stress);
  c.base.push_back("effects.servo_control.stress={x: " + st + ", y: " + st + ", z: " + st + "}");

  const World gas = random_sand_gas(s, sand);
  PackingResult out;
  World accepted;
  bool have = false;

  const auto trial = [&](double mu) {
    Simulation sim = c.make(gas, mu, true);
    const int idx = static_cast<int>(out.trials.size()) + 1;
    const StageOutcome o = c.settle(sim, s.trial_rule, idx, mu);
    if (o.interrupted) throw Error(ExitCode::interrupted, "pack: interrupted during compaction trial " + std::to_string(idx));
    PackingTrial t{idx, mu, porosity(sim.world), o.steps, o.converged};
    out.trials.push_back(t);
    if (!quiet)
      std::printf("trial %2d: compaction friction %.4f -> porosity %.4f (%llu steps%s)\n", idx, mu, t.porosity,
                  static_cast<unsigned long long>(o.steps), o.converged ? "" : ", NOT converged");
    std::fflush(stdout);
    if (!o.converged)
      throw Error(ExitCode::runtime, "pack: compaction trial " + std::to_string(idx) + " did not reach equilibrium in " +
                                         std::to_string(s.limits.max_steps) + " steps (stress error " +
                                         exact_number(o.last.worst_stress_error) + ", unbalanced " +
                                         exact_number(o.last.unbalanced_ratio) + ")");
    return std::make_pair(t, std::move(sim.world));
  };

  double mu_used = mu_final;
  if (!s.has_target) {
    auto [t, w] = trial(mu_final);
    accepted = std::move(w);
    have = true;
  } else {
    // Porosity grows with compaction friction. Bracket [lo, hi]; values known lazily.
    double lo = s.friction_min, hi = mu_hi;
    double n_lo = NAN, n_hi = NAN;
    double mu = 0.5 * (lo + hi);
    for (int k = 0; k < s.max_trials && !have; ++k) {
      auto [t, w] = trial(mu);
      const double err = t.porosity - s.target_porosity;
      if (std::abs(err) <= s.trial_tolerance) {
        accepted = std::move(w);
        mu_used = mu;
        have = true;
        break;
      }
      if (err < 0) {
        lo = mu;
        n_lo = t.porosity;
      } else {
        hi = mu;
        n_hi = t.porosity;
      }
      if (hi - lo < 1e-4) break;
      // Endpoint reached without success: test it once, then report the limit.
      const bool at_hi = std::isnan(n_hi) && hi == mu_hi && hi - lo < 0.02 * (mu_hi - s.friction_min);
      const bool at_lo = std::isnan(n_lo) && lo == s.friction_min && hi - lo < 0.02 * (mu_hi - s.friction_min);
      if (at_hi || at_lo) {
        mu = at_hi ? hi : lo;
        auto [te, we] = trial(mu);
        if (std::abs(te.porosity - s.target_porosity) <= s.trial_tolerance) {
          accepted = std::move(we);
          mu_used = mu;
          have = true;
          break;
        }
        std::ostringstream m;
        m << "pack: target porosity " << s.target_porosity << " is not reachable by friction alone at "
          << s.stress << " Pa: compaction friction " << mu << " gives " << te.porosity << " ("
          << (at_hi ? "loosest" : "densest") << " reachable; allowed --porosity between the densest and the loosest)";
        throw Error(ExitCode::bad_input, m.str());
      }
      // Interpolate when both ends are known, else bisect; keep away from the ends.
      if (!std::isnan(n_lo) && !std::isnan(n_hi) && n_hi > n_lo)
        mu = lo + (s.target_porosity - n_lo) / (n_hi - n_lo) * (hi - lo);
      else
        mu = 0.5 * (lo + hi);
      mu = std::clamp(mu, lo + 0.1 * (hi - lo), hi - 0.1 * (hi - lo));
    }
    if (!have)
      throw Error(ExitCode::runtime, "pack: no compaction friction in " + std::to_string(s.max_trials) +
                                         " trials gave porosity " + exact_number(s.target_porosity) + " +- " +
                                         exact_number(s.trial_tolerance) + " (see the trial lines)");
  }

  // Restore the material's friction and re-equilibrate at sigma_iso.
  Simulation fin = c.make(accepted, mu_final, false);
  const StageOutcome o = c.settle(fin, s.final_rule, -1, mu_final);
  if (o.interrupted) throw Error(ExitCode::interrupted, "pack: interrupted during re-equilibration");
  if (!o.converged)
    throw Error(ExitCode::runtime, "pack: re-equilibration with friction " + exact_number(mu_final) +
                                       " did not converge in " + std::to_string(s.limits.max_steps) + " steps");
  out.porosity = porosity(fin.world);
  out.compaction_friction = mu_used;
  out.final_steps = o.steps;
  out.final_check = o.last;
  if (s.has_target && std::abs(out.porosity - s.target_porosity) > s.porosity_tolerance)
    throw Error(ExitCode::runtime, "pack: porosity after re-equilibration " + exact_number(out.porosity) +
                                       " left the band " + exact_number(s.target_porosity) + " +- " +
                                       exact_number(s.porosity_tolerance));
  fin.world.cell.H0 = fin.world.cell.H;
  out.sim = std::move(fin);
  return out;
}

}  // namespace hydem
