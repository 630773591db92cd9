// The Love–Weber pair sum and its servo stiffness, block by block (observables/stress.hpp
// has the formulas). One definition of a pair's term serves both places that form the
// sum: the full pass over the pair store (love_weber_stress) and the contact kernel,
// which adds each touching pair's term while the pair's force is still in registers
// when the stress servo asked for it (KernelStress). Both sum the pairs of a reduction
// block in slot order and the blocks in block order, so the two agree bit for bit.
#pragma once
#include <cstdint>
#include <vector>

#include "core/kernel_stamp.hpp"
#include "core/types.hpp"

namespace hydem {

struct PairStressSum {
  Mat3 s = Mat3::Zero();  // sum of -force (x) carried branch [N m]
  Vec3 k = Vec3::Zero();  // sum of k_n d_k^4 / |d|^2 [N m]
};

// One touching pair: force on i, branch d = x_j + H n - x_i, carried = d between body
// centres (d itself for single spheres), kn = dF_n/du_n.
inline void add_pair_stress(PairStressSum& a, const Vec3& force, const Vec3& d, const Vec3& carried, double kn) {
  // a.s -= force * carried^T (force on j is -force), written out element by element:
  // Eigen's outer product went through a stack temporary whose 8- and 16-byte stores the
  // subtraction read back as 16-byte loads, a failed store-to-load forward per pair. Same
  // operations, same bits.
  for (int col = 0; col < 3; ++col)
    for (int row = 0; row < 3; ++row) a.s(row, col) -= force[row] * carried[col];
  const double d2 = d.squaredNorm();
  const Vec3 d4 = d.array().square().square();
  a.k += (kn / d2) * d4;
}

inline PairStressSum add_blocks(const PairStressSum& x, const PairStressSum& y) {
  PairStressSum r;
  r.s = x.s + y.s;
  r.k = x.k + y.k;
  return r;
}

// The block sums the contact kernel formed at `step` over `pairs` slots; the contact
// stage owns them and forms them once a stress servo reads them (assembly wires the two),
// unless the scene has clumps: a clump member's carried branch uses its arm, which moves
// in the integrate phase before the servo runs, so clumped scenes take the full pass.
struct KernelStress {
  KernelStamp stamp;
  std::vector<PairStressSum> blocks;
};

}  // namespace hydem
