// Coulomb cap and the tangential spring's frame.
#include <gtest/gtest.h>

#include <cmath>

#include "effects/contact_forces.hpp"
#include "support/test_world.hpp"

namespace hydem {
namespace {

using test::cube_world;
using test::make_sim;
using test::scene_yaml;

struct Pair {
  Simulation sim;
  std::vector<hertz_mindlin::PairConstants> table;
};

Pair touching_pair(double friction, const Vec3& v_rel, bool rotation, const std::string& friction_params = "{}") {
  const double R = 1e-4;
  const Vec3 c(1e-3, 1e-3, 1e-3);
  World w = cube_world(2e-3, {c, c + Vec3(2 * R - 1e-6, 0, 0)}, {R, R});
  w.particles.v[1] = v_rel;
  const std::string eff = "  neighbor_list: {}\n  contact_forces: {}\n  coulomb_friction: " + friction_params + "\n" +
                          (rotation ? "  rotation: {}\n  translation: {}\n" : "");
  Pair p{make_sim(std::move(w), scene_yaml(eff, friction)), {}};
  p.table = ContactForces::pair_table(p.sim.world);
  return p;
}

TEST(Friction, SticksBelowTheCoulombLimit) {
  Pair p = touching_pair(0.5, Vec3(0, 1e-4, 0), false);
  for (int k = 0; k < 10; ++k) ContactForces::evaluate(p.sim.world, contact_law_of(p.sim.pipeline), p.table);
  const Pairs& c = p.sim.world.pairs;
  EXPECT_LT(c.ft[0].norm(), 0.5 * c.fn[0]);
  EXPECT_EQ(c.sliding[0], 0);
  EXPECT_GT(c.ft[0].y(), 0);  // drags i along j's motion
}

TEST(Friction, SlipsAtTheCoulombLimit) {
  Pair p = touching_pair(0.5, Vec3(0, 1.0, 0), false);
  for (int k = 0; k < 2000; ++k) ContactForces::evaluate(p.sim.world, contact_law_of(p.sim.pipeline), p.table);
  const Pairs& c = p.sim.world.pairs;
  EXPECT_NEAR(c.ft[0].norm() / (0.5 * c.fn[0]), 1.0, 1e-12);
  EXPECT_EQ(c.sliding[0], 1);
}

TEST(Friction, ZeroFrictionGivesNoTangentialForce) {
  Pair p = touching_pair(0.0, Vec3(0, 1.0, 0.3), false);
  for (int k = 0; k < 10; ++k) ContactForces::evaluate(p.sim.world, contact_law_of(p.sim.pipeline), p.table);
  EXPECT_EQ(p.sim.world.pairs.ft[0], Vec3::Zero());
  EXPECT_EQ(p.sim.world.particles.f[0].y(), 0.0);
}

Mat3 axis_angle(const Vec3& axis, double angle) {
  return Eigen::AngleAxisd(angle, axis.normalized()).toRotationMatrix();
}

// Rigidly rotates the pair (positions about its midpoint, spins = rotation rate) by
// 0.18 rad; returns the tangential force before and after and the rigidly rotated one.
struct Turned {
  Vec3 before, after, rigid, normal;
};
Turned rotate_rigidly_with(const Vec3& axis, const std::string& friction_params) {
  Pair p = touching_pair(0.75, Vec3::Zero(), true, friction_params);
  World& w = p.sim.world;
  // Build a tangential force first (stick), then stop relative motion.
  w.particles.v[1] = Vec3(0, 2e-4, 1e-4);
  for (int k = 0; k < 5; ++k) ContactForces::evaluate(w, contact_law_of(p.sim.pipeline), p.table);
  const Vec3 ft0 = w.pairs.ft[0];
  EXPECT_GT(ft0.norm(), 0);
  const double rate = 2.0e4;  // rad/s: 0.18 rad over the test
  const int steps = 400;
  const Vec3 mid = 0.5 * (w.particles.x[0] + w.particles.x[1]);
  const Vec3 a = axis.normalized();
  const Vec3 off0 = w.particles.x[0] - mid, off1 = w.particles.x[1] - mid;
  for (int k = 1; k <= steps; ++k) {
    const Mat3 R = axis_angle(a, rate * w.dt * k);
    w.particles.x[0] = mid + R * off0;
    w.particles.x[1] = mid + R * off1;
    // Rigid-body velocities leave no relative motion at the contact.
    w.particles.v[0] = rate * a.cross(R * off0);
    w.particles.v[1] = rate * a.cross(R * off1);
    w.particles.omega[0] = w.particles.omega[1] = rate * a;
    ContactForces::evaluate(w, contact_law_of(p.sim.pipeline), p.table);
  }
  return {ft0, w.pairs.ft[0], axis_angle(a, rate * w.dt * steps) * ft0, w.pairs.normal[0]};
}

// spring_frame: rotate (default): the stored tangential force turns with the contact plane.
void rotate_rigidly(const Vec3& axis) {
  const Turned t = rotate_rigidly_with(axis, "{}");
  EXPECT_NEAR(t.after.norm() / t.before.norm(), 1.0, 1e-6);
  EXPECT_LT((t.after - t.rigid).norm(), 1e-3 * t.before.norm()) << "axis " << axis.transpose();
}

TEST(Friction, TangentialSpringFollowsATiltingContactPlane) { rotate_rigidly(Vec3(0, 0, 1)); }
TEST(Friction, TangentialSpringFollowsATwistAboutTheNormal) { rotate_rigidly(Vec3(1, 0, 0)); }
TEST(Friction, TangentialSpringFollowsAGeneralRotation) { rotate_rigidly(Vec3(0.3, -0.5, 0.8)); }

// spring_frame: project keeps the spring's length and its place in the tangent plane; under
// a tilt it follows the plane to first order in the step's rotation, and it does not see a
// twist about the normal at all (the price of the cheaper update, docs/modelling-choices.md).
TEST(Friction, ProjectedSpringKeepsItsLengthInTheTangentPlane) {
  for (const Vec3& axis : {Vec3(0, 0, 1), Vec3(0.3, -0.5, 0.8)}) {
    const Turned t = rotate_rigidly_with(axis, "{spring_frame: project}");
    // Without the rescale, projection alone would lose ~4e-5 of the length over the 400 steps.
    EXPECT_NEAR(t.after.norm() / t.before.norm(), 1.0, 1e-9) << "axis " << axis.transpose();
    EXPECT_LT(std::abs(t.after.dot(t.normal)), 1e-12 * t.before.norm()) << "axis " << axis.transpose();
  }
}

TEST(Friction, ProjectedSpringFollowsATiltToFirstOrder) {
  const Turned t = rotate_rigidly_with(Vec3(0, 0, 1), "{spring_frame: project}");
  EXPECT_LT((t.after - t.rigid).norm(), 1e-2 * t.before.norm());
}

TEST(Friction, ProjectedSpringIgnoresATwistAboutTheNormal) {
  const Turned t = rotate_rigidly_with(Vec3(1, 0, 0), "{spring_frame: project}");
  EXPECT_LT((t.after - t.before).norm(), 1e-12 * t.before.norm());
  EXPECT_GT((t.after - t.rigid).norm(), 0.1 * t.before.norm());  // the rigid answer turned 0.18 rad
}

}  // namespace
}  // namespace hydem
