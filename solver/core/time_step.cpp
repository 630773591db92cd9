#include "core/time_step.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/parallel.hpp"
#include "core/world.hpp"
#include "effects/hertz_mindlin.hpp"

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
    const double scale = p.material[k] < w.mass_scale.size() ? w.mass_scale[p.material[k]] : 1.0;
    const double tk = hertz_mindlin::rayleigh_time(p.radius[k], m.density * scale, m.shear_modulus, m.poisson);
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
  return s.safety * rayleigh_time_step(w);
}

double stiffness_limit(const World& w) {
  const Particles& p = w.particles;
  const Pairs& c = w.pairs;
  return parallel::reduce(
      p.size(), std::numeric_limits<double>::infinity(),
      [&](std::size_t b, std::size_t e) {
        double t = std::numeric_limits<double>::infinity();
        for (std::size_t k = b; k < e; ++k) {
          double kt = 0;
          for (Index s = c.offset[k]; s < c.offset[k + 1]; ++s) kt += c.kn[c.incident[s] & ~Pairs::j_side];
          if (kt > 0) t = std::min(t, 2.0 * std::sqrt(1.0 / (p.inv_mass[k] * kt)));
        }
        return t;
      },
      [](double a, double b) { return std::min(a, b); });
}

}  // namespace hydem
