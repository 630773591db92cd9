// The contact law's pure functions (laws/hertz_mindlin.hpp, laws/coulomb_friction.hpp)
// against closed forms; the kernel calls these and nothing else (hertz_mindlin_test.cpp
// checks the kernel's forces against the same closed forms).
#include <gtest/gtest.h>

#include <cmath>

#include "laws/coulomb_friction.hpp"
#include "laws/hertz_mindlin.hpp"

namespace hydem {
namespace {

const Material sand{"sand", 3.0e10, 0.27, 2600, 0.75};
const Material hydrate{"hydrate", 3.3e9, 0.317, 900, 0.5};

TEST(ContactLaw, NormalForceStiffnessAndEnergyAreHertz) {
  const auto c = hertz_mindlin::combine(sand, hydrate);
  const double rs = hertz_mindlin::effective_radius(1e-4, 2e-5);
  EXPECT_DOUBLE_EQ(rs, 1e-4 * 2e-5 / 1.2e-4);
  for (double u : {1e-9, 1e-8, 1e-7, 1e-6}) {
    const auto n = hertz_mindlin::normal(c, rs, u);
    EXPECT_NEAR(n.a / std::sqrt(rs * u), 1.0, 1e-15);
    EXPECT_NEAR(n.fn / (4.0 / 3.0 * c.e_star * std::sqrt(rs) * std::pow(u, 1.5)), 1.0, 1e-14);
    // k_n is dF_n/du: against a central difference.
    const double h = 1e-6 * u;
    const double dfdu = (hertz_mindlin::normal(c, rs, u + h).fn - hertz_mindlin::normal(c, rs, u - h).fn) / (2 * h);
    EXPECT_NEAR(n.kn / dfdu, 1.0, 1e-6);
    // The spring energy is the integral of F_n du (Simpson on 200 panels).
    double work = 0;
    const int m = 200;
    for (int k = 0; k <= m; ++k) {
      const double w = (k == 0 || k == m) ? 1 : (k % 2 ? 4 : 2);
      work += w * hertz_mindlin::normal(c, rs, u * k / m).fn;
    }
    work *= u / m / 3;
    EXPECT_NEAR(hertz_mindlin::normal_energy(n.fn, u) / work, 1.0, 1e-4);
    // Mindlin: k_t = 8 G* a, and the energy from k_n is the same as from k_t.
    const double kt = hertz_mindlin::tangential_stiffness(c, n.a);
    EXPECT_NEAR(kt / (8 * c.g_star * std::sqrt(rs * u)), 1.0, 1e-15);
    EXPECT_NEAR(hertz_mindlin::tangential_energy_from_kn(c, 4e-6, n.kn) / hertz_mindlin::tangential_energy(4e-6, kt),
                1.0, 1e-14);
  }
  EXPECT_EQ(hertz_mindlin::normal(c, rs, 0.0).fn, 0.0);
  EXPECT_EQ(hertz_mindlin::tangential_stiffness(c, hertz_mindlin::normal(c, rs, 0.0).a), 0.0);
  EXPECT_DOUBLE_EQ(hertz_mindlin::lever(1e-4, 2e-6), 0.99e-4);
}

TEST(ContactLaw, TheSpringIsElasticBelowTheCapAndSlidesAtIt) {
  const Vec3 vt(0.01, -0.02, 0);
  const double kt = 2e5, dt = 1e-7;
  const auto elastic = coulomb_friction::increment_and_cap(Vec3(1e-4, 0, 0), vt, kt, dt, 1.0);
  EXPECT_FALSE(elastic.sliding);
  EXPECT_EQ(elastic.loss, 0.0);
  EXPECT_TRUE(elastic.ft.isApprox(Vec3(1e-4, 0, 0) + kt * dt * vt, 1e-15));
  // Trial force 5e-4 N against a cap of 2e-4 N: capped along the trial direction, and the
  // work lost is the spring's release from the trial to the cap, (|trial| - cap) cap / k_t.
  const Vec3 start(5e-4, 0, 0);
  const auto slide = coulomb_friction::increment_and_cap(start, Vec3(Vec3::Zero()), kt, dt, 2e-4);
  EXPECT_TRUE(slide.sliding);
  EXPECT_NEAR(slide.ft.norm(), 2e-4, 1e-18);
  EXPECT_NEAR(slide.ft.normalized().dot(start.normalized()), 1.0, 1e-15);
  EXPECT_NEAR(slide.loss, (5e-4 - 2e-4) * 2e-4 / kt, 1e-20);
}

TEST(ContactLaw, TheSpringFollowsItsPlaneAndTheTorquesTheirLevers) {
  const Vec3 n_old(0, 0, 1), n = Vec3(0.1, 0, 1).normalized();
  const Vec3 ft(1e-3, 2e-3, 0);
  // Rotated rigidly with the plane: length kept, in the new plane.
  const Vec3 rot = coulomb_friction::carry_rotated(ft, n_old, n, false, 0.0);
  EXPECT_NEAR(rot.norm() / ft.norm(), 1.0, 1e-12);
  EXPECT_NEAR(rot.dot(n), 0.0, 1e-18);
  // A twist by asin(s) about n turns the spring by that angle within the plane.
  const double s = 0.01;
  const Vec3 twisted = coulomb_friction::carry_rotated(ft, n_old, n, true, s);
  EXPECT_NEAR(twisted.norm() / ft.norm(), 1.0, 1e-12);
  EXPECT_NEAR(std::asin(rot.cross(twisted).dot(n) / (rot.norm() * twisted.norm())), std::asin(s), 1e-9);
  // Projected: in the plane, length kept.
  const Vec3 proj = coulomb_friction::carry_projected(ft, n);
  EXPECT_NEAR(proj.dot(n), 0.0, 1e-18);
  EXPECT_NEAR(proj.norm() / ft.norm(), 1.0, 1e-12);
  // Torques l n x F_t about each centre.
  const auto t = coulomb_friction::torques(n, rot, 1e-4, 2e-5);
  EXPECT_TRUE(t.on_i.isApprox(1e-4 * n.cross(rot), 1e-15));
  EXPECT_TRUE(t.on_j.isApprox(2e-5 * n.cross(rot), 1e-15));
}

}  // namespace
}  // namespace hydem
