// A world assembled from a scene: the unit every protocol and `hydem run` works on.
#pragma once
#include <string>
#include <vector>

#include "core/pipeline.hpp"
#include "core/world.hpp"
#include "io/state_file.hpp"
#include "scene/scene.hpp"

namespace hydem {

struct Simulation {
  World world;
  Scene scene;
  Pipeline pipeline;
  StateData meta;

  // Loads `state_path`, maps its groups onto the scene's, assembles the pipeline.
  static Simulation from_files(const std::string& state_path, const std::string& scene_path,
                               const std::vector<std::string>& overrides, bool resume = false);
  // Assembles around an existing world (particles already in scene group ids).
  static Simulation from_world(World w, Scene scene, bool resume = false);

  void run_steps(std::uint64_t n);
  void save(const std::string& path, const std::string& protocol, const std::string& command, std::int64_t seed = -1);
  std::vector<std::string> scene_group_names() const;
};

std::string hydem_version();

}  // namespace hydem
