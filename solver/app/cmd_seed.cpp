// `hydem seed` (hydrate seeding) and `hydem alpha` (critical-friction distribution and
// participation factor of a seeded state).
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "app/commands.hpp"
#include "core/error.hpp"
#include "io/atomic_output.hpp"
#include "protocols/seeding.hpp"
#include "protocols/simulation.hpp"

namespace hydem::app {
namespace {

int group_or_add(StateData& meta, const std::string& name) {
  for (std::size_t g = 0; g < meta.group_names.size(); ++g)
    if (meta.group_names[g] == name) return static_cast<int>(g);
  meta.group_names.push_back(name);
  return static_cast<int>(meta.group_names.size() - 1);
}

}  // namespace

std::function<int()> register_seed(CLI::App& app) {
  auto* cmd = app.add_subcommand("seed", "place hydrates between sand pairs by the closed-form ring rule");
  static std::string in, out;
  static SeedingSettings s;
  static double delta = NAN;
  static bool overwrite = false, quiet = false;
  static std::string filling = "chain";
  cmd->add_option("--in", in, "stressed sand state")->required();
  cmd->add_option("--out", out, "seeded state")->required();
  cmd->add_option("--k", s.k, "hydrate size: R_hyd = k * 0.1 mm, > 0")->required();
  cmd->add_option("--remove-pore-filling", delta, "delete hydrates with tan(alpha) > DELTA (0 % pore filling)");
  cmd->add_option("--filling", filling,
                  "after the first hydrate of a ring: chain (each touches the one before; the paper's rule) or "
                  "lattice (every free slot theta0 + m dtheta)")
      ->check(CLI::IsMember({"chain", "lattice"}));
  cmd->add_flag("--overwrite", overwrite, "replace an existing output");
  cmd->add_flag("--quiet", quiet, "print nothing but errors");
  return [] {
    s.filling = filling == "lattice" ? HydrateFilling::lattice : HydrateFilling::chain;
    refuse_overwrite(out, overwrite);
    check_writable(out);
    World w;
    StateData meta = load_state(in, w);
    if (!meta.hydrates.empty()) throw Error(ExitCode::bad_input, in + ": state already holds hydrates (seed clean sand)");
    const int sand = group_or_add(meta, "sand");
    const int hyd = group_or_add(meta, "hydrate");
    if (!std::isnan(delta)) {
      if (!(delta >= 0)) throw Error(ExitCode::bad_input, "seed: --remove-pore-filling must be >= 0");
      s.remove_pore_filling = true;
      s.delta = delta;
    }
    const SeedingStats st = seed_hydrates(w, meta, sand, hyd, s);
    meta.protocol["k"] = s.k;
    meta.protocol["hydrate_radius"] = st.hydrate_radius;
    meta.protocol["qualifying_pairs"] = static_cast<double>(st.qualifying_pairs);
    meta.protocol["rings_seeded"] = static_cast<double>(st.rings_seeded);
    meta.protocol["single_rings"] = static_cast<double>(st.single_rings);
    meta.protocol["hydrates_on_single_rings"] = static_cast<double>(st.on_single_rings);
    meta.protocol["hydrates_touching_third_grain"] = static_cast<double>(st.touching_third);
    meta.protocol["lattice_filling"] = s.filling == HydrateFilling::lattice ? 1.0 : 0.0;
    meta.protocol["hydrates"] = static_cast<double>(st.hydrates);
    meta.protocol["saturation"] = st.saturation;
    meta.protocol["removed_pore_filling"] = static_cast<double>(st.removed_pore_filling);
    if (s.remove_pore_filling) meta.protocol["pore_filling_delta"] = s.delta;
    meta.provenance.hydem_version = hydem_version();
    meta.provenance.command = command_line();
    meta.provenance.protocol = "seed";
    save_state(out, w, meta);
    if (!quiet) {
      std::printf("seeded k = %.4g (R_hyd = %.4g m) on %zu sand grains\n", s.k, st.hydrate_radius, st.sand);
      std::printf("  pairs with N < Gamma   %zu\n  rings                  %zu (%zu with ring radius <= R_hyd: one hydrate)\n",
                  st.pairs_in_range, st.qualifying_pairs, st.single_rings);
      std::printf("  filling                %s\n", filling.c_str());
      std::printf("  rings seeded           %zu\n  hydrates placed        %zu%s\n", st.rings_seeded, st.hydrates,
                  s.remove_pore_filling ? " (after removal)" : "");
      std::printf("  on single rings        %zu\n  touching a third grain %zu (%.1f %% of those placed)\n",
                  st.on_single_rings, st.touching_third,
                  100.0 * static_cast<double>(st.touching_third) / static_cast<double>(st.hydrates + st.removed_pore_filling));
      if (s.remove_pore_filling)
        std::printf("  removed pore filling   %zu (tan alpha > %.4g)\n", st.removed_pore_filling, s.delta);
      std::printf("  saturation S_h         %.4f\n  tan(alpha) quantiles   ", st.saturation);
      const char* q[] = {"min", "10%", "25%", "50%", "75%", "90%", "max"};
      for (std::size_t k = 0; k < st.tan_alpha_quantiles.size(); ++k)
        std::printf("%s %.4f  ", q[k], st.tan_alpha_quantiles[k]);
      std::printf("\n");
    }
    return 0;
  };
}

std::function<int()> register_alpha(CLI::App& app) {
  auto* cmd = app.add_subcommand("alpha", "critical friction tan(alpha) distribution and participation factor P(delta)");
  static std::string in, csv, delta_file;
  static double grid_max = 2.0, participation = NAN, delta = NAN;
  static int bins = 200;
  static bool overwrite = false;
  cmd->add_option("state", in, "seeded state")->required();
  cmd->add_option("--csv", csv, "write PDF and CDF on a fixed grid");
  cmd->add_option("--grid-max", grid_max, "grid upper end of tan(alpha)")->check(CLI::PositiveNumber);
  cmd->add_option("--bins", bins, "grid bins")->check(CLI::Range(2, 100000));
  cmd->add_option("--participation", participation, "print the delta giving this participation, in [0, 1]")
      ->check(CLI::Range(0.0, 1.0));
  cmd->add_option("--delta", delta, "print the participation P(delta)");
  cmd->add_option("--write-delta", delta_file, "write the delta for --participation to this file (the number alone)");
  cmd->add_flag("--overwrite", overwrite, "replace an existing output");
  return [] {
    World w;
    const StateData meta = load_state(in, w);
    if (meta.hydrates.empty()) throw Error(ExitCode::bad_input, in + ": state holds no hydrates (/hydrates missing)");
    if (!delta_file.empty()) {
      if (std::isnan(participation)) throw Error(ExitCode::bad_input, "alpha: --write-delta needs --participation");
      refuse_overwrite(delta_file, overwrite);
      check_writable(delta_file);
    }
    std::vector<double> ta;
    for (const auto& h : meta.hydrates) ta.push_back(h.tan_alpha);
    std::sort(ta.begin(), ta.end());
    const auto P = [&](double d) {
      return static_cast<double>(std::upper_bound(ta.begin(), ta.end(), d) - ta.begin()) / static_cast<double>(ta.size());
    };
    if (!csv.empty()) {
      refuse_overwrite(csv, overwrite);
      check_writable(csv);
      const std::string tmp = temporary_name(csv);
      std::FILE* f = std::fopen(tmp.c_str(), "w");
      if (!f) throw io_error(csv, "cannot write");
      std::fprintf(f, "tan_alpha_lo,tan_alpha_hi,tan_alpha_mid,pdf,cdf\n");
      const double h = grid_max / bins;
      for (int b = 0; b < bins; ++b) {
        const double lo = b * h, hi = (b + 1) * h;
        const double count = (P(hi) - P(lo)) * static_cast<double>(ta.size()) + (b == 0 ? P(0.0) * ta.size() : 0.0);
        std::fprintf(f, "%.17g,%.17g,%.17g,%.17g,%.17g\n", lo, hi, 0.5 * (lo + hi), count / ta.size() / h, P(hi));
      }
      if (std::fclose(f) != 0) throw io_error(csv, "write failed (disk full?)");
      commit_output(tmp, csv);
    }
    std::printf("hydrates %zu, tan(alpha) median %.4f, mean %.4f, max %.4f\n", ta.size(), ta[ta.size() / 2],
                [&] { double s = 0; for (double v : ta) s += v; return s / ta.size(); }(), ta.back());
    if (!std::isnan(delta)) std::printf("P(%.4g) = %.4f\n", delta, P(delta));
    if (!std::isnan(participation)) {
      const double d = delta_for_participation(ta, participation);
      std::printf("delta for participation %.4g: %.6f\n", participation, d);
      if (!delta_file.empty()) {
        const std::string tmp = temporary_name(delta_file);
        std::FILE* f = std::fopen(tmp.c_str(), "w");
        if (!f) throw io_error(delta_file, "cannot write");
        std::fprintf(f, "%.6f\n", d);
        if (std::fclose(f) != 0) throw io_error(delta_file, "write failed (disk full?)");
        commit_output(tmp, delta_file);
      }
    }
    return 0;
  };
}

}  // namespace hydem::app
