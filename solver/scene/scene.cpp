#include "scene/scene.hpp"

#include <fstream>
#include <limits>
#include <sstream>

#include "core/error.hpp"
#include "scene/effect_registry.hpp"
#include "scene/params.hpp"

namespace hydem {
namespace {

constexpr double inf = std::numeric_limits<double>::infinity();

Material read_material(Params p, const std::string& name) {
  Material m;
  m.name = name;
  m.shear_modulus = p.required_number("shear_modulus", 0, inf, true);
  m.poisson = p.required_number("poisson", -1, 0.5, true, true);
  m.density = p.required_number("density", 0, inf, true);
  m.friction = p.number("friction", 0.0, 0, inf);
  p.finish();
  return m;
}

std::vector<std::string> split_path(const std::string& path) {
  std::vector<std::string> parts;
  std::stringstream ss(path);
  std::string part;
  while (std::getline(ss, part, '.')) parts.push_back(part);
  return parts;
}

}  // namespace

bool Scene::declares(const std::string& effect) const {
  for (const auto& e : effects)
    if (e.name == effect) return true;
  return false;
}

std::string Scene::resolved_text() const {
  YAML::Emitter out;
  out << root;
  return out.c_str();
}

void apply_override(YAML::Node& root, const std::string& assignment, const std::string& label) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0)
    throw input_error(label, assignment, "override must look like key.path=value");
  const std::string path = assignment.substr(0, eq);
  const std::string value = assignment.substr(eq + 1);
  const auto parts = split_path(path);
  if (parts.size() >= 3 && parts[0] == "effects") {
    const YAML::Node effects = root["effects"];
    if (!effects || !effects[parts[1]])
      throw input_error(label, path, "parameter for an undeclared effect '" + parts[1] +
                                         "' (declare it in the scene's effects)");
  }
  YAML::Node parsed;
  try {
    parsed = YAML::Load(value);
  } catch (const YAML::Exception& e) {
    throw input_error(label, path, std::string("value is not valid YAML: ") + e.what());
  }
  // Walk down with fresh handles (yaml-cpp nodes are references; reassigning a handle
  // would overwrite the node it refers to).
  std::vector<YAML::Node> chain{root};
  for (std::size_t k = 0; k + 1 < parts.size(); ++k) {
    YAML::Node next = chain.back()[parts[k]];
    if (next && !next.IsMap() && !next.IsNull())
      throw input_error(label, path, "'" + parts[k] + "' is not a mapping");
    chain.push_back(next);
  }
  chain.back()[parts.back()] = parsed;
}

Scene parse_scene(const std::string& yaml_text, const std::string& label, const std::vector<std::string>& overrides) {
  Scene s;
  s.file = label;
  try {
    s.root = YAML::Load(yaml_text);
  } catch (const YAML::ParserException& e) {
    throw input_error(label, "line " + std::to_string(e.mark.line + 1), std::string("malformed YAML: ") + e.msg);
  }
  if (!s.root || s.root.IsNull()) s.root = YAML::Node(YAML::NodeType::Map);
  if (!s.root.IsMap()) throw input_error(label, "", "a scene must be a YAML mapping");
  for (const auto& o : overrides) apply_override(s.root, o, label + " (--set)");

  Params top(s.root, label, "");
  Params mats = top.child("materials");
  for (const auto& name : mats.keys()) s.table.materials.push_back(read_material(mats.child(name), name));
  mats.finish();
  if (s.table.materials.empty()) throw input_error(label, "materials", "at least one material is required");

  Params groups = top.child("groups");
  for (const auto& name : groups.keys()) {
    Params g = groups.child(name);
    std::vector<std::string> names;
    for (const auto& m : s.table.materials) names.push_back(m.name);
    Group grp;
    grp.name = name;
    grp.material = s.table.material_index(g.text("material", names.front(), names));
    g.finish();
    s.table.groups.push_back(grp);
  }
  groups.finish();
  if (s.table.groups.empty()) throw input_error(label, "groups", "at least one group is required");
  if (s.table.groups.size() > 65535 || s.table.materials.size() > 65535)
    throw input_error(label, "groups", "too many groups or materials (at most 65535)");

  Params effects = top.child("effects");
  for (const auto& name : effects.keys()) {
    if (!find_effect(name)) {
      std::string list;
      for (const auto& row : effect_table()) list += (list.empty() ? "" : ", ") + std::string(row.name);
      throw input_error(label, "effects." + name, "unknown effect (known: " + list + ")");
    }
    effects.child(name);  // parameters are checked by the effect's registry row
    s.effects.push_back({name, s.root["effects"][name]});
  }
  effects.finish();

  Params ts = top.child("timestep");
  s.timestep.method = ts.text("method", "rayleigh", {"rayleigh", "fixed", "stiffness"});
  const bool stiffness = s.timestep.method == "stiffness";
  // Of the Rayleigh time at most 1; of the contact estimate below 2, the limit of a
  // particle between immobile neighbours.
  s.timestep.safety = ts.number("safety", stiffness ? 0.7 : 0.3, 0, stiffness ? 2 : 1, true, stiffness);
  s.timestep.fixed = ts.number("dt", 0.0, 0, inf, true, false);
  if (s.timestep.method == "fixed" && !ts.has("dt"))
    throw input_error(label, "timestep.dt", "is required when timestep.method is fixed (allowed: (0, inf))");
  for (const char* key : {"every", "max_rayleigh"})
    if (!stiffness && ts.has(key))
      throw input_error(label, std::string("timestep.") + key, "applies only to method: stiffness");
  s.timestep.every = static_cast<int>(ts.integer("every", s.timestep.every, 1, 1000000));
  s.timestep.max_rayleigh = ts.number("max_rayleigh", s.timestep.max_rayleigh, 0, 10, true, false);
  ts.finish();

  Params gd = top.child("guards");
  const GuardSettings guard_defaults;  // the defaults live once, in core/guards.hpp
  s.guards.enabled = gd.flag("enabled", guard_defaults.enabled);
  s.guards.max_overlap = gd.number("max_overlap", guard_defaults.max_overlap, 0, 1, true);
  s.guards.every = static_cast<int>(gd.integer("every", guard_defaults.every, 0, 1000000));
  gd.finish();

  top.finish();
  return s;
}

Scene load_scene(const std::string& path, const std::vector<std::string>& overrides) {
  std::ifstream in(path);
  if (!in) throw io_error(path, "cannot open scene file");
  std::stringstream buf;
  buf << in.rdbuf();
  return parse_scene(buf.str(), path, overrides);
}

}  // namespace hydem
