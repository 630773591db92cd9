// Bit-for-bit comparisons of arrays and of two worlds' states, for the determinism,
// resume and "changes nothing" tests.
#pragma once
#include <gtest/gtest.h>

#include <cstring>
#include <vector>

#include "core/world.hpp"

namespace hydem::test {

template <class T>
bool same_bits(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), sizeof(T) * a.size()) == 0);
}

// Positions, velocities, spins, forces, the pair list and its tangential springs, the cell
// and the step count.
inline void expect_identical(const World& a, const World& b) {
  EXPECT_TRUE(same_bits(a.particles.x, b.particles.x));
  EXPECT_TRUE(same_bits(a.particles.v, b.particles.v));
  EXPECT_TRUE(same_bits(a.particles.omega, b.particles.omega));
  EXPECT_TRUE(same_bits(a.particles.f, b.particles.f));
  EXPECT_TRUE(same_bits(a.pairs.i, b.pairs.i));
  EXPECT_TRUE(same_bits(a.pairs.j, b.pairs.j));
  EXPECT_TRUE(same_bits(a.pairs.ft, b.pairs.ft));
  EXPECT_EQ(std::memcmp(a.cell.H.data(), b.cell.H.data(), sizeof(double) * 9), 0);
  EXPECT_EQ(std::memcmp(a.cell.L.data(), b.cell.L.data(), sizeof(double) * 9), 0);
  EXPECT_EQ(a.step, b.step);
}

}  // namespace hydem::test
