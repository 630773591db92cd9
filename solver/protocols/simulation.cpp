#include "protocols/simulation.hpp"

#include "core/parallel.hpp"
#include "scene/effect_registry.hpp"

#ifndef HYDEM_VERSION
#define HYDEM_VERSION "0.0.0"
#endif

namespace hydem {

std::string hydem_version() { return HYDEM_VERSION; }

std::vector<std::string> Simulation::scene_group_names() const {
  std::vector<std::string> g;
  for (const auto& grp : scene.table.groups) g.push_back(grp.name);
  return g;
}

Simulation Simulation::from_files(const std::string& state_path, const std::string& scene_path,
                                  const std::vector<std::string>& overrides, bool resume) {
  Simulation s;
  s.scene = load_scene(scene_path, overrides);
  s.meta = load_state(state_path, s.world, s.scene_group_names());
  s.meta.group_names = s.scene_group_names();
  s.pipeline = assemble(s.scene, s.world, AssembleOptions{resume});
  return s;
}

Simulation Simulation::from_world(World w, Scene scene, bool resume) {
  Simulation s;
  s.world = std::move(w);
  s.scene = std::move(scene);
  s.meta.group_names = s.scene_group_names();
  s.pipeline = assemble(s.scene, s.world, AssembleOptions{resume});
  return s;
}

void Simulation::run_steps(std::uint64_t n) {
  for (std::uint64_t k = 0; k < n; ++k) pipeline.step(world);
}

void Simulation::save(const std::string& path, const std::string& protocol, const std::string& command, std::int64_t seed) {
  meta.provenance.hydem_version = hydem_version();
  meta.provenance.command = command;
  meta.provenance.protocol = protocol;
  meta.provenance.scene = scene.resolved_text();
  meta.provenance.pipeline = pipeline.describe();
  if (seed >= 0) meta.provenance.seed = seed;
  // Thread count is not recorded in the file: results do not depend on it, and
  // recording it would make files from 1 and 2 threads differ.
  meta.provenance.threads = 0;
  save_state(path, world, meta);
}

}  // namespace hydem
