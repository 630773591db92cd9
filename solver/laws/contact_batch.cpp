#include "laws/contact_batch.hpp"

#include <cmath>

#include "core/plain_vec3.hpp"
#include "laws/coulomb_friction.hpp"
#include "laws/hertz_mindlin.hpp"

namespace hydem {

// Built with -fno-trapping-math and -fno-math-errno (solver/CMakeLists.txt), which let the
// compiler evaluate both sides of a select and vectorise sqrt; neither changes a result.
template <bool Friction, bool Rotation, bool SpringRotates>
__attribute__((target_clones("avx2", "default"))) void evaluate_contact_batch(ContactBatch& b, double dt) {
  const std::size_t n = b.size;
  for (std::size_t k = 0; k < n; ++k) {
    const PlainVec3 d{b.dx[k], b.dy[k], b.dz[k]};
    const double ri = b.ri[k], rj = b.rj[k];
    const double dist = std::sqrt(d.squaredNorm());
    const PlainVec3 nrm = d / dist;
    const double overlap = hertz_mindlin::overlap(ri, rj, dist);
    const hertz_mindlin::PairConstants pc{b.e_star[k], b.g_star[k], b.mu[k]};
    const hertz_mindlin::Normal hz = hertz_mindlin::normal(pc, hertz_mindlin::effective_radius(ri, rj), overlap);
    b.fn[k] = hz.fn;
    b.kn[k] = hz.kn;
    PlainVec3 force = -hz.fn * nrm;
    if constexpr (Friction) {
      const PlainVec3 stored{b.ftx[k], b.fty[k], b.ftz[k]};
      const PlainVec3 n_old{b.nx[k], b.ny[k], b.nz[k]};
      const PlainVec3 wi{b.wix[k], b.wiy[k], b.wiz[k]}, wj{b.wjx[k], b.wjy[k], b.wjz[k]};
      const double li = hertz_mindlin::lever(ri, overlap), lj = hertz_mindlin::lever(rj, overlap);
      PlainVec3 carried;
      if constexpr (SpringRotates)
        carried = coulomb_friction::carry_rotated(stored, n_old, nrm, Rotation,
                                                  Rotation ? 0.5 * dt * (wi + wj).dot(nrm) : 0.0);
      else
        carried = coulomb_friction::carry_projected(stored, nrm);
      const PlainVec3 ft = coulomb_friction::select(n_old.squaredNorm() > 0, carried, stored);  // a new contact has none
      PlainVec3 vrel{b.vx[k], b.vy[k], b.vz[k]};
      if constexpr (Rotation) vrel -= (li * wi + lj * wj).cross(nrm);
      const PlainVec3 vt = vrel - vrel.dot(nrm) * nrm;
      const double kt = hertz_mindlin::tangential_stiffness(pc, hz.a);
      const auto sp = coulomb_friction::increment_and_cap(ft, vt, kt, dt, pc.friction * hz.fn);
      b.kt[k] = kt;
      b.carried2[k] = ft.squaredNorm();
      b.loss[k] = sp.loss;
      b.sliding[k] = sp.sliding;
      b.ftx[k] = sp.ft.x;
      b.fty[k] = sp.ft.y;
      b.ftz[k] = sp.ft.z;
      force += sp.ft;
      if constexpr (Rotation) {
        const auto tq = coulomb_friction::torques(nrm, sp.ft, li, lj);
        b.tix[k] = tq.on_i.x;
        b.tiy[k] = tq.on_i.y;
        b.tiz[k] = tq.on_i.z;
        b.tjx[k] = tq.on_j.x;
        b.tjy[k] = tq.on_j.y;
        b.tjz[k] = tq.on_j.z;
      }
    }
    b.nx[k] = nrm.x;
    b.ny[k] = nrm.y;
    b.nz[k] = nrm.z;
    b.fx[k] = force.x;
    b.fy[k] = force.y;
    b.fz[k] = force.z;
  }
}

template void evaluate_contact_batch<true, true, true>(ContactBatch&, double);
template void evaluate_contact_batch<true, true, false>(ContactBatch&, double);
template void evaluate_contact_batch<true, false, true>(ContactBatch&, double);
template void evaluate_contact_batch<true, false, false>(ContactBatch&, double);
template void evaluate_contact_batch<false, true, true>(ContactBatch&, double);
template void evaluate_contact_batch<false, false, true>(ContactBatch&, double);

}  // namespace hydem
