#include "core/stage.hpp"

#include "core/parallel.hpp"
#include "core/world.hpp"

namespace hydem {

void ParticleStage::run(World& w) {
  prepare(w);
  parallel::for_particles(w.particles.size(), [&](std::size_t b, std::size_t e) { run_particles(w, b, e); });
}

}  // namespace hydem
