// The linear parallel bond's law (laws/parallel_bond.hpp) against its closed forms: the
// disc's section, the stiffness of a bonded pair pulled apart, sheared, twisted and bent
// at constant rates, the strengths at which it breaks (in tension, by bending, in shear,
// by twist; never by compression alone), the elastic energy as the work of a linear
// spring, and the carry onto a turned contact plane.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "laws/parallel_bond.hpp"

namespace hydem {
namespace {

using namespace parallel_bond;

constexpr double pi = std::numbers::pi;
const Stiffness k{2.0e14, 0.8e14};  // [Pa/m]
const Strength strength{5.0e6, 8.0e6};

// n fixed along x, j moving at v and spinning at w relative to i for `steps` steps.
Load drive(const Vec3& v, const Vec3& w, const Section& s, int steps, double dt) {
  const Vec3 n = Vec3::UnitX();
  Load l;
  for (int t = 0; t < steps; ++t) l = advanced(carried(l, n), n, v, w, s, k, dt);
  return l;
}

TEST(ParallelBond, SectionIsTheDiscOfTheSmallerSphere) {
  const Section s = section(1.0e-4, 4.0e-5, 0.5);
  const double r = 2.0e-5;
  EXPECT_DOUBLE_EQ(s.radius, r);
  EXPECT_DOUBLE_EQ(s.area, pi * r * r);
  EXPECT_DOUBLE_EQ(s.inertia, pi * r * r * r * r / 4);
  EXPECT_DOUBLE_EQ(s.polar, pi * r * r * r * r / 2);
  EXPECT_DOUBLE_EQ(section(4.0e-5, 1.0e-4, 0.5).radius, r);  // either order
}

TEST(ParallelBond, PulledApartItsForceIsKnATimesTheStretch) {
  const Section s = section(1.0e-4, 4.0e-5, 1.0);
  const double v = 1.0e-3, dt = 1.0e-8;
  const int steps = 1000;
  const double stretch = v * dt * steps;
  const Load l = drive(Vec3(v, 0, 0), Vec3::Zero(), s, steps, dt);
  EXPECT_NEAR(l.normal / (-k.normal * s.area * stretch), 1.0, 1e-12);  // tension: F_n < 0
  EXPECT_TRUE(l.shear.isZero());
  const Vec3 f = force_on_i(l, Vec3::UnitX());
  EXPECT_GT(f.x(), 0) << "a stretched bond pulls i towards j";
  EXPECT_NEAR(f.x() / (springs(s, k).normal * stretch), 1.0, 1e-12);
  EXPECT_NEAR(energy(l, s, k) / (0.5 * k.normal * s.area * stretch * stretch), 1.0, 1e-12);
  // Pushed together by as much: the same force, in compression.
  const Load c = drive(Vec3(-v, 0, 0), Vec3::Zero(), s, steps, dt);
  EXPECT_NEAR(c.normal, -l.normal, 1e-12 * std::abs(l.normal));
}

TEST(ParallelBond, ShearedTwistedAndBentAtConstantRates) {
  const Section s = section(1.0e-4, 4.0e-5, 1.0);
  const double dt = 1.0e-8;
  const int steps = 500;
  const double time = dt * steps;
  const Load sheared = drive(Vec3(0, 2.0e-3, 0), Vec3::Zero(), s, steps, dt);
  EXPECT_NEAR(sheared.shear.y() / (k.shear * s.area * 2.0e-3 * time), 1.0, 1e-12);
  EXPECT_EQ(sheared.shear.x(), 0.0);
  EXPECT_EQ(sheared.normal, 0.0);
  const Load twisted = drive(Vec3::Zero(), Vec3(30.0, 0, 0), s, steps, dt);
  EXPECT_NEAR(twisted.twist / (k.shear * s.polar * 30.0 * time), 1.0, 1e-12);
  EXPECT_TRUE(twisted.bending.isZero());
  const Load bent = drive(Vec3::Zero(), Vec3(0, 0, -20.0), s, steps, dt);
  EXPECT_NEAR(bent.bending.z() / (k.normal * s.inertia * -20.0 * time), 1.0, 1e-12);
  EXPECT_EQ(bent.twist, 0.0);
  const Vec3 m = moment_on_i(bent, Vec3::UnitX());
  EXPECT_LT(m.z(), 0) << "the bond turns i with j";
  // Energy: each mode's linear spring, and their sum.
  const Load all = drive(Vec3(1.0e-3, 2.0e-3, 0), Vec3(30.0, 0, -20.0), s, steps, dt);
  const double expected = 0.5 * (std::pow(k.normal * s.area * 1.0e-3 * time, 2) / (k.normal * s.area) +
                                 std::pow(k.shear * s.area * 2.0e-3 * time, 2) / (k.shear * s.area) +
                                 std::pow(k.shear * s.polar * 30.0 * time, 2) / (k.shear * s.polar) +
                                 std::pow(k.normal * s.inertia * 20.0 * time, 2) / (k.normal * s.inertia));
  EXPECT_NEAR(energy(all, s, k) / expected, 1.0, 1e-12);
}

TEST(ParallelBond, BreaksAtItsStrengthsAndNotBefore) {
  const Section s = section(1.0e-4, 4.0e-5, 1.0);
  const double below = 1 - 1e-9, above = 1 + 1e-9;
  Load tension;
  tension.normal = -strength.tensile * s.area * below;
  EXPECT_FALSE(breaks(tension, s, strength));
  tension.normal = -strength.tensile * s.area * above;
  EXPECT_TRUE(breaks(tension, s, strength));
  Load bending;  // the rim's tensile stress |M_b| R / I
  bending.bending = Vec3(0, strength.tensile * s.inertia / s.radius * below, 0);
  EXPECT_FALSE(breaks(bending, s, strength));
  bending.bending *= above / below;
  EXPECT_TRUE(breaks(bending, s, strength));
  Load shear;
  shear.shear = Vec3(0, 0, strength.shear * s.area * below);
  EXPECT_FALSE(breaks(shear, s, strength));
  shear.shear *= above / below;
  EXPECT_TRUE(breaks(shear, s, strength));
  Load twist;  // |M_t| R / J
  twist.twist = -strength.shear * s.polar / s.radius * below;
  EXPECT_FALSE(breaks(twist, s, strength));
  twist.twist *= above / below;
  EXPECT_TRUE(breaks(twist, s, strength));
  Load squeezed;  // compression alone never breaks it
  squeezed.normal = 1e3 * strength.tensile * s.area;
  EXPECT_FALSE(breaks(squeezed, s, strength));
  // Tension and bending add on the rim: each at 60 % of the strength breaks it.
  Load both;
  both.normal = -0.6 * strength.tensile * s.area;
  both.bending = Vec3(0, 0.6 * strength.tensile * s.inertia / s.radius, 0);
  EXPECT_TRUE(breaks(both, s, strength));
}

TEST(ParallelBond, TheCarryKeepsShearAndBendingInThePlaneAndTheirLength) {
  Load l;
  l.normal = 3.0;
  l.shear = Vec3(0, 2.0, -1.0);
  l.twist = 0.5;
  l.bending = Vec3(0, -0.3, 0.7);
  const double a = 0.01;
  const Vec3 n(std::cos(a), std::sin(a), 0);
  const Load c = carried(l, n);
  EXPECT_EQ(c.normal, l.normal);
  EXPECT_EQ(c.twist, l.twist);
  EXPECT_NEAR(c.shear.dot(n), 0.0, 1e-15);
  EXPECT_NEAR(c.bending.dot(n), 0.0, 1e-15);
  EXPECT_NEAR(c.shear.norm(), l.shear.norm(), 1e-15);
  EXPECT_NEAR(c.bending.norm(), l.bending.norm(), 1e-15);
}

}  // namespace
}  // namespace hydem
