// Stable time step. The default estimate is the smallest Rayleigh time over the spheres
// present (inertial density includes mass scaling) times a safety factor; a fixed dt can
// be given instead. `stiffness_limit` measures the central-difference limit
// 2 sqrt(m / sum k) from the current contacts, for reporting and guards.
#pragma once
#include <string>

namespace hydem {

struct World;

struct TimeStepSettings {
  std::string method = "rayleigh";  // rayleigh | fixed
  double safety = 0.3;              // fraction of the Rayleigh time, (0, 1]
  double fixed = 0;                 // [s], method = fixed
};

double rayleigh_time_step(const World& w);           // min Rayleigh time [s], unscaled safety
int rayleigh_limiting_material(const World& w);     // material whose spheres set that minimum
double choose_time_step(const World& w, const TimeStepSettings& s);
double stiffness_limit(const World& w);              // [s], +inf without contacts

}  // namespace hydem
