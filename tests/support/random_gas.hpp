// A dense random "gas" of polydisperse spheres with random velocities: contacts,
// neighbor rebuilds and periodic wrapping within a few hundred steps.
#pragma once
#include <cmath>
#include <numbers>

#include "core/random.hpp"
#include "core/spatial_order.hpp"
#include "protocols/random_insertion.hpp"
#include "support/test_world.hpp"

namespace hydem::test {

inline World random_gas(std::size_t n, double solid_fraction, std::uint64_t seed, double speed = 10.0) {
  const double r_lo = 0.75e-4, r_hi = 1.25e-4;
  const double mean_r3 = (std::pow(r_hi, 4) - std::pow(r_lo, 4)) / (4 * (r_hi - r_lo));
  const double edge = std::cbrt(n * 4.0 / 3.0 * std::numbers::pi * mean_r3 / solid_fraction);
  World w;
  w.cell.H = Mat3::Identity() * edge;
  w.cell.H0 = w.cell.H;
  insert_random_spheres(w, n, r_lo, r_hi, 0, seed, 1000 * n);
  apply_order(w.particles, morton_order(w.particles, w.cell));
  Random rng(seed + 17);
  for (auto& v : w.particles.v) v = speed * Vec3(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1));
  return w;
}

// extra_effects: more effect lines (e.g. "  contact_damping: {damping_ratio: 0.3}\n"),
// which may end with a top-level timestep line.
inline std::string gas_scene(const std::string& extra_effects = "") {
  return scene_yaml(std::string("  neighbor_list: {skin: 0.05}\n  contact_forces: {}\n  coulomb_friction: {}\n"
                                "  rotation: {}\n  translation: {}\n  local_damping: {coefficient: 0.3}\n"
                                "  servo_control: {stress: {x: 1.0e6, y: 1.0e6}, max_strain_rate: 200}\n"
                                "  cell_deformation: {velocity_gradient: [[0, 0, 0], [0, 0, 0], [0, 0, -300]]}\n") +
                    extra_effects);
}

// The gas under gas_scene(), assembled: the set-up of most multi-step tests.
inline Simulation gas_sim(std::size_t n, double solid_fraction, std::uint64_t seed,
                          const std::string& extra_effects = "") {
  return make_sim(random_gas(n, solid_fraction, seed), gas_scene(extra_effects));
}

}  // namespace hydem::test
