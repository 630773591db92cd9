// Closed-form ring geometry against the direct vector definitions.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "core/random.hpp"
#include "protocols/hydrate_ring.hpp"
#include "protocols/ring_arcs.hpp"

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

TEST(HydrateRing, NoRingAtOrBeyondGammaAndOneHydrateOnASmallRing) {
  const double R = 1e-4, Rh = 0.2e-4;
  EXPECT_FALSE(ring(Vec3::Zero(), R, Vec3(2 * R + 2 * Rh, 0, 0), R, Rh).exists);    // N = Gamma
  EXPECT_FALSE(ring(Vec3::Zero(), R, Vec3(2 * R + 2.1 * Rh, 0, 0), R, Rh).exists);  // N > Gamma
  // Nearly at Gamma: the ring radius is below R_hyd, room for one hydrate ("pin").
  for (double eps : {1e-3, 1e-8, 1e-14}) {
    const Ring pin = ring(Vec3::Zero(), R, Vec3(2 * R + 2 * Rh * (1 - eps), 0, 0), R, Rh);
    ASSERT_TRUE(pin.exists) << eps;
    EXPECT_TRUE(pin.single);
    EXPECT_EQ(pin.slots, 1);
    EXPECT_LE(pin.radius, Rh);
    EXPECT_TRUE(std::isfinite(pin.tan_alpha));
    EXPECT_LT(pin.tan_alpha, 0.05);
    const Vec3 h = point(pin, 0.0);
    EXPECT_NEAR(h.norm() - (R + Rh), 0.0, 1e-12 * R);
    EXPECT_NEAR((h - Vec3(2 * R + 2 * Rh * (1 - eps), 0, 0)).norm() - (R + Rh), 0.0, 1e-12 * R);
  }
  // Just above rho = R_hyd two hydrates fit, nearly opposite: for equal grains
  // rho = sqrt(Gamma^2 - N^2) / 2, so N is chosen for rho = 1.01 R_hyd.
  const double G = 2 * R + 2 * Rh, N = std::sqrt(G * G - 4 * 1.01 * 1.01 * Rh * Rh);
  const Ring two = ring(Vec3::Zero(), R, Vec3(N, 0, 0), R, Rh);
  ASSERT_TRUE(two.exists);
  EXPECT_FALSE(two.single);
  EXPECT_NEAR(two.radius, 1.01 * Rh, 1e-12 * Rh);
  EXPECT_EQ(two.slots, 2);
}

TEST(RingArcs, AnObstacleBlocksExactlyTheAnglesWhereItOverlaps) {
  Random rng(7);
  const double R = 1e-4, Rh = 0.2e-4;
  const Ring r = ring(Vec3::Zero(), R, Vec3(2 * R, 0, 0), R, Rh);
  ASSERT_TRUE(r.exists);
  int arcs = 0;
  for (int t = 0; t < 500; ++t) {
    const Vec3 c = r.centre + 2 * R * Vec3(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1));
    const double rc = rng.uniform(0.5, 1.5) * R;
    ring_arcs::Arc arc;
    const bool any = ring_arcs::blocked_arc(r, c, rc + Rh, arc);
    arcs += any;
    const std::vector<ring_arcs::Arc> one = any ? std::vector<ring_arcs::Arc>{arc} : std::vector<ring_arcs::Arc>{};
    for (int k = 0; k < 90; ++k) {
      const double th = -std::numbers::pi + k * (2 * std::numbers::pi / 90) + 0.013;
      const double gap = (point(r, th) - c).norm() - (rc + Rh);
      if (std::abs(gap) < 1e-9 * R) continue;  // at an arc end
      EXPECT_EQ(ring_arcs::blocked(one, th), gap < 0) << t << " " << th;
    }
    if (any && arc.half < std::numbers::pi) {  // both ends touch the obstacle
      for (double end : {arc.mid - arc.half, arc.mid + arc.half})
        EXPECT_NEAR((point(r, end) - c).norm(), rc + Rh, 1e-12 * R);
    }
  }
  EXPECT_GT(arcs, 50);
}

TEST(RingArcs, NearestFreeAngleIsTheTargetOrTheNearerEndOfTheCoveringUnion) {
  using ring_arcs::Arc;
  double th = 0;
  ASSERT_TRUE(ring_arcs::nearest_free({}, 0.4, th));
  EXPECT_EQ(th, 0.4);
  // Two overlapping arcs cover the target: the union is (-0.5, 1.0).
  ASSERT_TRUE(ring_arcs::nearest_free({Arc{0.0, 0.5}, Arc{0.6, 0.4}}, 0.1, th));
  EXPECT_NEAR(th, -0.5, 1e-15);
  ASSERT_TRUE(ring_arcs::nearest_free({Arc{0.0, 0.5}, Arc{0.6, 0.4}}, 0.8, th));
  EXPECT_NEAR(th, 1.0, 1e-15);
  // Across the +-pi seam.
  ASSERT_TRUE(ring_arcs::nearest_free({Arc{3.0, 0.3}, Arc{-3.0, 0.3}}, 3.3, th));
  EXPECT_NEAR(ring_arcs::wrap(th), -2.7, 1e-12);
  // Tie: the +theta end.
  ASSERT_TRUE(ring_arcs::nearest_free({Arc{0.0, 0.5}}, 0.0, th));
  EXPECT_NEAR(th, 0.5, 1e-15);
  // The whole ring blocked, by one obstacle or by a chain of arcs.
  EXPECT_FALSE(ring_arcs::nearest_free({Arc{0.0, std::numbers::pi}}, 0.0, th));
  EXPECT_FALSE(ring_arcs::nearest_free({Arc{0.0, 1.2}, Arc{2.0, 1.2}, Arc{-2.0, 1.2}}, 0.3, th));
  // An end inside another arc is not free; the union's end is.
  ASSERT_TRUE(ring_arcs::nearest_free({Arc{0.0, 0.3}, Arc{0.35, 0.1}, Arc{-0.2, 0.4}}, 0.05, th));
  EXPECT_NEAR(th, 0.45, 1e-15);
}

}  // namespace
}  // namespace hydem
