// Consecutive per-particle stages (the contact stage's gather, local damping, translation,
// rotation, the servo's prepare-only stage, the cell deformation) run unit by unit in one
// parallel region, past the force and the integrate phases' guards: the state must be bit-identical to running each stage
// over all particles in turn, at 1 and 2 threads, through rebuilds and wrapping, and the
// fused stages keep their own timers.
#include <gtest/gtest.h>

#include "core/parallel.hpp"
#include "support/random_gas.hpp"

namespace hydem {
namespace {

TEST(FusedStages, SameBitsAsOneStageAtATime) {
  for (int threads : {1, 2}) {
    parallel::set_threads(threads);
    Simulation fused = test::gas_sim(2000, 0.4, 21);
    Simulation apart = test::gas_sim(2000, 0.4, 21);
    apart.pipeline.fuse_per_particle = false;
    ASSERT_NE(dynamic_cast<ParticleStage*>(fused.pipeline.find("local_damping")), nullptr);
    ASSERT_NE(dynamic_cast<ParticleStage*>(fused.pipeline.find("contact_forces")), nullptr);
    ASSERT_NE(dynamic_cast<ParticleStage*>(fused.pipeline.find("cell_deformation")), nullptr);
    fused.run_steps(300);
    apart.run_steps(300);
    // The servo moved the cell (not a no-op), the same way in both.
    EXPECT_NE(fused.world.cell.H(0, 0), test::gas_sim(2000, 0.4, 21).world.cell.H(0, 0));
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) {
        ASSERT_EQ(fused.world.cell.H(r, c), apart.world.cell.H(r, c)) << "threads " << threads;
        ASSERT_EQ(fused.world.cell.L(r, c), apart.world.cell.L(r, c)) << "threads " << threads;
      }
    const Particles& a = fused.world.particles;
    const Particles& b = apart.world.particles;
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t k = 0; k < a.size(); ++k)
      for (int c = 0; c < 3; ++c) {
        ASSERT_EQ(a.x[k][c], b.x[k][c]) << "particle " << k << " threads " << threads;
        ASSERT_EQ(a.v[k][c], b.v[k][c]) << "particle " << k << " threads " << threads;
        ASSERT_EQ(a.omega[k][c], b.omega[k][c]) << "particle " << k << " threads " << threads;
        ASSERT_EQ(a.f[k][c], b.f[k][c]) << "particle " << k << " threads " << threads;
      }
    // Every fused stage is timed, and moved the gas (not a no-op).
    const auto names = fused.pipeline.stage_names();
    const auto& seconds = fused.pipeline.stage_seconds();
    for (std::size_t s = 0; s < names.size(); ++s) {
      if (names[s] == "contact_forces" || names[s] == "local_damping" || names[s] == "translation" ||
          names[s] == "rotation" || names[s] == "servo_control" || names[s] == "cell_deformation") {
        EXPECT_GT(seconds[s], 0.0) << names[s];
      }
    }
    double spin = 0;
    for (std::size_t k = 0; k < a.size(); ++k) spin += a.omega[k].squaredNorm();
    EXPECT_GT(spin, 0.0);
  }
  parallel::set_threads(0);
}

}  // namespace
}  // namespace hydem
