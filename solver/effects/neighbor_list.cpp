#include "effects/neighbor_list.hpp"

#include <algorithm>

#include "core/world.hpp"

namespace hydem {

void NeighborUpdate::setup(World& w) {
  const auto& r = w.particles.radius;
  const double r_min = r.empty() ? 0.0 : *std::min_element(r.begin(), r.end());
  w.neighbors.skin = skin_factor_ * r_min;
}

void NeighborUpdate::run(World& w) {
  if (w.neighbors.needs_rebuild(w.particles, w.cell)) rebuild_neighbors(w);
}

}  // namespace hydem
