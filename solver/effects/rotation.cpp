#include "effects/rotation.hpp"

#include "core/parallel.hpp"
#include "core/prefetch.hpp"
#include "core/world.hpp"

namespace hydem {

void Rotation::run_particles(World& w, std::size_t b, std::size_t e) {
  Particles& p = w.particles;
  const double dt = w.dt;
  const std::int32_t* body = w.has_clumps() ? w.clump_of.data() : nullptr;  // members spin with their clump
  // At 2+ threads another core's pair loop read some of these spins.
  const bool ask_early = parallel::threads() > 1 && can_prefetch_for_write();
  sweep_writing<Vec3>(b, e, ask_early, [&](std::size_t k) {
    if (!body || body[k] < 0) p.omega[k] += (dt * p.inv_inertia[k]) * p.torque[k];
  }, p.omega.data());
}

}  // namespace hydem
