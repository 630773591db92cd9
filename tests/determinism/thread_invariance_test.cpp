// Bit-identical results for any thread count, and exact resume from a saved state.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstring>

#include "core/parallel.hpp"
#include "io/state_file.hpp"
#include "observables/sample_state.hpp"
#include "support/random_gas.hpp"
#include "support/same_bits.hpp"
#include "support/save_and_resume.hpp"

namespace hydem {
namespace {

using test::expect_identical;

// Runs the gas; returns the simulation and the number of contact-steps seen.
std::pair<Simulation, std::size_t> run_gas(int threads, int steps, const std::string& extra_effects = "") {
  parallel::set_threads(threads);
  Simulation s = test::gas_sim(600, 0.35, 7, extra_effects);
  std::size_t contact_steps = 0;
  for (int k = 0; k < steps; ++k) {
    s.pipeline.step(s.world);
    contact_steps += count_contacts(s.world).contacts;
  }
  return {std::move(s), contact_steps};
}

TEST(Determinism, OneTwoAndFourThreadsGiveBitIdenticalStates) {
  const int steps = 600;
  auto [one, contact_steps] = run_gas(1, steps);
  // The run must exercise what the claim is about.
  ASSERT_GE(one.world.neighbors.stats.builds, 3u) << "no neighbor rebuilds";
  ASSERT_GT(contact_steps, 5000u) << "too few contacts to test the force sums";
  for (int t : {2, 4}) {
    auto [other, ignored] = run_gas(t, steps);
    SCOPED_TRACE("threads " + std::to_string(t));
    expect_identical(one.world, other.world);
  }
  parallel::set_threads(0);
}

// A pair loop after the kernel that adds to the force slots (and the servo summing the
// slots, not the kernel's stress sums): the pairs that cross the thread cut included.
TEST(Determinism, WithContactDashpotsOneTwoAndFourThreadsGiveBitIdenticalStates) {
  const std::string dashpots = "  contact_damping: {damping_ratio: 0.3}\ntimestep: {method: stiffness, safety: 0.5}\n";
  auto [one, contact_steps] = run_gas(1, 600, dashpots);
  ASSERT_GT(contact_steps, 5000u);
  auto [plain, ignored] = run_gas(1, 600, "timestep: {method: stiffness, safety: 0.5}\n");
  ASSERT_NE(one.world.particles.v[0], plain.world.particles.v[0]) << "the dashpots changed nothing";
  for (int t : {2, 4}) {
    auto [other, unused] = run_gas(t, 600, dashpots);
    SCOPED_TRACE("threads " + std::to_string(t));
    expect_identical(one.world, other.world);
  }
  parallel::set_threads(0);
}

TEST(Determinism, ParticlesCrossFacesDuringTheInvarianceRun) {
  // Guards the test above: some particle must leave the cell and be wrapped.
  parallel::set_threads(1);
  Simulation s = test::gas_sim(600, 0.35, 7);
  const Vec3Array x0 = s.world.particles.x;
  s.run_steps(600);
  std::size_t jumped = 0;
  const double edge = s.world.cell.H(0, 0);
  for (std::size_t k = 0; k < x0.size(); ++k) jumped += (s.world.particles.x[k] - x0[k]).norm() > 0.5 * edge;
  EXPECT_GT(jumped, 0u);
  parallel::set_threads(0);
}

void expect_exact_resume(const std::string& extra_effects) {
  const int n = 300;
  parallel::set_threads(2);
  Simulation straight = test::gas_sim(600, 0.35, 11, extra_effects);
  straight.run_steps(2 * n);

  Simulation first = test::gas_sim(600, 0.35, 11, extra_effects);
  first.run_steps(n);
  Simulation second = test::saved_and_resumed(first, test::gas_scene(extra_effects), "resume");
  second.run_steps(n);
  expect_identical(straight.world, second.world);
  parallel::set_threads(0);
}

TEST(Determinism, ResumeFromASavedStateIsExact) { expect_exact_resume(""); }

TEST(Determinism, ResumeWithContactDashpotsIsExact) {
  expect_exact_resume("  contact_damping: {damping_ratio: 0.3}\ntimestep: {method: stiffness, safety: 0.5}\n");
}

}  // namespace
}  // namespace hydem
