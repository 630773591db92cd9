// The time step. `rayleigh`: the smallest Rayleigh time over the spheres present
// (inertial density includes mass scaling) times a safety factor, fixed for the run.
// `fixed`: a given dt. `stiffness`: from the contacts the sample has, recomputed during
// the run (stepping/stiffness_time_step.hpp); chosen at assembly once the pairs exist.
#pragma once
#include <string>

namespace hydem {

struct World;

struct TimeStepSettings {
  std::string method = "rayleigh";  // rayleigh | fixed | stiffness
  double safety = 0.3;              // rayleigh: of the Rayleigh time, (0, 1]; stiffness: of the
                                    // contact estimate, (0, 2)
  double fixed = 0;                 // [s], method = fixed
  int every = 10;                   // stiffness: recomputed after every this many steps
  double max_rayleigh = 1.0;        // stiffness: never above this x the Rayleigh time (few contacts)
};

double rayleigh_time_step(const World& w);           // min Rayleigh time [s], unscaled safety
int rayleigh_limiting_material(const World& w);     // material whose spheres set that minimum
// The step for rayleigh and fixed; for stiffness the Rayleigh cap (the stage refines it).
double choose_time_step(const World& w, const TimeStepSettings& s);

}  // namespace hydem
