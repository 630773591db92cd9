// `hydem info FILE`: what a state file holds, and `hydem effects`: the effect table.
#include <cstdio>
#include <map>

#include "app/commands.hpp"
#include "io/state_file.hpp"
#include "observables/sample_state.hpp"
#include "scene/effect_registry.hpp"

namespace hydem::app {

std::function<int()> register_info(CLI::App& app) {
  auto* cmd = app.add_subcommand("info", "summarise a state file");
  static std::string in;
  cmd->add_option("file", in, "state file")->required();
  return [] {
    World w;
    const StateData meta = load_state(in, w);
    const Particles& p = w.particles;
    std::printf("file        %s\n", in.c_str());
    std::printf("format      hydem-state v%lld, written by hydem %s\n", static_cast<long long>(state_format_version),
                meta.provenance.hydem_version.c_str());
    std::printf("protocol    %s\n", meta.provenance.protocol.c_str());
    std::printf("command     %s\n", meta.provenance.command.c_str());
    std::printf("pipeline    %s\n", meta.provenance.pipeline.empty() ? "(none)" : meta.provenance.pipeline.c_str());
    if (meta.provenance.seed >= 0) std::printf("seed        %lld\n", static_cast<long long>(meta.provenance.seed));
    std::printf("step        %llu  time %.6g s  dt %.6g s\n", static_cast<unsigned long long>(w.step), w.time, w.dt);
    const Mat3& H = w.cell.H;
    std::printf("cell        %.6g x %.6g x %.6g m (volume %.6g m^3)\n", H(0, 0), H(1, 1), H(2, 2), w.cell.volume());
    std::printf("strain      eps_a %.6g  eps_v %.6g\n", w.cell.axial_strain(), w.cell.volumetric_strain());
    std::map<int, std::pair<std::size_t, std::pair<double, double>>> groups;
    for (std::size_t k = 0; k < p.size(); ++k) {
      auto& g = groups[p.group[k]];
      if (g.first == 0) g.second = {p.radius[k], p.radius[k]};
      ++g.first;
      g.second.first = std::min(g.second.first, p.radius[k]);
      g.second.second = std::max(g.second.second, p.radius[k]);
    }
    std::printf("particles   %zu%s\n", p.size(), p.has_rotation() ? " (with spin)" : "");
    for (const auto& [g, v] : groups)
      std::printf("  group %-10s %8zu spheres, radius %.4g .. %.4g m\n", meta.group_names[g].c_str(), v.first,
                  v.second.first, v.second.second);
    std::printf("porosity    %.6f (all spheres)\n", porosity(w));
    if (!meta.hydrates.empty()) std::printf("hydrates    %zu records (/hydrates)\n", meta.hydrates.size());
    for (const auto& [k, v] : meta.protocol) std::printf("  %-22s %.6g\n", k.c_str(), v);
    std::size_t touching = 0;
    for (double fn : w.pairs.fn) touching += fn > 0;
    std::printf("pairs       %zu listed, %zu touching at save\n", w.pairs.size(), touching);
    return 0;
  };
}

std::function<int()> register_effects(CLI::App& app) {
  app.add_subcommand("effects", "list the effects a scene can declare");
  return [] {
    std::printf("%-18s %-11s %-28s %s\n", "effect", "phase", "requires", "what it does / allocates");
    for (const auto& r : effect_table()) {
      std::string req;
      for (const char* q : r.requires_effects) req += (req.empty() ? "" : ",") + std::string(q);
      std::printf("%-18s %-11s %-28s %s [allocates: %s]\n", r.name, r.phase, req.empty() ? "-" : req.c_str(), r.summary,
                  r.allocates);
    }
    return 0;
  };
}

}  // namespace hydem::app
