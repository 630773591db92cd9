// Rotation lock: locked groups keep omega = 0 exactly; others spin under the same load.
#include <gtest/gtest.h>

#include "core/error.hpp"
#include "observables/sample_state.hpp"
#include "support/test_world.hpp"

namespace hydem {
namespace {

using test::cube_world;
using test::make_sim;
using test::scene_yaml;

// Two hydrates, each sandwiched between two sand grains, the upper grain sliding.
World sheared_pairs() {
  const double R = 1e-4, r = 2e-5, u = 2e-8;
  std::vector<Vec3> x;
  for (const Vec3& c : {Vec3(5e-4, 5e-4, 5e-4), Vec3(5e-4, 1.5e-3, 1.5e-3)}) {
    x.push_back(c);
    x.push_back(c + Vec3(R + r - u, 0, 0));
    x.push_back(c + Vec3(2 * (R + r - u), 0, 0));
  }
  World w = cube_world(2e-3, x, {R, r, R, R, r, R}, {0, 1, 0, 0, 1, 0});
  for (int k : {2, 5}) w.particles.v[k] = Vec3(0, 0.05, 0.02);  // upper grain slides: the hydrate rolls
  return w;
}

const std::string effects = std::string(test::all_effects);

TEST(RotationLock, LockedHydratesKeepZeroSpinWhileUnlockedOnesSpin) {
  Simulation free = make_sim(sheared_pairs(), scene_yaml(effects));
  Simulation locked = make_sim(sheared_pairs(), scene_yaml(effects + "  rotation_lock: {groups: [hydrate]}\n"));
  EXPECT_TRUE(locked.pipeline.has("rotation_lock"));
  EXPECT_FALSE(free.pipeline.has("rotation_lock"));
  // The light hydrates are pushed off their grains within ~100 steps; the sliding
  // contact before that applies a torque to both spheres of each pair.
  std::size_t contact_steps = 0;
  for (int k = 0; k < 300; ++k) {
    free.pipeline.step(free.world);
    locked.pipeline.step(locked.world);
    contact_steps += count_contacts(locked.world).contacts;
    for (int h : {1, 4}) ASSERT_EQ(locked.world.particles.omega[h], Vec3::Zero()) << "step " << k;
  }
  ASSERT_GT(contact_steps, 50u);
  for (int h : {1, 4}) EXPECT_GT(free.world.particles.omega[h].norm(), 1.0);     // hydrates spin when free
  for (int s : {0, 2, 3, 5}) EXPECT_GT(locked.world.particles.omega[s].norm(), 1e-3);  // sand still spins
  // The lock changes the contact response (no spin at the hydrate's contact point).
  EXPECT_NE(free.world.particles.v[1], locked.world.particles.v[1]);
}

TEST(RotationLock, RequiresRotationAndKnownGroups) {
  try {
    make_sim(sheared_pairs(), scene_yaml("  neighbor_list: {}\n  contact_forces: {}\n  translation: {}\n"
                                         "  rotation_lock: {groups: [hydrate]}\n"));
    FAIL() << "lock without rotation accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("requires effect 'rotation'"), std::string::npos) << e.what();
  }
  EXPECT_THROW(make_sim(sheared_pairs(), scene_yaml(effects + "  rotation_lock: {groups: [ice]}\n")), Error);
  EXPECT_THROW(make_sim(sheared_pairs(), scene_yaml(effects + "  rotation_lock: {groups: hydrate}\n")), Error);
  EXPECT_THROW(make_sim(sheared_pairs(), scene_yaml(effects + "  rotation_lock: {}\n")), Error);
}

}  // namespace
}  // namespace hydem
