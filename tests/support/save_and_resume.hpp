// A simulation saved to a state file and loaded again as a resume under a scene: the
// path a checkpoint takes, for the exact-resume and "loaded without the effect" tests.
#pragma once
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "protocols/simulation.hpp"

namespace hydem::test {

// `sim` saved (as protocol "test"), then loaded with resume under `scene_yaml`; the
// files live in a temporary folder named after `tag`, removed once loaded.
inline Simulation saved_and_resumed(Simulation& sim, const std::string& scene_yaml, const std::string& tag) {
  const auto dir = std::filesystem::temp_directory_path() / ("hydem_" + tag + "_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::string state = (dir / "saved.h5").string(), scene = (dir / "scene.yaml").string();
  std::ofstream(scene) << scene_yaml;
  sim.save(state, "test", tag + " test");
  Simulation resumed = Simulation::from_files(state, scene, {}, true);
  std::filesystem::remove_all(dir);
  return resumed;
}

}  // namespace hydem::test
