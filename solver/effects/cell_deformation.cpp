#include "effects/cell_deformation.hpp"

#include "core/parallel.hpp"
#include "core/world.hpp"

namespace hydem {

void CellDeformation::setup(World& w) {
  if (set_L_ && !w.resumed) w.cell.L = L0_;
}

void CellDeformation::run(World& w) {
  const Mat3 F = w.cell.advance(w.dt);
  Particles& p = w.particles;
  parallel::for_particles(p.size(), [&](std::size_t b, std::size_t e) {
    for (std::size_t k = b; k < e; ++k) p.x[k] = F * p.x[k];
  });
  for (auto& X : w.clumps.X) X = F * X;  // clump centres move with space too
}

}  // namespace hydem
