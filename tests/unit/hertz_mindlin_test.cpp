// Hertz normal force, Mindlin stiffness, action = reaction.
#include <gtest/gtest.h>

#include <cmath>

#include "effects/contact_forces.hpp"
#include "laws/hertz_mindlin.hpp"
#include "support/test_world.hpp"

namespace hydem {
namespace {

using test::cube_world;
using test::make_sim;
using test::scene_yaml;

TEST(HertzMindlin, NormalForceMatchesClosedFormOverSixDecades) {
  const double R1 = 1.0e-4, R2 = 0.6e-4;
  for (double rel = 1e-9; rel <= 1.0001e-3; rel *= 10) {
    const double u = rel * R2;
    const Vec3 c(1e-3, 1e-3, 1e-3);
    World w = cube_world(2e-3, {c, c + Vec3(R1 + R2 - u, 0, 0)}, {R1, R2});
    Simulation s = make_sim(std::move(w), scene_yaml("  neighbor_list: {}\n  contact_forces: {}\n"));
    ContactForces::evaluate(s.world, contact_law_of(s.pipeline), ContactForces::pair_table(s.world));
    const Material& m = s.world.table.materials[0];
    const double E = 1.0 / (2 * (1 - m.poisson * m.poisson) / m.young());
    const double Rs = R1 * R2 / (R1 + R2);
    // Overlap as the kernel sees it (positions are rounded to doubles).
    const Vec3 d = s.world.particles.x[1] - s.world.particles.x[0];
    const double u_eff = R1 + R2 - d.norm();
    const double expected = 4.0 / 3.0 * E * std::sqrt(Rs) * std::pow(u_eff, 1.5);
    const double got = -s.world.particles.f[0].x();
    EXPECT_NEAR(got / expected, 1.0, 1e-9) << "relative overlap " << rel;
    EXPECT_NEAR(u_eff / u, 1.0, rel < 1e-8 ? 1e-3 : 1e-6);
  }
}

TEST(HertzMindlin, EffectiveModuliAreThePapersSandAndHydratesValues) {
  // Sand and hydrate of Table 1. The reference values were computed in exact rational
  // arithmetic from SPEC's forms (1/E* = sum (1 - nu^2)/E, E = 2G(1 + nu); 1/G* = sum
  // (2 - nu)/G), not with the code's expressions; they hold to rounding.
  Material a{"a", 3.0e10, 0.27, 2600, 0.75}, b{"b", 3.3e9, 0.317, 900, 0.3};
  const auto c = hertz_mindlin::combine(a, b);
  EXPECT_NEAR(c.e_star / 8646665793.26608, 1.0, 1e-14);
  EXPECT_NEAR(c.g_star / 1761597181.4445097, 1.0, 1e-14);
  EXPECT_EQ(c.friction, 0.3);
  // Two equal spheres: E* = E / (2 (1 - nu^2)) and G* = G / (2 (2 - nu)).
  const auto same = hertz_mindlin::combine(a, a);
  EXPECT_NEAR(same.e_star / (2 * 3.0e10 * 1.27 / (2 * (1 - 0.27 * 0.27))), 1.0, 1e-14);
  EXPECT_NEAR(same.g_star / (3.0e10 / (2 * (2 - 0.27))), 1.0, 1e-14);
  // Order does not matter.
  EXPECT_EQ(hertz_mindlin::combine(b, a).e_star, c.e_star);
  EXPECT_EQ(hertz_mindlin::combine(b, a).g_star, c.g_star);
}

TEST(HertzMindlin, HydrateFrictionAboveTheSandsActsAsTheSandsOnSandHydrateContacts) {
  const Material sand{"sand", 3.0e10, 0.27, 2600, 0.75};
  for (double delta : {0.75, 1.0, 2.0}) {
    const Material hyd{"hydrate", 3.3e9, 0.317, 900, delta};
    EXPECT_EQ(hertz_mindlin::combine(sand, hyd).friction, 0.75);
    EXPECT_EQ(hertz_mindlin::combine(hyd, sand).friction, 0.75);
    EXPECT_EQ(hertz_mindlin::combine(hyd, hyd).friction, delta);  // hydrate-hydrate: their own
  }
}

TEST(HertzMindlin, TangentialStiffnessIsMindlin) {
  // One step with a purely tangential relative velocity: F_t = k_t v dt.
  const double R = 1.0e-4, u = 1e-6;
  const Vec3 c(1e-3, 1e-3, 1e-3);
  World w = cube_world(2e-3, {c, c + Vec3(2 * R - u, 0, 0)}, {R, R});
  w.particles.v[1] = Vec3(0, 1e-3, 0);
  Simulation s = make_sim(std::move(w), scene_yaml("  neighbor_list: {}\n  contact_forces: {}\n  coulomb_friction: {}\n"));
  ContactForces::evaluate(s.world, contact_law_of(s.pipeline), ContactForces::pair_table(s.world));
  const Material& m = s.world.table.materials[0];
  const double G = 1.0 / (2 * (2 - m.poisson) / m.shear_modulus);
  const double ue = 2 * R - (s.world.particles.x[1] - s.world.particles.x[0]).norm();
  const double kt = 8 * G * std::sqrt(R / 2 * ue);
  EXPECT_NEAR(s.world.pairs.ft[0].y() / (kt * 1e-3 * s.world.dt), 1.0, 1e-9);
  EXPECT_NEAR(s.world.pairs.ft[0].x(), 0.0, 1e-20);
}

TEST(HertzMindlin, ForcesAreEqualAndOppositeAndTorquesBalance) {
  const double R1 = 1.0e-4, R2 = 0.8e-4;
  const Vec3 c(1e-3, 1e-3, 1e-3);
  const Vec3 dir = Vec3(1, 0.3, -0.2).normalized();
  World w = cube_world(2e-3, {c, c + (R1 + R2 - 2e-6) * dir}, {R1, R2});
  w.particles.v[1] = Vec3(0.01, -0.02, 0.005);
  Simulation s = make_sim(std::move(w), scene_yaml(test::all_effects));
  s.world.particles.omega[0] = Vec3(30, -10, 5);
  s.world.particles.omega[1] = Vec3(-3, 8, 1);
  ContactForces::evaluate(s.world, contact_law_of(s.pipeline), ContactForces::pair_table(s.world));
  const Particles& p = s.world.particles;
  EXPECT_EQ(p.f[0] + p.f[1], Vec3::Zero());
  ASSERT_GT(s.world.pairs.ft[0].norm(), 0);
  // Angular momentum balance about particle 0: r x F_1 + T_0 + T_1 = 0.
  const Vec3 r01 = s.world.pairs.branch[0];
  const Vec3 total = r01.cross(p.f[1]) + p.torque[0] + p.torque[1];
  EXPECT_LT(total.norm(), 1e-12 * p.f[0].norm() * R1);
}

}  // namespace
}  // namespace hydem
