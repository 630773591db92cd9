#include "core/time_step.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/world.hpp"

namespace hydem {

namespace {
// Smallest Rayleigh time over the spheres (inertial density includes mass scaling) and
// the material of the sphere that sets it.
std::pair<double, int> smallest_rayleigh(const World& w) {
  const Particles& p = w.particles;
  double t = std::numeric_limits<double>::infinity();
  int mat = -1;
  for (std::size_t k = 0; k < p.size(); ++k) {
    const Material& m = w.table.materials[p.material[k]];
    const double tk = m.rayleigh_time(p.radius[k], m.density * m.mass_scale);
    if (tk < t) {
      t = tk;
      mat = p.material[k];
    }
  }
  return {t, mat};
}
}  // namespace

double rayleigh_time_step(const World& w) { return smallest_rayleigh(w).first; }
int rayleigh_limiting_material(const World& w) { return smallest_rayleigh(w).second; }

double choose_time_step(const World& w, const TimeStepSettings& s) {
  if (s.method == "fixed") return s.fixed;
  if (s.method == "stiffness") return s.max_rayleigh * rayleigh_time_step(w);
  return s.safety * rayleigh_time_step(w);
}

}  // namespace hydem
