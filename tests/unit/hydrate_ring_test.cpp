// Closed-form ring geometry against the direct vector definitions.
#include <gtest/gtest.h>

#include <cmath>

#include "core/random.hpp"
#include "protocols/hydrate_ring.hpp"

namespace hydem {
namespace {

using namespace hydrate_ring;

TEST(HydrateRing, EveryRingPointTouchesBothGrainsAndTanAlphaMatchesTheVectorForm) {
  Random rng(42);
  int tested = 0;
  for (int t = 0; t < 2000; ++t) {
    const double R1 = rng.uniform(0.75e-4, 1.25e-4), R2 = rng.uniform(0.75e-4, 1.25e-4);
    const double Rh = rng.uniform(0.1, 0.4) * 1e-4;
    const Vec3 c1 = 2e-3 * Vec3(rng.uniform(), rng.uniform(), rng.uniform());  // a cell's range
    const Vec3 dir = Vec3(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1)).normalized();
    const double N = rng.uniform(0.9, 1.0) * (R1 + R2 + 2 * Rh);
    const Vec3 c2 = c1 + N * dir;
    const Ring r = ring(c1, R1, c2, R2, Rh);
    if (!r.exists) continue;
    ++tested;
    for (double th : {0.0, 1.0, 2.5, -2.0}) {
      const Vec3 h = point(r, th);
      EXPECT_NEAR((h - c1).norm() - (R1 + Rh), 0.0, 1e-9 * R1);
      EXPECT_NEAR((h - c2).norm() - (R2 + Rh), 0.0, 1e-9 * R1);
      const double ta = tan_alpha_vector(h, c1, c2, Rh);
      EXPECT_NEAR(ta, r.tan_alpha, 1e-12 * std::max(1.0, ta));
    }
    EXPECT_NEAR(r.u.dot(r.axis), 0.0, 1e-15);
    EXPECT_NEAR(r.w.dot(r.u), 0.0, 1e-15);
  }
  EXPECT_GT(tested, 1500);
}

TEST(HydrateRing, EqualTouchingGrainsGiveTheClosedFormAndTouchingNeighbours) {
  const double R = 1e-4;
  for (double kp : {0.1, 0.2, 0.35}) {
    const double Rh = kp * R;
    const Ring r = ring(Vec3::Zero(), R, Vec3(2 * R, 0, 0), R, Rh);
    ASSERT_TRUE(r.exists);
    EXPECT_NEAR(r.tan_alpha, std::sqrt(2 * kp + kp * kp), 1e-14);
    EXPECT_NEAR(r.dtheta, 2 * std::asin(Rh / r.radius), 1e-15);
    // Neighbours at dtheta just touch.
    EXPECT_NEAR((point(r, 0.3) - point(r, 0.3 + r.dtheta)).norm(), 2 * Rh, 1e-15);
  }
}

TEST(HydrateRing, NoRingWhenTooFarOrTooSmall) {
  const double R = 1e-4, Rh = 0.2e-4;
  EXPECT_FALSE(ring(Vec3::Zero(), R, Vec3(2 * R + 2 * Rh, 0, 0), R, Rh).exists);          // N = Gamma
  EXPECT_FALSE(ring(Vec3::Zero(), R, Vec3(2 * R + 2.1 * Rh, 0, 0), R, Rh).exists);        // N > Gamma
  // Nearly at Gamma: the ring radius is below R_hyd, nothing fits.
  const Ring tiny = ring(Vec3::Zero(), R, Vec3(2 * R + 1.999 * Rh, 0, 0), R, Rh);
  EXPECT_FALSE(tiny.exists);
  EXPECT_LE(tiny.radius, Rh);
}

}  // namespace
}  // namespace hydem
