// A straight periodic force chain of sand and hydrate spheres for the stability tests:
// two grains (radius R, group 0) and two hydrates (radius r, group 1) on the z axis of a
// periodic cell whose z edge closes sand - hydrate - sand - hydrate - (sand image). The
// cell must hold twice the pair cutoff, so one grain per period is not enough.
#pragma once
#include <array>

#include "support/test_world.hpp"

namespace hydem::test {

// overlap_over_r[k]: overlap of contact k (chain order, the last one with the image of
// the first grain) as a fraction of the hydrate radius.
inline World sand_hydrate_chain(double R, double r, const std::array<double, 4>& overlap_over_r) {
  std::vector<Vec3> x;
  std::vector<double> radius = {R, r, R, r};
  double z = 1e-4;
  for (int k = 0; k < 4; ++k) {
    x.push_back(Vec3(3e-4, 3e-4, z));
    z += R + r - overlap_over_r[k] * r;
  }
  World w = cube_world(6e-4, x, radius, {0, 1, 0, 1});
  w.cell.H(2, 2) = z - 1e-4;  // the last step reaches the image of the first grain
  w.cell.H0 = w.cell.H;
  return w;
}

}  // namespace hydem::test
