#include "effects/rotation.hpp"

#include "core/parallel.hpp"
#include "core/world.hpp"

namespace hydem {

void Rotation::run(World& w) {
  Particles& p = w.particles;
  const double dt = w.dt;
  parallel::for_range(p.size(), parallel::particle_grain, [&](std::size_t b, std::size_t e) {
    for (std::size_t k = b; k < e; ++k) p.omega[k] += (dt * p.inv_inertia[k]) * p.torque[k];
  });
}

}  // namespace hydem
