// The scene declares its physics; the engine builds nothing else.
#include <gtest/gtest.h>

#include "core/error.hpp"
#include "effects/contact_forces.hpp"
#include "scene/effect_registry.hpp"
#include "support/test_world.hpp"

namespace hydem {
namespace {

using test::cube_world;
using test::scene_yaml;

World two_spheres() { return cube_world(1e-3, {Vec3(3e-4, 5e-4, 5e-4), Vec3(5e-4, 5e-4, 5e-4)}, {1e-4, 1e-4}); }

std::string error_of(const std::string& yaml, const std::vector<std::string>& overrides = {}) {
  try {
    Scene s = parse_scene(yaml, "scene.yaml", overrides);
    World w = two_spheres();
    assemble(s, w);
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ExitCode::bad_input);
    return e.what();
  }
  return "";
}

TEST(EffectRegistry, SceneWithoutRotationHasNoRotationStageOrSpinArrays) {
  Simulation s = test::make_sim(two_spheres(), scene_yaml("  neighbor_list: {}\n  contact_forces: {}\n  translation: {}\n"));
  EXPECT_FALSE(s.pipeline.has("rotation"));
  EXPECT_TRUE(s.world.particles.omega.empty());
  EXPECT_TRUE(s.world.particles.torque.empty());
  EXPECT_TRUE(s.world.particles.inv_inertia.empty());
  EXPECT_TRUE(s.world.pairs.torque_i.empty());
  EXPECT_FALSE(contact_law_of(s.pipeline).friction);
  EXPECT_EQ(s.pipeline.describe(), "neighbor:neighbor_list -> force:contact_forces -> gather:force_gather -> integrate:translation");
}

TEST(EffectRegistry, DeclaredRotationAllocatesSpinArrays) {
  Simulation s = test::make_sim(two_spheres(), scene_yaml(test::all_effects));
  EXPECT_TRUE(s.pipeline.has("rotation"));
  EXPECT_EQ(s.world.particles.omega.size(), 2u);
  EXPECT_TRUE(contact_law_of(s.pipeline).friction);
}

TEST(EffectRegistry, PipelineOrderFollowsPhasesNotFileOrder) {
  const std::string a = scene_yaml("  translation: {}\n  local_damping: {}\n  contact_forces: {}\n  neighbor_list: {}\n");
  Simulation s = test::make_sim(two_spheres(), a);
  EXPECT_EQ(s.pipeline.describe(),
            "neighbor:neighbor_list -> force:contact_forces -> gather:force_gather -> post_force:local_damping -> "
            "integrate:translation");
}

TEST(EffectRegistry, ParameterForAnUndeclaredEffectIsRejected) {
  const std::string msg = error_of(scene_yaml("  neighbor_list: {}\n  contact_forces: {}\n"),
                                   {"effects.local_damping.coefficient=0.5"});
  EXPECT_NE(msg.find("effects.local_damping"), std::string::npos) << msg;
  EXPECT_NE(msg.find("undeclared effect"), std::string::npos) << msg;
}

TEST(EffectRegistry, UnknownEffectParameterAndKeysAreRejectedByName) {
  EXPECT_NE(error_of(scene_yaml("  local_damping: {coefficent: 0.5}\n  translation: {}\n"))
                .find("scene.yaml: effects.local_damping.coefficent: unknown key"),
            std::string::npos);
  EXPECT_NE(error_of(scene_yaml("  warp_drive: {}\n")).find("effects.warp_drive: unknown effect"), std::string::npos);
  EXPECT_NE(error_of(scene_yaml("  translation: {}\n") + "gravity: 9.81\n").find("scene.yaml: gravity: unknown key"),
            std::string::npos);
}

TEST(EffectRegistry, MissingRequirementIsRejected) {
  const std::string msg = error_of(scene_yaml("  contact_forces: {}\n"));
  EXPECT_NE(msg.find("requires effect 'neighbor_list'"), std::string::npos) << msg;
}

TEST(EffectRegistry, OutOfRangeParametersNameKeyAndRange) {
  const std::string msg = error_of(scene_yaml("  translation: {}\n  local_damping: {coefficient: 1.5}\n"));
  EXPECT_NE(msg.find("effects.local_damping.coefficient"), std::string::npos) << msg;
  EXPECT_NE(msg.find("[0, 1)"), std::string::npos) << msg;
  const std::string nu = error_of(
      "materials:\n  sand: {shear_modulus: 3e10, poisson: 0.5, density: 2600}\ngroups:\n  sand: {material: sand}\n");
  EXPECT_NE(nu.find("materials.sand.poisson"), std::string::npos) << nu;
  const std::string g = error_of(
      "materials:\n  sand: {shear_modulus: -3e10, poisson: 0.2, density: 2600}\ngroups:\n  sand: {material: sand}\n");
  EXPECT_NE(g.find("materials.sand.shear_modulus"), std::string::npos) << g;
}

TEST(EffectRegistry, UnknownSpringFrameNamesKeyAndChoices) {
  const std::string msg = error_of(
      scene_yaml("  neighbor_list: {}\n  contact_forces: {}\n  coulomb_friction: {spring_frame: rigid}\n"));
  EXPECT_NE(msg.find("effects.coulomb_friction.spring_frame"), std::string::npos) << msg;
  EXPECT_NE(msg.find("rotate, project"), std::string::npos) << msg;
}

TEST(EffectRegistry, TimeStepKeysNameTheirRangeAndMethod) {
  const std::string fx = "  neighbor_list: {}\n  contact_forces: {}\n  translation: {}\n";
  const std::string safety = error_of(scene_yaml(fx, 0.75, "timestep: {method: stiffness, safety: 2}\n"));
  EXPECT_NE(safety.find("timestep.safety"), std::string::npos) << safety;
  EXPECT_NE(safety.find("(0, 2)"), std::string::npos) << safety;
  const std::string every = error_of(scene_yaml(fx, 0.75, "timestep: {method: rayleigh, every: 5}\n"));
  EXPECT_NE(every.find("timestep.every: applies only to method: stiffness"), std::string::npos) << every;
  const std::string method = error_of(scene_yaml(fx, 0.75, "timestep: {method: adaptive}\n"));
  EXPECT_NE(method.find("rayleigh, fixed, stiffness"), std::string::npos) << method;
}

TEST(EffectRegistry, TheStiffnessStepIsAStageOnlyWhenDeclared) {
  const std::string fx = "  neighbor_list: {}\n  contact_forces: {}\n  translation: {}\n";
  EXPECT_FALSE(test::make_sim(two_spheres(), scene_yaml(fx)).pipeline.has("stiffness_time_step"));
  const Simulation s = test::make_sim(two_spheres(), scene_yaml(fx, 0.75, "timestep: {method: stiffness}\n"));
  EXPECT_EQ(s.pipeline.describe(),
            "neighbor:neighbor_list -> force:contact_forces -> gather:force_gather -> integrate:translation -> "
            "cell:stiffness_time_step");
}

TEST(EffectRegistry, ContactDampingIsAForceStageWithItsOwnRulesOfUse) {
  const std::string fx = "  neighbor_list: {}\n  contact_forces: {}\n  translation: {}\n";
  const std::string stiffness = "timestep: {method: stiffness}\n";
  const Simulation s =
      test::make_sim(two_spheres(), scene_yaml(fx + "  contact_damping: {damping_ratio: 0.2}\n", 0.75, stiffness));
  EXPECT_EQ(s.pipeline.describe(),
            "neighbor:neighbor_list -> force:contact_forces -> force:contact_damping -> gather:force_gather -> "
            "integrate:translation -> cell:stiffness_time_step");
  EXPECT_FALSE(test::make_sim(two_spheres(), scene_yaml(fx, 0.75, stiffness)).pipeline.has("contact_damping"));
  const std::string rayleigh = error_of(scene_yaml(fx + "  contact_damping: {damping_ratio: 0.2}\n"));
  EXPECT_NE(rayleigh.find("timestep.method: contact_damping needs the time step that follows the contacts"),
            std::string::npos) << rayleigh;
  const std::string no_friction =
      error_of(scene_yaml(fx + "  contact_damping: {damping_ratio: 0.2, tangential: true}\n", 0.75, stiffness));
  EXPECT_NE(no_friction.find("effects.contact_damping.tangential: a tangential dashpot needs coulomb_friction"),
            std::string::npos) << no_friction;
  const std::string range = error_of(scene_yaml(fx + "  contact_damping: {damping_ratio: 0}\n", 0.75, stiffness));
  EXPECT_NE(range.find("effects.contact_damping.damping_ratio"), std::string::npos) << range;
  EXPECT_NE(range.find("(0, 1]"), std::string::npos) << range;
}

TEST(EffectRegistry, MalformedYamlNamesTheLine) {
  const std::string msg = error_of("materials:\n  sand: {shear_modulus: 3e10\ngroups: [\n");
  EXPECT_NE(msg.find("scene.yaml: line"), std::string::npos) << msg;
}

TEST(EffectRegistry, MassScalingIsAppliedPerMaterialAndReported) {
  World w = cube_world(1e-3, {Vec3(3e-4, 5e-4, 5e-4), Vec3(6e-4, 5e-4, 5e-4)}, {1e-4, 2e-5}, {0, 1});
  Simulation s = test::make_sim(std::move(w), scene_yaml("  translation: {}\n  mass_scaling: {hydrate: 100}\n"));
  EXPECT_NE(s.pipeline.describe().find("setup:mass_scaling"), std::string::npos);
  const Particles& p = s.world.particles;
  EXPECT_DOUBLE_EQ(p.inv_mass[0] * p.mass[0], 1.0);
  EXPECT_NEAR(p.inv_mass[1] * p.mass[1], 0.01, 1e-15);
}

}  // namespace
}  // namespace hydem
