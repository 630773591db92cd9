#include "effects/cell_deformation.hpp"

#include "core/world.hpp"

namespace hydem {

void CellDeformation::setup(World& w) {
  if (set_L_ && !w.resumed) w.cell.L = L0_;
}

void CellDeformation::prepare(World& w) {
  F_ = w.cell.advance(w.dt);
  F_diagonal_ = is_diagonal(F_);
  for (auto& X : w.clumps.X) X = F_ * X;  // clump centres move with space too
}

void CellDeformation::run_particles(World& w, std::size_t b, std::size_t e) {
  Particles& p = w.particles;
  if (F_diagonal_) {  // the same bits for finite positions (is_diagonal), a third of the work
    const Vec3 f = F_.diagonal();
    for (std::size_t k = b; k < e; ++k) p.x[k] = f.cwiseProduct(p.x[k]);
    return;
  }
  const Mat3 F = F_;
  for (std::size_t k = b; k < e; ++k) p.x[k] = F * p.x[k];
}

}  // namespace hydem
