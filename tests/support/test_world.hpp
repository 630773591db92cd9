// Small worlds built in code for the physics tests.
#pragma once
#include <string>
#include <vector>

#include "core/world.hpp"
#include "protocols/simulation.hpp"
#include "scene/scene.hpp"

namespace hydem::test {

// Paper sand (Table 1) with a chosen friction; effects given as YAML lines.
inline std::string scene_yaml(const std::string& effects, double friction = 0.75, const std::string& extra = "") {
  return "materials:\n"
         "  sand: {shear_modulus: 3.0e10, poisson: 0.27, density: 2600, friction: " +
         std::to_string(friction) +
         "}\n"
         "  hydrate: {shear_modulus: 3.3e9, poisson: 0.317, density: 900, friction: " +
         std::to_string(friction) +
         "}\n"
         "groups:\n  sand: {material: sand}\n  hydrate: {material: hydrate}\n"
         "effects:\n" +
         effects + extra;
}

inline const char* all_effects =
    "  neighbor_list: {skin: 0.5}\n  contact_forces: {}\n  coulomb_friction: {}\n  rotation: {}\n"
    "  translation: {}\n";

// The ids of a group's particles, ascending: after seeding, the sand grains' ids in their
// order before it (seeding merges the hydrates in among them).
inline std::vector<Index> ids_of_group(const World& w, int group) {
  std::vector<Index> ids;
  for (Index k = 0; k < w.particles.size(); ++k)
    if (w.particles.group[k] == group) ids.push_back(k);
  return ids;
}

// A cubic cell of edge `edge` holding the given spheres (group 0 = sand).
inline World cube_world(double edge, const std::vector<Vec3>& x, const std::vector<double>& r,
                        const std::vector<std::uint16_t>& groups = {}) {
  World w;
  w.cell.H = Mat3::Identity() * edge;
  w.cell.H0 = w.cell.H;
  for (std::size_t k = 0; k < x.size(); ++k) w.particles.add(x[k], r[k], 0, groups.empty() ? 0 : groups[k]);
  return w;
}

inline Simulation make_sim(World w, const std::string& yaml, const std::vector<std::string>& overrides = {}) {
  return Simulation::from_world(std::move(w), parse_scene(yaml, "test-scene", overrides));
}

}  // namespace hydem::test
