// Periodic images, cell kinematics, affine motion.
#include <gtest/gtest.h>

#include <bit>
#include <cstdint>

#include <unsupported/Eigen/MatrixFunctions>

#include "effects/contact_forces.hpp"
#include "support/test_world.hpp"

namespace hydem {
namespace {

using test::cube_world;
using test::make_sim;
using test::scene_yaml;

// Runs a moving, rotating, frictional pair for some steps; returns the pair force history.
std::vector<Vec3> pair_history(const Vec3& a, const Vec3& offset) {
  const double edge = 1e-3, R = 1e-4, R2 = 0.7e-4;
  World w = cube_world(edge, {a, a + offset}, {R, R2});
  w.particles.v[0] = Vec3(0.02, -0.01, 0.015);
  w.particles.v[1] = Vec3(-0.03, 0.02, -0.01);
  Simulation s = make_sim(std::move(w), scene_yaml(test::all_effects, 0.5));
  s.world.particles.omega[0] = Vec3(50, 20, -40);
  std::vector<Vec3> out;
  for (int k = 0; k < 300; ++k) {
    s.pipeline.step(s.world);
    out.push_back(s.world.particles.f[0]);
    out.push_back(s.world.particles.torque[1]);
  }
  return out;
}

void expect_same_history(const std::vector<Vec3>& a, const std::vector<Vec3>& b) {
  ASSERT_EQ(a.size(), b.size());
  double scale = 0;
  for (const auto& v : a) scale = std::max(scale, v.norm());
  ASSERT_GT(scale, 0);
  for (std::size_t k = 0; k < a.size(); ++k) EXPECT_LT((a[k] - b[k]).norm(), 1e-6 * scale) << "record " << k;
}

TEST(PeriodicCell, ContactsAcrossEachFaceAndACornerMatchTheInterior) {
  const Vec3 offset = Vec3(1.6e-4, 0.3e-4, -0.2e-4);
  const auto interior = pair_history(Vec3(4e-4, 5e-4, 5e-4), offset);
  // Same pair straddling the x face, the y face, the z face (at 0) and a corner.
  expect_same_history(interior, pair_history(Vec3(9.5e-4, 5e-4, 5e-4), offset));
  expect_same_history(interior, pair_history(Vec3(5e-4, 9.9e-4, 5e-4), offset));
  expect_same_history(interior, pair_history(Vec3(5e-4, 5e-4, 0.1e-4), offset));
  expect_same_history(interior, pair_history(Vec3(9.5e-4, 9.9e-4, 0.1e-4), offset));
}

TEST(PeriodicCell, ContactAcrossTheFaceUsesTheImageShift) {
  const double edge = 1e-3, R = 1e-4;
  World w = cube_world(edge, {Vec3(0.95e-3, 0.5e-3, 0.5e-3), Vec3(0.05e-3 + 0.0999e-3, 0.5e-3, 0.5e-3)}, {R, R});
  Simulation s = make_sim(std::move(w), scene_yaml("  neighbor_list: {}\n  contact_forces: {}\n"));
  ContactForces::evaluate(s.world, contact_law_of(s.pipeline), ContactForces::pair_table(s.world));
  ASSERT_EQ(s.world.pairs.size(), 1u);
  EXPECT_EQ(s.world.pairs.shift[0], Vec3i(1, 0, 0));
  EXPECT_LT(s.world.particles.f[0].x(), 0);  // pushed away from the image at +x
}

TEST(PeriodicCell, ConstantVelocityGradientGivesExponentialCell) {
  Mat3 L;
  L << -3.0, 0.5, 0.2, 0.1, 1.5, -0.4, 0.3, 0.0, -2.0;
  PeriodicCell cell;
  cell.H << 1e-3, 1e-5, 0, 0, 1.1e-3, 2e-5, 0, 0, 0.9e-3;
  const Mat3 H0 = cell.H;
  cell.L = L;
  const double dt = 1e-4;
  const int n = 2000;
  for (int k = 0; k < n; ++k) cell.advance(dt);
  const Mat3 expected = (L * (dt * n)).exp() * H0;
  EXPECT_LT((cell.H - expected).norm() / expected.norm(), 1e-12);
}

// with_product, which the cell deformation and the rebuild test apply their matrices
// through, must give the bits of the plain product written inline: its short form for
// diagonal matrices (is_diagonal), signs of zero included, and its general form.
TEST(PeriodicCell, DiagonalProductHasTheFullProductsBits) {
  Mat3 A = Vec3(1.0000000123, 0.99999991, 1.3e-3).asDiagonal();
  ASSERT_TRUE(is_diagonal(A));
  std::uint64_t seed = 12345;
  const auto next = [&] {
    seed = seed * 6364136223846793005ull + 1442695040888963407ull;
    return double(seed >> 11) / double(1ull << 53);
  };
  const auto bits = [](double v) { return std::bit_cast<std::uint64_t>(v); };
  for (int k = 0; k < 20000; ++k) {
    Vec3 v(next() - 0.5, (next() - 0.5) * 1e-300, (next() - 0.5) * 1e300);
    if (k % 7 == 0) v[k % 3] = 0.0;  // +0 entries (positions from H s with s = 0)
    const Vec3 full = A * v, fast = with_product(A, [&](auto times) { return times(v); });
    const Vec3 x(next(), -next(), 0.0);
    const double inline_norm = (x - A * v).squaredNorm();
    const double fast_norm = with_product(A, [&](auto times) { return (x - times(v)).squaredNorm(); });
    for (int c = 0; c < 3; ++c) ASSERT_EQ(bits(full[c]), bits(fast[c])) << k << " " << c;
    ASSERT_EQ(bits(inline_norm), bits(fast_norm)) << k;
  }
  // A general matrix takes the full product, with the same bits as written inline.
  Mat3 G;
  G << 1.01, 2e-3, -3e-4, 5e-5, 0.98, 1e-3, -2e-3, 4e-4, 1.02;
  ASSERT_FALSE(is_diagonal(G));
  for (int k = 0; k < 2000; ++k) {
    const Vec3 v(next() - 0.5, next() - 0.5, next() - 0.5), x(next(), next(), next());
    const Vec3 inline_product = G * v;
    const Vec3 through = with_product(G, [&](auto times) { return times(v); });
    for (int c = 0; c < 3; ++c) ASSERT_EQ(bits(inline_product[c]), bits(through[c])) << k;
    ASSERT_EQ(bits((x - G * v).squaredNorm()),
              bits(with_product(G, [&](auto times) { return (x - times(v)).squaredNorm(); })))
        << k;
  }
  A(2, 0) = 1e-300;
  EXPECT_FALSE(is_diagonal(A));
}

TEST(PeriodicCell, AffineOnlyMotionCreatesNoFluctuatingVelocity) {
  World w = cube_world(2e-3, {Vec3(2e-4, 3e-4, 4e-4), Vec3(1.2e-3, 1.5e-3, 0.7e-3), Vec3(1.8e-3, 0.2e-3, 1.6e-3)},
                       {1e-4, 1e-4, 1e-4});
  const std::string yaml = scene_yaml(std::string(test::all_effects) + "  local_damping: {coefficient: 0.7}\n" +
                                      "  cell_deformation: {velocity_gradient: [[-5, 1, 0], [0, 3, 0], [0.5, 0, -8]]}\n");
  Simulation s = make_sim(std::move(w), yaml);
  const Vec3Array x0 = s.world.particles.x;
  const Mat3 H0 = s.world.cell.H;
  for (int k = 0; k < 1000; ++k) s.pipeline.step(s.world);
  const Mat3 F = s.world.cell.H * H0.inverse();
  for (std::size_t k = 0; k < x0.size(); ++k) {
    EXPECT_EQ(s.world.particles.v[k], Vec3::Zero());
    EXPECT_LT((s.world.particles.x[k] - F * x0[k]).norm(), 1e-15);
  }
  EXPECT_GT((F - Mat3::Identity()).norm(), 1e-5);
}

}  // namespace
}  // namespace hydem
