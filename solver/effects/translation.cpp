#include "effects/translation.hpp"

#include "core/world.hpp"
#include "loops/particle_sweep.hpp"

namespace hydem {

void Translation::run_particles(World& w, std::size_t b, std::size_t e) {
  Particles& p = w.particles;
  const double dt = w.dt;
  const std::int32_t* body = w.has_clumps() ? w.clump_of.data() : nullptr;  // members move with their clump
  loops::sweep_particles_writing(b, e, [&](std::size_t k) {
    if (body && body[k] >= 0) return;
    p.v[k] += (dt * p.inv_mass[k]) * p.f[k];
    p.x[k] += dt * p.v[k];
  }, {p.v.data(), p.x.data()});
}

}  // namespace hydem
