// Materials table (paper Table 1) and particle groups. A group names a set of particles
// that share a material and can be addressed by effects (e.g. "hydrate").
#pragma once
#include <cmath>
#include <string>
#include <vector>

namespace hydem {

struct Material {
  std::string name;
  double shear_modulus = 0;  // G [Pa]
  double poisson = 0;        // nu [-], in (-1, 0.5)
  double density = 0;        // rho [kg/m^3]
  double friction = 0;       // mu [-]
  double mass_scale = 1;     // inertial mass factor (effect mass_scaling), >= 1
  double young() const { return 2.0 * shear_modulus * (1.0 + poisson); }
  // Rayleigh wave time of a sphere of this material: pi r sqrt(rho/G) / (0.1631 nu + 0.8766),
  // with rho the inertial density (mass scaling included).
  double rayleigh_time(double radius, double inertial_density) const {
    return 3.141592653589793 * radius * std::sqrt(inertial_density / shear_modulus) / (0.1631 * poisson + 0.8766);
  }
};

struct Group {
  std::string name;
  int material = 0;  // index into the materials table
};

struct MaterialTable {
  std::vector<Material> materials;
  std::vector<Group> groups;

  int material_index(const std::string& name) const {
    for (std::size_t i = 0; i < materials.size(); ++i)
      if (materials[i].name == name) return static_cast<int>(i);
    return -1;
  }
  int group_index(const std::string& name) const {
    for (std::size_t i = 0; i < groups.size(); ++i)
      if (groups[i].name == name) return static_cast<int>(i);
    return -1;
  }
};

}  // namespace hydem
