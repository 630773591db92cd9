// The contact law (Hertz normal, Mindlin spring with its Coulomb cap, torques) over a
// batch of touching pairs held as structure of arrays: the contact kernel gathers each
// pair's inputs into a batch, evaluates it, and scatters the results to the pair store.
// The evaluation is one loop without control flow that calls the law's pure functions
// (hertz_mindlin.hpp, coulomb_friction.hpp) on PlainVec3, so the compiler vectorises it
// across pairs; it is built for AVX2 and for the baseline, and the loader picks one for
// the processor (GCC's target_clones). Every lane does the scalar law's IEEE operations
// in its order, without contraction, so both builds and the scalar functions give the
// same bits.
#pragma once
#include <cstddef>
#include <cstdint>

namespace hydem {

struct ContactBatch {
  static constexpr std::size_t capacity = 64;  // 64 pairs: the batch stays in L1
  std::size_t size = 0;

  // Inputs, per pair.
  double dx[capacity], dy[capacity], dz[capacity];  // branch x_j + H n - x_i [m]
  double ri[capacity], rj[capacity];                 // radii [m]
  double e_star[capacity], g_star[capacity], mu[capacity];  // the pair's constants
  double vx[capacity], vy[capacity], vz[capacity];    // v_j - v_i, affine part included [m/s]
  double wix[capacity], wiy[capacity], wiz[capacity];  // spins (with rotation) [rad/s]
  double wjx[capacity], wjy[capacity], wjz[capacity];
  double nx[capacity], ny[capacity], nz[capacity];  // in: last step's normal (0: new); out: this step's
  double ftx[capacity], fty[capacity], ftz[capacity];  // in: stored spring; out: this step's [N]

  // Outputs, per pair.
  double fn[capacity], kn[capacity];             // normal force [N], stiffness [N/m]
  double fx[capacity], fy[capacity], fz[capacity];  // total force on i [N]
  double tix[capacity], tiy[capacity], tiz[capacity];  // torques about i and j (with rotation) [N m]
  double tjx[capacity], tjy[capacity], tjz[capacity];
  double kt[capacity];                 // tangential stiffness [N/m]
  double carried2[capacity];           // |spring carried to this plane|^2, before the increment [N^2]
  double loss[capacity];               // work lost to sliding [J]
  std::uint8_t sliding[capacity];      // the cap acted

  // Pair b's entry of the component arrays x, y, z.
  static void put(double* x, double* y, double* z, std::size_t b, double vx, double vy, double vz) {
    x[b] = vx;
    y[b] = vy;
    z[b] = vz;
  }
};

// Evaluates the batch's pairs: Friction adds the Mindlin spring (coulomb_friction),
// Rotation the spins' part of the slip and the torques, SpringRotates carries the spring
// by rotation (else by projection).
template <bool Friction, bool Rotation, bool SpringRotates>
void evaluate_contact_batch(ContactBatch& b, double dt);

}  // namespace hydem
