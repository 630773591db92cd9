#include "effects/rotation.hpp"

#include "core/world.hpp"
#include "loops/particle_sweep.hpp"

namespace hydem {

void Rotation::run_particles(World& w, std::size_t b, std::size_t e) {
  Particles& p = w.particles;
  const double dt = w.dt;
  const std::int32_t* body = w.has_clumps() ? w.clump_of.data() : nullptr;  // members spin with their clump
  loops::sweep_particles_writing(b, e, [&](std::size_t k) {
    if (!body || body[k] < 0) p.omega[k] += (dt * p.inv_inertia[k]) * p.torque[k];
  }, {p.omega.data()});
}

}  // namespace hydem
