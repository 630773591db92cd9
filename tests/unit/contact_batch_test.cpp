// The contact kernel's batch (laws/contact_batch.hpp), which the compiler vectorises
// across pairs and the loader runs as its AVX2 build where the processor has it, against
// the contact law's pure functions called on Eigen's Vec3 one pair at a time: the same
// bits for every output, on pairs that stick, slide, are new, and whose normal flips.
#include <gtest/gtest.h>

#include <cstring>
#include <random>

#include "laws/contact_batch.hpp"
#include "laws/coulomb_friction.hpp"
#include "laws/hertz_mindlin.hpp"

namespace hydem {
namespace {

struct PairInput {
  Vec3 d, v, wi, wj, n_old, ft;
  double ri, rj;
  hertz_mindlin::PairConstants pc;
};

struct PairOutput {
  double fn, kn, kt, carried2, loss;
  bool sliding;
  Vec3 n, ft, force, ti, tj;
};

// One pair through the pure functions, in the kernel's order.
template <bool Friction, bool Rotation, bool SpringRotates>
PairOutput one_pair(const PairInput& in, double dt) {
  PairOutput o{};
  const double dist = std::sqrt(in.d.squaredNorm());
  const Vec3 nrm = in.d / dist;
  const double overlap = (in.ri + in.rj) - dist;
  const auto hz = hertz_mindlin::normal(in.pc, hertz_mindlin::effective_radius(in.ri, in.rj), overlap);
  o.fn = hz.fn;
  o.kn = hz.kn;
  o.n = nrm;
  Vec3 force = -hz.fn * nrm;
  if constexpr (Friction) {
    const double li = hertz_mindlin::lever(in.ri, overlap), lj = hertz_mindlin::lever(in.rj, overlap);
    Vec3 ft = in.ft;
    if (in.n_old.squaredNorm() > 0) {
      if constexpr (SpringRotates)
        ft = coulomb_friction::carry_rotated(ft, in.n_old, nrm, Rotation,
                                             Rotation ? 0.5 * dt * (in.wi + in.wj).dot(nrm) : 0.0);
      else
        ft = coulomb_friction::carry_projected(ft, nrm);
    }
    Vec3 vrel = in.v;
    if constexpr (Rotation) vrel -= (li * in.wi + lj * in.wj).cross(nrm);
    const Vec3 vt = vrel - vrel.dot(nrm) * nrm;
    o.kt = hertz_mindlin::tangential_stiffness(in.pc, hz.a);
    o.carried2 = ft.squaredNorm();
    const auto sp = coulomb_friction::increment_and_cap(ft, vt, o.kt, dt, in.pc.friction * hz.fn);
    o.loss = sp.loss;
    o.sliding = sp.sliding;
    o.ft = sp.ft;
    force += sp.ft;
    if constexpr (Rotation) {
      const auto tq = coulomb_friction::torques(nrm, sp.ft, li, lj);
      o.ti = tq.on_i;
      o.tj = tq.on_j;
    }
  }
  o.force = force;
  return o;
}

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }
bool same_bits(const Vec3& a, const Vec3& b) {
  return same_bits(a.x(), b.x()) && same_bits(a.y(), b.y()) && same_bits(a.z(), b.z());
}

std::vector<PairInput> pairs_of_every_kind(std::size_t n) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0), pos(0.0, 1.0);
  const auto unit = [&] {
    Vec3 v(u(rng), u(rng), u(rng));
    return Vec3(v / v.norm());
  };
  const auto sand = hertz_mindlin::combine({"sand", 3.0e10, 0.27, 2600, 0.75}, {"hydrate", 3.3e9, 0.317, 900, 0.63});
  std::vector<PairInput> out;
  for (std::size_t k = 0; k < n; ++k) {
    PairInput in;
    in.ri = 1e-4 * (0.5 + pos(rng));
    in.rj = k % 3 ? 2e-5 : in.ri * (0.5 + pos(rng));
    const Vec3 n_now = unit();
    in.d = (in.ri + in.rj) * (1.0 - 1e-3 * pos(rng)) * n_now;
    in.v = 1e-2 * Vec3(u(rng), u(rng), u(rng));
    in.wi = 50.0 * Vec3(u(rng), u(rng), u(rng));
    in.wj = 50.0 * Vec3(u(rng), u(rng), u(rng));
    in.pc = sand;
    switch (k % 4) {
      case 0:  // a new contact: no stored spring, no last normal
        in.n_old.setZero();
        in.ft.setZero();
        break;
      case 1:  // sticks: a small spring in the last plane, nearly the same
        in.n_old = (n_now + 1e-3 * unit()).normalized();
        in.ft = 1e-6 * in.n_old.cross(unit());
        break;
      case 2:  // slides: a spring far beyond the cap
        in.n_old = (n_now + 1e-2 * unit()).normalized();
        in.ft = 10.0 * in.n_old.cross(unit());
        break;
      default:  // the normal flipped: the degenerate rotation keeps the spring
        in.n_old = -n_now;
        in.ft = 1e-4 * n_now.cross(unit());
    }
    out.push_back(in);
  }
  return out;
}

template <bool Friction, bool Rotation, bool SpringRotates>
void expect_batch_matches_one_pair_at_a_time() {
  const double dt = 2.26e-8;
  const auto inputs = pairs_of_every_kind(ContactBatch::capacity - 3);  // a partial batch: the tail
  ContactBatch b;
  b.size = inputs.size();
  for (std::size_t k = 0; k < b.size; ++k) {
    const PairInput& in = inputs[k];
    b.dx[k] = in.d.x(), b.dy[k] = in.d.y(), b.dz[k] = in.d.z();
    b.ri[k] = in.ri, b.rj[k] = in.rj;
    b.e_star[k] = in.pc.e_star, b.g_star[k] = in.pc.g_star, b.mu[k] = in.pc.friction;
    b.vx[k] = in.v.x(), b.vy[k] = in.v.y(), b.vz[k] = in.v.z();
    b.wix[k] = in.wi.x(), b.wiy[k] = in.wi.y(), b.wiz[k] = in.wi.z();
    b.wjx[k] = in.wj.x(), b.wjy[k] = in.wj.y(), b.wjz[k] = in.wj.z();
    b.nx[k] = in.n_old.x(), b.ny[k] = in.n_old.y(), b.nz[k] = in.n_old.z();
    b.ftx[k] = in.ft.x(), b.fty[k] = in.ft.y(), b.ftz[k] = in.ft.z();
  }
  evaluate_contact_batch<Friction, Rotation, SpringRotates>(b, dt);
  int sliding = 0;
  for (std::size_t k = 0; k < b.size; ++k) {
    const PairOutput o = one_pair<Friction, Rotation, SpringRotates>(inputs[k], dt);
    SCOPED_TRACE("pair " + std::to_string(k));
    EXPECT_TRUE(same_bits(b.fn[k], o.fn));
    EXPECT_TRUE(same_bits(b.kn[k], o.kn));
    EXPECT_TRUE(same_bits(Vec3(b.nx[k], b.ny[k], b.nz[k]), o.n));
    EXPECT_TRUE(same_bits(Vec3(b.fx[k], b.fy[k], b.fz[k]), o.force));
    if constexpr (Friction) {
      EXPECT_TRUE(same_bits(Vec3(b.ftx[k], b.fty[k], b.ftz[k]), o.ft));
      EXPECT_TRUE(same_bits(b.kt[k], o.kt));
      EXPECT_TRUE(same_bits(b.carried2[k], o.carried2));
      EXPECT_TRUE(same_bits(b.loss[k], o.loss));
      EXPECT_EQ(b.sliding[k] != 0, o.sliding);
      sliding += o.sliding;
    }
    if constexpr (Rotation && Friction) {
      EXPECT_TRUE(same_bits(Vec3(b.tix[k], b.tiy[k], b.tiz[k]), o.ti));
      EXPECT_TRUE(same_bits(Vec3(b.tjx[k], b.tjy[k], b.tjz[k]), o.tj));
    }
  }
  if constexpr (Friction) {  // every kind was there
    EXPECT_GT(sliding, 0);
    EXPECT_LT(sliding, static_cast<int>(b.size));
  }
}

TEST(ContactBatch, FrictionRotationAndTheRotatedSpringGiveTheScalarLawsBits) {
  expect_batch_matches_one_pair_at_a_time<true, true, true>();
}
TEST(ContactBatch, TheProjectedSpringGivesTheScalarLawsBits) { expect_batch_matches_one_pair_at_a_time<true, true, false>(); }
TEST(ContactBatch, FrictionWithoutRotationGivesTheScalarLawsBits) {
  expect_batch_matches_one_pair_at_a_time<true, false, true>();
  expect_batch_matches_one_pair_at_a_time<true, false, false>();
}
TEST(ContactBatch, TheNormalForceAloneGivesTheScalarLawsBits) {
  expect_batch_matches_one_pair_at_a_time<false, true, true>();
  expect_batch_matches_one_pair_at_a_time<false, false, true>();
}

}  // namespace
}  // namespace hydem
