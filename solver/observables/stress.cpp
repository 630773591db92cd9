#include "observables/stress.hpp"

#include <Eigen/LU>

#include "core/parallel.hpp"
#include "core/world.hpp"

namespace hydem {
namespace {

StressState from_sum(const World& w, const PairStressSum& total) {
  const double vol = w.cell.volume();
  return StressState{total.s / vol, total.k / vol};
}

}  // namespace

void add_slot_stress(const World& w, std::size_t b, std::size_t e, PairStressSum& sum) {
  const Pairs& c = w.pairs;
  // Rigid bodies: lever arms from the body's centre, not the sphere's (the members'
  // internal forces never appear as contacts), i.e. the carried branch.
  const World::Carriers carriers = w.carriers();
  for (std::size_t q = b; q < e; ++q) {
    if (c.fn[q] <= 0 && !held_apart(c, q)) continue;
    const Vec3& d = c.branch[q];
    add_pair_stress(sum, c.force[q], d, carried_branch(d, c.i[q], c.j[q], carriers.clump_of, carriers.arm), c.kn[q]);
  }
}

StressState love_weber_stress(const World& w) {
  const PairStressSum total = parallel::reduce(
      w.pairs.size(), PairStressSum{},
      [&](std::size_t b, std::size_t e) {
        PairStressSum a;
        add_slot_stress(w, b, e, a);
        return a;
      },
      add_blocks);
  return from_sum(w, total);
}

bool kernel_stress_current(const World& w, const KernelStress* sums) {
  // The kernel decides when it fills the sums (not for clumped scenes, whose members' arms
  // move after it runs: effects/contact_forces.cpp); here only whether they are this step's.
  // A later pair loop that added to the slots' forces (contact dashpots) made them stale.
  return sums && sums->stamp.is_for(w.step, w.pairs.size()) && w.pairs.kernel_forces_stamp.is_for(w.step, w.pairs.size());
}

StressState stress_of_this_step(const World& w, const KernelStress* sums) {
  if (!kernel_stress_current(w, sums)) return love_weber_stress(w);
  PairStressSum total;  // the same combination, in block order, as parallel::reduce
  for (const PairStressSum& b : sums->blocks) total = add_blocks(total, b);
  return from_sum(w, total);
}

}  // namespace hydem
