#include "observables/stress.hpp"

#include <Eigen/LU>

#include "core/parallel.hpp"
#include "core/world.hpp"

namespace hydem {

StressState love_weber_stress(const World& w) {
  const Pairs& c = w.pairs;
  // Rigid bodies: lever arms from the body's centre, not the sphere's (the members'
  // internal forces never appear as contacts), i.e. the carried branch.
  const World::Carriers carriers = w.carriers();
  struct Acc {
    Mat3 s = Mat3::Zero();
    Vec3 k = Vec3::Zero();
  };
  const Acc total = parallel::reduce(
      c.size(), Acc{},
      [&](std::size_t b, std::size_t e) {
        Acc a;
        for (std::size_t q = b; q < e; ++q) {
          if (c.fn[q] <= 0) continue;
          const Vec3& d = c.branch[q];
          a.s -= c.force[q] * carried_branch(d, c.i[q], c.j[q], carriers.clump_of, carriers.arm).transpose();  // force on j is -force[q]
          const double d2 = d.squaredNorm();
          const Vec3 d4 = d.array().square().square();
          a.k += (c.kn[q] / d2) * d4;
        }
        return a;
      },
      [](const Acc& x, const Acc& y) {
        Acc r;
        r.s = x.s + y.s;
        r.k = x.k + y.k;
        return r;
      });
  const double vol = w.cell.volume();
  return StressState{total.s / vol, total.k / vol};
}

}  // namespace hydem
