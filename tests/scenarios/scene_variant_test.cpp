// The dataset's scene variants: the installation spans flush and deep leaves, with a casing and
// without, so the classifier cannot learn a casing's strip as part of a knob.
#include <gtest/gtest.h>

#include "doorsim/core/input_error.h"
#include "doorsim/scenarios/scene_variant.h"
#include "doorsim/scenes/catalog.h"

namespace doorsim::scenarios {
namespace {

TEST(SceneVariant, VariantZeroIsTheCatalogScene) {
  const scenes::SceneSpec base = scenes::load_catalog_scene("oak_knob_brushed");
  const scenes::SceneBuild b = scene_variant(base, 0, 123);
  EXPECT_EQ(b.spec.name, base.name);
  EXPECT_DOUBLE_EQ(b.spec.door.recess_m, base.door.recess_m);
  EXPECT_DOUBLE_EQ(b.spec.frame.width_m, base.frame.width_m);
}

TEST(SceneVariant, InstallationsSpanCasingAndRecess) {
  const scenes::SceneSpec base = scenes::load_catalog_scene("oak_knob_brushed");
  ASSERT_GT(base.frame.width_m, 0.0);
  int no_casing = 0, flush_no_casing = 0, deep = 0;
  const int n = 400;
  for (int i = 0; i < n; ++i) {
    const scenes::SceneBuild b = scene_variant(base, 1, 1000 + static_cast<std::uint64_t>(i));
    const double recess_m = b.spec.door.recess_m, casing_m = b.spec.frame.width_m;
    ASSERT_GE(recess_m, 0.0);
    ASSERT_LE(recess_m, 0.04);
    ASSERT_TRUE(casing_m == 0.0 || (casing_m >= 0.05 && casing_m <= 0.09)) << casing_m;
    if (casing_m == 0.0) ++no_casing;
    // A wall within the shadow image's 1.5 cm band of the door plane, and nothing standing
    // clear beside the leaf: the knob has no white strip next to it.
    if (casing_m == 0.0 && recess_m < 0.012) ++flush_no_casing;
    if (recess_m > 0.03) ++deep;
  }
  // Half without casing (binomial, n = 400: 3.5 standard deviations either side).
  EXPECT_GT(no_casing, 165);
  EXPECT_LT(no_casing, 235);
  // Flush and casing-less about 15% of the time, deep leaves about 25%.
  EXPECT_GT(flush_no_casing, 30);
  EXPECT_GT(deep, 60);
}

TEST(SceneVariant, SameSeedSameScene) {
  const scenes::SceneSpec base = scenes::load_catalog_scene("pine_knob_matte");
  const scenes::SceneBuild a = scene_variant(base, 2, 77), b = scene_variant(base, 2, 77);
  EXPECT_DOUBLE_EQ(a.spec.door.recess_m, b.spec.door.recess_m);
  EXPECT_DOUBLE_EQ(a.spec.door.width_m, b.spec.door.width_m);
  ASSERT_EQ(a.spec.fixtures.size(), b.spec.fixtures.size());
  for (std::size_t i = 0; i < a.spec.fixtures.size(); ++i) {
    EXPECT_DOUBLE_EQ(a.spec.fixtures[i].height_m, b.spec.fixtures[i].height_m);
  }
}

// A door as tall as it gets under a wall just tall enough for it without a casing: every jitter
// that draws a casing (half of them) no longer builds.
scenes::SceneSpec tight_wall_door() {
  return scenes::parse_scene_spec(R"(name: tight
family: test_family
wall: {height: 2.28}
door: {width: 0.9, height: 2.2}
frame: {width: 0.0}
fixtures:
- {kind: lever, material: matte}
)",
                                  "tight.yaml");
}

TEST(SceneVariant, AJitterThatDoesNotBuildIsDrawnAgainAndCounted) {
  // Regression: such a variant used to be the catalog scene itself, under the variant's number.
  const scenes::SceneSpec base = tight_wall_door();
  ASSERT_NO_THROW(scenes::build_scene(base));
  int total_redraws = 0;
  for (std::uint64_t seed = 0; seed < 40; ++seed) {
    int redraws = -1;
    const scenes::SceneBuild b = scene_variant(base, 1, seed, &redraws);
    ASSERT_GE(redraws, 0);
    total_redraws += redraws;
    EXPECT_EQ(b.spec.name, "tight_v1");
    EXPECT_EQ(b.spec.frame.width_m, 0.0);  // the draws that built have no casing
    // A real variant: jittered, not the base scene.
    EXPECT_NE(b.spec.door.recess_m, base.door.recess_m);
    // Deterministic, redraws included.
    int again = -1;
    EXPECT_DOUBLE_EQ(scene_variant(base, 1, seed, &again).spec.door.width_m, b.spec.door.width_m);
    EXPECT_EQ(again, redraws);
  }
  // About half the first draws need a redraw (binomial, n = 40).
  EXPECT_GT(total_redraws, 8);
}

TEST(SceneVariant, AVariantWithNoDrawThatBuildsIsAnInputError) {
  const scenes::SceneSpec base = tight_wall_door();
  int failures = 0;
  for (std::uint64_t seed = 0; seed < 20; ++seed) {
    try {
      scene_variant(base, 2, seed, nullptr, 1);
    } catch (const InputError& e) {
      ++failures;
      const std::string what = e.what();
      EXPECT_NE(what.find("tight.yaml"), std::string::npos) << what;
      EXPECT_NE(what.find("variant"), std::string::npos) << what;
      EXPECT_NE(what.find("2"), std::string::npos) << what;
    }
  }
  EXPECT_GT(failures, 3);
}

}  // namespace
}  // namespace doorsim::scenarios

