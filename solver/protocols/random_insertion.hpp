// Random sequential insertion of spheres without overlap into a rectangular periodic
// cell that may already hold spheres of any size. The overlap check uses one grid
// sized for the spheres being inserted; larger spheres are registered in every bin
// their bounding box covers, so a bin never holds more than a few entries.
#pragma once
#include <cstdint>

#include "core/world.hpp"

namespace hydem {

struct InsertionResult {
  std::size_t placed = 0;
  std::size_t attempts = 0;
};

// Radii uniform in [r_min, r_max]; stops after `count` placed or `max_attempts` tries.
// A sphere keeps its drawn radius until it is placed (no bias toward small radii).
InsertionResult insert_random_spheres(World& w, std::size_t count, double r_min, double r_max, std::uint16_t group,
                                      std::uint64_t seed, std::size_t max_attempts);

// Places two-sphere clumps (radii pairs, touching, random orientation) at random free
// positions, each pair as one rigid body in w.clumps; members are sand of `group`.
InsertionResult insert_sphere_pairs(World& w, const std::vector<std::pair<double, double>>& radii, std::uint16_t group,
                                    std::uint64_t seed, std::size_t max_attempts);

// Places spheres of the given radii, in order, at random free positions.
InsertionResult insert_spheres(World& w, const std::vector<double>& radii, std::uint16_t group, std::uint64_t seed,
                               std::size_t max_attempts);

}  // namespace hydem
