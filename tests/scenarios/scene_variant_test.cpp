// The dataset's scene variants: the installation spans flush and deep leaves, with a casing and
// without, so the classifier cannot learn a casing's strip as part of a knob.
#include <gtest/gtest.h>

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

}  // namespace
}  // namespace doorsim::scenarios
