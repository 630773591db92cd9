#include "effects/cell_deformation.hpp"

#include "core/world.hpp"

namespace hydem {

void CellDeformation::setup(World& w) {
  if (set_L_ && !w.resumed) w.cell.L = L0_;
}

void CellDeformation::prepare(World& w) {
  F_ = w.cell.advance(w.dt);
  for (auto& X : w.clumps.X) X = F_ * X;  // clump centres move with space too
}

void CellDeformation::run_particles(World& w, std::size_t b, std::size_t e) {
  Particles& p = w.particles;
  with_product(F_, [&](auto times_F) {
    for (std::size_t k = b; k < e; ++k) p.x[k] = times_F(p.x[k]);
  });
}

}  // namespace hydem
