// A scene file declares materials, particle groups, effects (with their parameters) and
// the time-step rule. `--set key.path=value` overrides are applied to the YAML tree
// before anything is read, so they are validated exactly like the file.
#pragma once
#include <yaml-cpp/yaml.h>

#include <string>
#include <vector>

#include "core/guards.hpp"
#include "core/materials.hpp"
#include "core/time_step.hpp"

namespace hydem {

struct EffectDecl {
  std::string name;
  YAML::Node params;
};

struct Scene {
  std::string file;  // for messages
  MaterialTable table;
  std::vector<EffectDecl> effects;  // as declared
  TimeStepSettings timestep;
  GuardSettings guards;
  YAML::Node root;                  // resolved tree (after overrides)

  bool declares(const std::string& effect) const;
  std::string resolved_text() const;  // YAML of the resolved tree, for provenance
};

Scene load_scene(const std::string& path, const std::vector<std::string>& overrides = {});
Scene parse_scene(const std::string& yaml_text, const std::string& label,
                  const std::vector<std::string>& overrides = {});

// "a.b.c=value": value is parsed as YAML (so numbers, lists and maps work).
void apply_override(YAML::Node& root, const std::string& assignment, const std::string& label);

}  // namespace hydem
