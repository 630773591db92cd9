// Rigid clumps: mass properties, free tumbling, periodic faces, stress, determinism.
#include <gtest/gtest.h>

#include <cstring>
#include <numbers>

#include "core/error.hpp"
#include "core/parallel.hpp"
#include "core/random.hpp"
#include "effects/contact_forces.hpp"
#include "io/state_file.hpp"
#include "observables/stress.hpp"
#include "support/test_world.hpp"
#include "support/save_and_resume.hpp"

namespace hydem {
namespace {

using test::cube_world;
using test::make_sim;
using test::scene_yaml;

const std::string clump_effects = std::string(test::all_effects) + "  clumps: {}\n";

// Two touching sand spheres of radii r1, r2 along `dir` from `a`, as one clump.
void add_pair(World& w, const Vec3& a, const Vec3& dir, double r1, double r2, std::uint16_t group = 0) {
  const Index i = static_cast<Index>(w.particles.size());
  w.particles.add(a, r1, 0, group);
  w.particles.add(a + (r1 + r2) * dir.normalized(), r2, 0, group);
  w.clump_of.resize(w.particles.size(), -1);
  w.clumps.add({i, i + 1}, w.clump_of);
}

TEST(Clumps, MassAndInertiaOfATwoSphereClumpMatchTheClosedForm) {
  World w = cube_world(2e-3, {}, {});
  add_pair(w, Vec3(1e-3, 1e-3, 1e-3), Vec3(1, 0, 0), 1e-4, 0.6e-4);
  Simulation s = make_sim(std::move(w), scene_yaml(clump_effects));
  const Clumps& c = s.world.clumps;
  const double rho = 2600, r1 = 1e-4, r2 = 0.6e-4;
  const double m1 = rho * 4.0 / 3.0 * std::numbers::pi * r1 * r1 * r1, m2 = rho * 4.0 / 3.0 * std::numbers::pi * r2 * r2 * r2;
  const double d = r1 + r2, d1 = m2 * d / (m1 + m2), d2 = m1 * d / (m1 + m2);
  EXPECT_NEAR(c.mass[0] / (m1 + m2), 1.0, 1e-14);
  EXPECT_NEAR((c.X[0] - Vec3(1e-3 + d1, 1e-3, 1e-3)).norm(), 0.0, 1e-18);
  const double axial = 0.4 * (m1 * r1 * r1 + m2 * r2 * r2);
  const double transverse = axial + m1 * d1 * d1 + m2 * d2 * d2;
  Vec3 moments = c.inertia[0];
  std::sort(moments.data(), moments.data() + 3);
  EXPECT_NEAR(moments[0] / axial, 1.0, 1e-12);
  EXPECT_NEAR(moments[1] / transverse, 1.0, 1e-12);
  EXPECT_NEAR(moments[2] / transverse, 1.0, 1e-12);
}

TEST(Clumps, FreeClumpTumblesRigidlyAndKeepsItsAngularMomentum) {
  World w = cube_world(2e-3, {}, {});
  add_pair(w, Vec3(0.8e-3, 1e-3, 1e-3), Vec3(1, 0.3, -0.2), 1e-4, 0.6e-4);
  Simulation s = make_sim(std::move(w), scene_yaml(clump_effects));
  Clumps& c = s.world.clumps;
  // Spin about an axis that is not principal: the body tumbles (omega precesses).
  c.L[0] = Vec3(2e-12, -1e-12, 3e-12);
  c.V[0] = Vec3(0.01, 0.0, -0.02);
  const Vec3 L0 = c.L[0];
  const double d0 = (s.world.particles.x[1] - s.world.particles.x[0]).norm();
  const auto kinetic = [&] {
    const Mat3 R = c.q[0].toRotationMatrix();
    const Vec3 om = R * c.inertia[0].cwiseInverse().cwiseProduct(R.transpose() * c.L[0]);
    return 0.5 * om.dot(c.L[0]);
  };
  s.pipeline.step(s.world);
  const double e0 = kinetic();
  Vec3 omega_first = s.world.particles.omega[0];
  double max_dev = 0;
  for (int k = 0; k < 20000; ++k) {
    s.pipeline.step(s.world);
    const double d = (s.world.particles.x[1] - s.world.particles.x[0]).norm();
    max_dev = std::max(max_dev, std::abs(d - d0) / d0);
  }
  EXPECT_LT(max_dev, 1e-12);
  EXPECT_EQ(c.L[0], L0);  // no torque: exactly conserved
  // The members' own motion carries the same angular momentum about the centre.
  Vec3 Lm = Vec3::Zero();
  for (int m : {0, 1}) {
    const Particles& p = s.world.particles;
    const Vec3 arm = s.world.body_offset[m];
    Lm += p.mass[m] * arm.cross(p.v[m] - c.V[0]) + 0.4 * p.mass[m] * p.radius[m] * p.radius[m] * p.omega[m];
  }
  EXPECT_LT((Lm - L0).norm(), 1e-9 * L0.norm());
  EXPECT_NEAR(kinetic() / e0, 1.0, 1e-6);
  EXPECT_GT((s.world.particles.omega[0] - omega_first).norm(), 1e-3 * omega_first.norm());  // it tumbles
}

// A clump pressed against a single sphere; returns the single sphere's force history.
std::vector<Vec3> clump_contact_history(const Vec3& a) {
  World w = cube_world(1e-3, {}, {});
  add_pair(w, a, Vec3(1, 0, 0), 1e-4, 0.8e-4);
  w.particles.add(a + Vec3(0.3e-4, 2e-4 - 3e-6, 0), 1e-4, 0, 0);
  w.clump_of.resize(w.particles.size(), -1);
  w.particles.v[2] = Vec3(0.01, -0.02, 0.0);
  Simulation s = make_sim(std::move(w), scene_yaml(clump_effects));
  std::vector<Vec3> out;
  for (int k = 0; k < 400; ++k) {
    s.pipeline.step(s.world);
    out.push_back(s.world.particles.f[2]);
    out.push_back(s.world.clumps.L[0]);
  }
  return out;
}

TEST(Clumps, AClumpAcrossAPeriodicFaceBehavesAsInTheInterior) {
  const auto inside = clump_contact_history(Vec3(3e-4, 3e-4, 5e-4));
  const auto across = clump_contact_history(Vec3(9.2e-4, 9.5e-4, 5e-4));  // member 2 beyond x, sphere beyond y
  ASSERT_EQ(inside.size(), across.size());
  double scale_f = 0, scale_l = 0;
  for (std::size_t k = 0; k < inside.size(); k += 2) scale_f = std::max(scale_f, inside[k].norm());
  for (std::size_t k = 1; k < inside.size(); k += 2) scale_l = std::max(scale_l, inside[k].norm());
  ASSERT_GT(scale_f, 0);
  ASSERT_GT(scale_l, 0);
  for (std::size_t k = 0; k < inside.size(); ++k)
    EXPECT_LT((inside[k] - across[k]).norm(), 1e-6 * (k % 2 ? scale_l : scale_f)) << k;
}

// The cell's affine flow carries a clump by its centre, not its members: a member's rigid
// arm a along x, in the flow v_y = g x, moves with the centre while a sphere resting on the
// member (normal along z) moves with the flow at its own x: the contact slips at g a in y.
TEST(Clumps, AffineSlipAtAMemberContactIsThatOfTheClumpCentre) {
  const double r = 1e-4, overlap = 1e-7, g = 5.0;
  World w = cube_world(2e-3, {}, {});
  add_pair(w, Vec3(0.8e-3, 1e-3, 1e-3), Vec3(1, 0, 0), r, r);  // centre at x = 0.8e-3 + r
  w.particles.add(Vec3(0.8e-3 + 2 * r, 1e-3, 1e-3 + 2 * r - overlap), r, 0, 0);  // on member 1
  w.clump_of.resize(w.particles.size(), -1);
  Simulation s = make_sim(std::move(w), scene_yaml(clump_effects + "  cell_deformation: {velocity_gradient: [[0, 0, 0], [" +
                                                   std::to_string(g) + ", 0, 0], [0, 0, 0]]}\n"));
  s.pipeline.step(s.world);
  const Pairs& c = s.world.pairs;
  ASSERT_EQ(c.size(), 1u);
  ASSERT_GT(c.fn[0], 0);
  const Vec3 arm = s.world.body_offset[1];  // member 1's arm, +r along x
  ASSERT_NEAR(arm.x() / r, 1.0, 1e-9);
  const auto pc = hertz_mindlin::combine(s.world.table.materials[0], s.world.table.materials[0]);
  const double kt = 8.0 * pc.g_star * std::sqrt(0.5 * r * overlap);
  // Pair (member 1, sphere 2): ft acts on the member, along the sphere's slip g a (+y).
  const double expected = kt * s.world.dt * g * arm.x();
  EXPECT_NEAR(c.ft[0].y() / expected, 1.0, 1e-6);
  EXPECT_NEAR(c.ft[0].x(), 0.0, 1e-9 * expected);
}

TEST(Clumps, MembersNeverContactEachOther) {
  World w = cube_world(1e-3, {}, {});
  // Overlapping members: still no pair between them.
  const Index i = 0;
  w.particles.add(Vec3(5e-4, 5e-4, 5e-4), 1e-4, 0, 0);
  w.particles.add(Vec3(6.5e-4, 5e-4, 5e-4), 1e-4, 0, 0);
  w.clump_of.assign(2, -1);
  w.clumps.add({i, i + 1}, w.clump_of);
  Simulation s = make_sim(std::move(w), scene_yaml(clump_effects));
  EXPECT_EQ(s.world.pairs.size(), 0u);
  s.run_steps(10);
  EXPECT_EQ(s.world.particles.f[0], Vec3::Zero());
}

TEST(Clumps, StressUsesLeverArmsFromTheBodyCentre) {
  World w = cube_world(1e-3, {}, {});
  add_pair(w, Vec3(4e-4, 5e-4, 5e-4), Vec3(1, 0, 0), 1e-4, 1e-4);
  w.particles.add(Vec3(6e-4, 5e-4 + 2e-4 - 2e-6, 5e-4), 1e-4, 0, 0);  // touches member 1 from +y
  w.clump_of.resize(3, -1);
  Simulation s = make_sim(std::move(w), scene_yaml(clump_effects));
  ContactForces::evaluate(s.world, contact_law_of(s.pipeline), ContactForces::pair_table(s.world));
  ASSERT_EQ(s.world.pairs.size(), 1u);
  const Vec3 f_member = s.world.pairs.force[0];  // force on the member (i = 1)
  const Vec3 lever = s.world.particles.x[2] - s.world.clumps.X[0];  // sphere centre minus clump centre
  const Mat3 expected = -(f_member * lever.transpose()) / 1e-9;
  const Mat3 got = love_weber_stress(s.world).sigma;
  EXPECT_LT((got - expected).norm(), 1e-9 * expected.norm());
  // The sphere-centre formula would differ by the member's offset from the centre.
  const Mat3 naive = -(f_member * s.world.pairs.branch[0].transpose()) / 1e-9;
  EXPECT_GT((naive - expected).norm(), 0.1 * expected.norm());
}

TEST(Clumps, SceneAndStateMustAgreeOnClumps) {
  World plain = cube_world(1e-3, {Vec3(3e-4, 3e-4, 3e-4)}, {1e-4});
  EXPECT_THROW(make_sim(std::move(plain), scene_yaml(clump_effects)), Error);  // no clumps in the state
  World with = cube_world(1e-3, {}, {});
  add_pair(with, Vec3(3e-4, 3e-4, 3e-4), Vec3(1, 0, 0), 1e-4, 1e-4);
  EXPECT_THROW(make_sim(std::move(with), scene_yaml(test::all_effects)), Error);  // clumps not declared
  World again = cube_world(1e-3, {}, {});
  add_pair(again, Vec3(3e-4, 3e-4, 3e-4), Vec3(1, 0, 0), 1e-4, 1e-4);
  EXPECT_THROW(make_sim(std::move(again), scene_yaml("  neighbor_list: {}\n  contact_forces: {}\n  translation: {}\n  clumps: {}\n")),
               Error);  // requires rotation
  World clean = cube_world(1e-3, {Vec3(3e-4, 3e-4, 3e-4)}, {1e-4});
  Simulation s = make_sim(std::move(clean), scene_yaml(test::all_effects));
  EXPECT_FALSE(s.pipeline.has("clumps"));
  EXPECT_TRUE(s.world.clump_of.empty());
  EXPECT_TRUE(s.world.clumps.start.empty());
  EXPECT_TRUE(s.world.body_offset.empty());
}

// A gas of clumps, single grains and rotation-locked hydrates.
World clump_gas(std::uint64_t seed) {
  World w = cube_world(1.3e-3, {}, {});
  Random rng(seed);
  const auto free_at = [&](const Vec3& x, double r) {
    for (std::size_t k = 0; k < w.particles.size(); ++k) {
      Vec3 d = w.particles.x[k] - x;
      for (int a = 0; a < 3; ++a) d[a] -= 1.3e-3 * std::round(d[a] / 1.3e-3);
      if (d.norm() < r + w.particles.radius[k]) return false;
    }
    return true;
  };
  for (int t = 0; t < 4000 && w.clumps.size() < 40; ++t) {
    const Vec3 a(rng.uniform(0, 1.3e-3), rng.uniform(0, 1.3e-3), rng.uniform(0, 1.3e-3));
    const Vec3 dir = Vec3(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1)).normalized();
    const double r1 = rng.uniform(0.75e-4, 1.25e-4), r2 = rng.uniform(0.75e-4, 1.25e-4);
    if (free_at(a, r1) && free_at(a + (r1 + r2) * dir, r2)) add_pair(w, a, dir, r1, r2);
  }
  for (int t = 0; t < 4000 && w.particles.size() < 130; ++t) {
    const Vec3 a(rng.uniform(0, 1.3e-3), rng.uniform(0, 1.3e-3), rng.uniform(0, 1.3e-3));
    const bool hydrate = w.particles.size() >= 100;
    const double r = hydrate ? 3e-5 : rng.uniform(0.75e-4, 1.25e-4);
    if (free_at(a, r)) w.particles.add(a, r, 0, hydrate ? 1 : 0);
  }
  w.clump_of.resize(w.particles.size(), -1);
  for (std::size_t k = 0; k < w.particles.size(); ++k)
    w.particles.v[k] = 15.0 * Vec3(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1));
  return w;
}

std::string gas_scene() {
  return scene_yaml(clump_effects + "  rotation_lock: {groups: [hydrate]}\n  local_damping: {coefficient: 0.2}\n"
                    "  servo_control: {stress: {x: 1.0e6, y: 1.0e6, z: 1.0e6}, max_strain_rate: 300}\n"
                    "  cell_deformation: {}\n");
}

void expect_same(const World& a, const World& b) {
  ASSERT_EQ(a.particles.size(), b.particles.size());
  EXPECT_EQ(std::memcmp(a.particles.x.data(), b.particles.x.data(), sizeof(Vec3) * a.particles.size()), 0);
  EXPECT_EQ(std::memcmp(a.particles.v.data(), b.particles.v.data(), sizeof(Vec3) * a.particles.size()), 0);
  EXPECT_EQ(std::memcmp(a.clumps.L.data(), b.clumps.L.data(), sizeof(Vec3) * a.clumps.size()), 0);
  EXPECT_EQ(std::memcmp(a.clumps.q.data(), b.clumps.q.data(), sizeof(Eigen::Quaterniond) * a.clumps.size()), 0);
  EXPECT_EQ(std::memcmp(a.cell.H.data(), b.cell.H.data(), sizeof(double) * 9), 0);
}

TEST(Clumps, ThreadInvarianceAndExactResumeWithClumpsAndLocks) {
  const int n = 300;
  parallel::set_threads(1);
  Simulation one = make_sim(clump_gas(5), gas_scene());
  ASSERT_GE(one.world.clumps.size(), 30u);
  std::size_t contact_steps = 0;
  for (int k = 0; k < 2 * n; ++k) {
    one.pipeline.step(one.world);
    for (double fn : one.world.pairs.fn) contact_steps += fn > 0;
  }
  ASSERT_GT(contact_steps, 500u);
  ASSERT_GE(one.world.neighbors.stats.builds, 2u);
  parallel::set_threads(2);
  Simulation two = make_sim(clump_gas(5), gas_scene());
  two.run_steps(2 * n);
  expect_same(one.world, two.world);

  Simulation half = make_sim(clump_gas(5), gas_scene());
  half.run_steps(n);
  Simulation resumed = test::saved_and_resumed(half, gas_scene(), "clump_resume");
  resumed.run_steps(n);
  expect_same(one.world, resumed.world);
  parallel::set_threads(0);
}

}  // namespace
}  // namespace hydem
