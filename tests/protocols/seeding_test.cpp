// Seeding on the fixture sample: contacts, overlaps, determinism, removal, bad input.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <map>

#include "core/error.hpp"
#include "core/parallel.hpp"
#include "effects/contact_forces.hpp"
#include "io/state_file.hpp"
#include "protocols/hydrate_ring.hpp"
#include "protocols/seeding.hpp"
#include "support/test_world.hpp"
#include "scene/effect_registry.hpp"
#include "scene/scene.hpp"

namespace hydem {
namespace {

const std::string sample = std::string(HYDEM_TEST_DATA) + "/sample200.h5";

struct Seeded {
  World w;
  StateData meta;
  SeedingStats st;
};

Seeded seed(double k, int threads = 2, bool remove = false, double delta = 0.75) {
  parallel::set_threads(threads);
  Seeded s;
  s.meta = load_state(sample, s.w);
  s.meta.group_names.push_back("hydrate");
  SeedingSettings set;
  set.k = k;
  set.remove_pore_filling = remove;
  set.delta = delta;
  s.st = seed_hydrates(s.w, s.meta, 0, 1, set);
  parallel::set_threads(0);
  return s;
}

Vec3 min_image(const World& w, const Vec3& d) {
  Vec3 s = w.cell.inverse() * d;
  for (int a = 0; a < 3; ++a) s[a] -= std::round(s[a]);
  return w.cell.H * s;
}

TEST(Seeding, HydratesTouchBothParentsAndOverlapNothingAcrossFaces) {
  const Seeded s = seed(0.2);
  ASSERT_GT(s.st.hydrates, 500u);
  const Particles& p = s.w.particles;
  const double Rh = 0.2e-4;
  for (const auto& h : s.meta.hydrates) {
    for (Index par : {h.parent_i, h.parent_j}) {
      const double gap = min_image(s.w, p.x[h.particle] - p.x[par]).norm() - p.radius[par] - Rh;
      ASSERT_LT(std::abs(gap), 1e-9 * p.radius[par]) << "hydrate " << h.particle;
    }
  }
  // Brute force over all pairs with minimum image: nothing overlaps beyond round-off.
  std::size_t across = 0;
  for (std::size_t a = 0; a < p.size(); ++a)
    for (std::size_t b = a + 1; b < p.size(); ++b) {
      if (p.group[a] == 0 && p.group[b] == 0) continue;  // sand-sand contacts are the skeleton's
      const Vec3 raw = p.x[b] - p.x[a];
      const Vec3 d = min_image(s.w, raw);
      const double gap = d.norm() - p.radius[a] - p.radius[b];
      ASSERT_GT(gap, -1e-9 * Rh) << a << " " << b;
      if ((raw - d).norm() > 1e-12 && gap < 1e-9 * Rh) ++across;
    }
  EXPECT_GT(across, 0u) << "no contact across a periodic face was exercised";
}

TEST(Seeding, StoredTanAlphaIsTheVectorDefinition) {
  const Seeded s = seed(0.25);
  const Particles& p = s.w.particles;
  for (const auto& h : s.meta.hydrates) {
    const Vec3 x = p.x[h.particle];
    const Vec3 c1 = x + min_image(s.w, p.x[h.parent_i] - x), c2 = x + min_image(s.w, p.x[h.parent_j] - x);
    EXPECT_NEAR(hydrate_ring::tan_alpha_vector(x, c1, c2, 0.25e-4), h.tan_alpha, 1e-9 * h.tan_alpha);
  }
}

TEST(Seeding, IdenticalAcrossRunsAndThreadCountsAndSandUntouched) {
  const Seeded a = seed(0.2, 1), b = seed(0.2, 2);
  ASSERT_EQ(a.w.particles.size(), b.w.particles.size());
  EXPECT_EQ(std::memcmp(a.w.particles.x.data(), b.w.particles.x.data(), sizeof(Vec3) * a.w.particles.size()), 0);
  World before;
  load_state(sample, before);
  const std::vector<Index> sand = test::ids_of_group(a.w, 0);
  ASSERT_EQ(sand.size(), before.particles.size());
  for (std::size_t k = 0; k < before.particles.size(); ++k) EXPECT_EQ(a.w.particles.x[sand[k]], before.particles.x[k]);
  // The same pairs in the same slots, renamed, with their history.
  ASSERT_EQ(a.w.pairs.size(), before.pairs.size());
  for (std::size_t q = 0; q < before.pairs.size(); ++q) {
    EXPECT_EQ(a.w.pairs.i[q], sand[before.pairs.i[q]]) << q;
    EXPECT_EQ(a.w.pairs.j[q], sand[before.pairs.j[q]]) << q;
  }
  EXPECT_EQ(first_slot_out_of_order(a.w.pairs, a.w.particles.size()), a.w.pairs.size());
  EXPECT_EQ(a.w.pairs.ft, before.pairs.ft);
  EXPECT_EQ(a.w.pairs.fn, before.pairs.fn);
  // Hydrates are not appended: they sit among the grains.
  std::size_t hydrates_before_last_grain = 0;
  for (Index k = 0; k < sand.back(); ++k) hydrates_before_last_grain += a.w.particles.group[k] == 1;
  EXPECT_GT(hydrates_before_last_grain, a.st.hydrates / 2);
}

TEST(Seeding, SandContactForcesAreUnchangedBySeeding) {
  // Forces from the kernel on the seeded sample equal the clean sample's forces on sand.
  const std::string yaml =
      "materials:\n  sand: {shear_modulus: 3.0e10, poisson: 0.27, density: 2600, friction: 0.75}\n"
      "  hydrate: {shear_modulus: 3.3e9, poisson: 0.317, density: 900, friction: 0.75}\n"
      "groups:\n  sand: {material: sand}\n  hydrate: {material: hydrate}\n"
      "effects:\n  neighbor_list: {}\n  contact_forces: {}\n  coulomb_friction: {}\n  rotation: {}\n  translation: {}\n";
  const Scene scene = parse_scene(yaml, "test");
  World clean;
  load_state(sample, clean);
  const ContactLaw law = contact_law_of(assemble(scene, clean));
  ContactForces::evaluate(clean, law, ContactForces::pair_table(clean));
  Seeded s = seed(0.2);
  assemble(scene, s.w);
  s.w.dt = clean.dt;  // hydrates shorten the stable step; compare one identical step
  ContactForces::evaluate(s.w, law, ContactForces::pair_table(s.w));
  double scale = 0;
  for (const auto& f : clean.pairs.force) scale = std::max(scale, f.norm());
  ASSERT_GT(scale, 0);
  // Every sand-sand contact force is the same; hydrates add (essentially) nothing.
  const std::vector<Index> sand = test::ids_of_group(s.w, 0);
  std::size_t q2 = 0, compared = 0;
  for (std::size_t q = 0; q < clean.pairs.size(); ++q) {
    if (clean.pairs.fn[q] <= 0) continue;
    const Index i = sand[clean.pairs.i[q]], j = sand[clean.pairs.j[q]];
    while (q2 < s.w.pairs.size() && (s.w.pairs.i[q2] < i || (s.w.pairs.i[q2] == i && s.w.pairs.j[q2] < j))) ++q2;
    ASSERT_LT(q2, s.w.pairs.size());
    ASSERT_EQ(s.w.pairs.j[q2], j);
    EXPECT_LT((s.w.pairs.force[q2] - clean.pairs.force[q]).norm(), 1e-12 * scale) << q;
    ++compared;
  }
  EXPECT_GT(compared, 100u);
  for (std::size_t k = 0; k < clean.particles.size(); ++k)
    EXPECT_LT((s.w.particles.f[sand[k]] - clean.particles.f[k]).norm(), 1e-9 * scale) << k;
}

TEST(Seeding, PoreFillingRemovalKeepsOnlyParticipatingHydrates) {
  const Seeded all = seed(0.2);
  const Seeded kept = seed(0.2, 2, true, 0.6);
  ASSERT_GT(kept.st.removed_pore_filling, 0u);
  EXPECT_EQ(kept.st.hydrates + kept.st.removed_pore_filling, all.st.hydrates);
  for (const auto& h : kept.meta.hydrates) {
    EXPECT_LE(h.tan_alpha, 0.6);
    EXPECT_EQ(kept.w.particles.group[h.particle], 1);
  }
  EXPECT_EQ(kept.w.particles.size(), all.w.particles.size() - kept.st.removed_pore_filling);
  EXPECT_LT(kept.st.saturation, all.st.saturation);
}

TEST(Seeding, NoHydratesAroundTheBondOfAClump) {
  Seeded s = seed(0.2);  // clean: count hydrates whose parents we will pair into a clump
  World w;
  StateData meta = load_state(sample, w);
  meta.group_names.push_back("hydrate");
  // Bond the two grains of the most-seeded pair into a clump, then seed again (pairs
  // named by the grains' ids before seeding).
  std::vector<Index> before_seeding(s.w.particles.size());
  const std::vector<Index> sand = test::ids_of_group(s.w, 0);
  for (std::size_t k = 0; k < sand.size(); ++k) before_seeding[sand[k]] = static_cast<Index>(k);
  std::map<std::pair<Index, Index>, int> per_pair;
  for (const auto& h : s.meta.hydrates) ++per_pair[{before_seeding[h.parent_i], before_seeding[h.parent_j]}];
  const auto best = std::max_element(per_pair.begin(), per_pair.end(),
                                     [](const auto& a, const auto& b) { return a.second < b.second; });
  ASSERT_GT(best->second, 0);
  w.clump_of.assign(w.particles.size(), -1);
  w.clumps.add({best->first.first, best->first.second}, w.clump_of);
  SeedingSettings set;
  set.k = 0.2;
  const SeedingStats bonded = seed_hydrates(w, meta, 0, 1, set);
  const std::vector<Index> bonded_sand = test::ids_of_group(w, 0);
  const Index a = bonded_sand[best->first.first], b = bonded_sand[best->first.second];
  for (const auto& h : meta.hydrates) EXPECT_FALSE(h.parent_i == a && h.parent_j == b);
  EXPECT_EQ(w.clump_of.size(), w.particles.size());
  // The clump keeps its two grains under their new ids.
  ASSERT_EQ(w.clumps.size(), 1u);
  EXPECT_EQ(w.clumps.member[0], a);
  EXPECT_EQ(w.clumps.member[1], b);
  EXPECT_EQ(w.clump_of[a], 0);
  EXPECT_EQ(w.clump_of[b], 0);
  // The bond's ring is gone (its space may go to neighbouring rings' chains).
  EXPECT_EQ(bonded.qualifying_pairs + 1, s.st.qualifying_pairs);
}

TEST(Seeding, BadInputIsRejected) {
  EXPECT_THROW(seed(0.0), Error);
  EXPECT_THROW(seed(-0.1), Error);
  try {
    seed(20.0);  // hydrates larger than the cell allows
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("--k"), std::string::npos) << e.what();
  }
  try {
    seed(1.5);  // hydrates larger than every pore: nothing fits
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("no hydrate"), std::string::npos) << e.what();
  }
  World w;
  StateData meta = load_state(sample, w);
  for (auto& g : w.particles.group) g = 1;  // no sand left
  EXPECT_THROW(seed_hydrates(w, meta, 0, 1, SeedingSettings()), Error);
}

}  // namespace
}  // namespace hydem
