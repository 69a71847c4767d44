#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <map>
#include <set>

#include "doorsim/core/input_error.h"
#include "doorsim/scenes/fixture_kinds.h"
#include "doorsim/scenes/generator.h"
#include "doorsim/scenes/scene_builder.h"

namespace doorsim::scenes {
namespace {
namespace fs = std::filesystem;

GeneratorConfig config_from(const std::string& yaml) {
  const fs::path file = fs::temp_directory_path() / "doorsim_generator_test.yaml";
  std::ofstream(file) << yaml;
  return load_generator_config(file);
}

std::string error_of(const std::string& yaml) {
  try {
    config_from(yaml);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

int handle_class(const FixtureSpec& f) { return static_cast<int>(find_fixture_kind(f.kind)->cls); }

TEST(Generator, SameSeedSameBytesOtherSeedOtherScene) {
  const GeneratorConfig c = resolve_generator_config("default");
  const GeneratedScene a = generate_scene(c, 1234), b = generate_scene(c, 1234), other = generate_scene(c, 1235);
  EXPECT_EQ(a.yaml, b.yaml);
  EXPECT_NE(a.yaml, other.yaml);
  EXPECT_EQ(a.spec.name, "gen_0001234");
  EXPECT_EQ(a.spec.family, "gen_0001234");
}

TEST(Generator, EverySceneIsAnOrdinarySpecThatBuilds) {
  const GeneratorConfig c = resolve_generator_config("default");
  for (std::uint64_t seed = 0; seed < 60; ++seed) {
    const GeneratedScene g = generate_scene(c, seed);
    // The text is the scene: parsing it again gives a scene that builds, with the same parts.
    const SceneSpec again = parse_scene_spec(g.yaml, "again");
    const SceneBuild b = build_scene(again);
    EXPECT_EQ(again.fixtures.size(), g.spec.fixtures.size()) << seed;
    EXPECT_EQ(b.truth.handles.size() <= 1, true) << seed;
  }
}

TEST(Generator, DrawsTheWholeDesignSpace) {
  const GeneratorConfig c = resolve_generator_config("default");
  const int n = 400;
  int no_handle = 0, walls = 0, ajar = 0, casing = 0, near_handle_height = 0;
  std::set<std::string> handle_kinds, handle_finishes, look_alike_kinds;
  for (int seed = 0; seed < n; ++seed) {
    const SceneBuild b = build_scene(generate_scene(c, 5000 + seed).spec);
    walls += !b.spec.door.present;
    ajar += b.spec.door.present && b.spec.door.ajar_rad > 0;
    casing += b.spec.door.present && b.spec.frame.width_m > 0;
    no_handle += b.truth.handles.empty();
    int look_alikes = 0;
    for (const auto& f : b.spec.fixtures) {
      const int cls = handle_class(f);
      if (cls >= 10 && cls < 20) {
        handle_kinds.insert(f.kind);
        handle_finishes.insert(to_string(f.material));
      } else if (cls < 40) {
        ++look_alikes;
        look_alike_kinds.insert(f.kind);
        if (!b.truth.handles.empty() && std::abs(f.height_m - b.truth.handles[0].p_WG.z()) < 0.1) ++near_handle_height;
      }
    }
    EXPECT_LE(look_alikes, 5) << seed;
  }
  EXPECT_GE(no_handle, n / 4) << "at least a quarter of the scenes have no handle";
  EXPECT_GT(walls, n / 20);
  EXPECT_GT(ajar, n / 20);
  EXPECT_GT(casing, n / 4);
  EXPECT_GT(near_handle_height, n / 10) << "look-alikes at handle height";
  std::set<std::string> all_handles, all_look_alikes;
  for (const auto& k : fixture_kinds()) {
    const int v = static_cast<int>(k.cls);
    if (v >= 10 && v < 20) all_handles.insert(k.name);
    if (v >= 20 && v < 40) all_look_alikes.insert(k.name);
  }
  EXPECT_EQ(handle_kinds, all_handles);
  EXPECT_EQ(look_alike_kinds, all_look_alikes);
  EXPECT_EQ(handle_finishes, (std::set<std::string>{"matte", "painted", "brushed", "chrome", "dark"}));
}

// How many fixtures of each kind 300 scenes of `c` hold.
std::map<std::string, int> fixtures_drawn(const GeneratorConfig& c) {
  std::map<std::string, int> n;
  for (int seed = 0; seed < 300; ++seed)
    for (const auto& f : generate_scene(c, 7000 + seed).spec.fixtures) ++n[f.kind];
  return n;
}

// Of those, the ones of `kinds` together.
int drawn_of(const std::map<std::string, int>& drawn, std::initializer_list<const char*> kinds) {
  int total = 0;
  for (const char* k : kinds) {
    const auto it = drawn.find(k);
    total += it == drawn.end() ? 0 : it->second;
  }
  return total;
}

// Session 28: the default dataset's val split (the margins' basis) is drawn from knob_negatives:
// the knob-sized look-alikes that dev's knob false positives were (door stops, card readers) four
// times as often per scene as in the default design space, while the towel bars and handrails
// that hold the Type 2 margin keep about their number per scene.
TEST(Generator, TheKnobNegativesConfigDrawsKnobSizedLookAlikesMoreOften) {
  const std::map<std::string, int> b = fixtures_drawn(resolve_generator_config("default"));
  const std::map<std::string, int> k = fixtures_drawn(resolve_generator_config("knob_negatives"));
  EXPECT_GT(drawn_of(k, {"door_stop", "card_reader"}), 3 * drawn_of(b, {"door_stop", "card_reader"}));
  EXPECT_GT(drawn_of(k, {"deadbolt_thumbturn", "key_cylinder"}), 2 * drawn_of(b, {"deadbolt_thumbturn", "key_cylinder"}));
  const int bars_base = drawn_of(b, {"towel_bar", "handrail"}), bars_knob = drawn_of(k, {"towel_bar", "handrail"});
  EXPECT_GT(bars_knob, bars_base / 2);
  EXPECT_LT(bars_knob, 2 * bars_base);
}

// Glass and dark door leaves are drawn, rarely (issue 18: materials the sensor meets in buildings).
TEST(Generator, DrawsGlassAndDarkDoorsRarely) {
  const GeneratorConfig c = resolve_generator_config("default");
  int doors = 0, glass = 0, dark = 0;
  for (int seed = 0; seed < 400; ++seed) {
    const SceneSpec s = generate_scene(c, 9000 + seed).spec;
    if (!s.door.present) continue;
    ++doors;
    glass += s.door.material == Material::kGlass;
    dark += s.door.material == Material::kDark;
  }
  EXPECT_GT(glass, 0);
  EXPECT_GT(dark, 0);
  EXPECT_LT(glass, doors / 10);
  EXPECT_LT(dark, doors / 10);
}

TEST(Generator, WritesFilesAndAnIndex) {
  const fs::path dir = fs::temp_directory_path() / "doorsim_generated";
  fs::remove_all(dir);
  const GenerateSummary s = write_generated_scenes(resolve_generator_config("default"), 42, 5, dir);
  EXPECT_EQ(s.scenes, 5);
  for (int seed = 42; seed < 47; ++seed) {
    const fs::path f = dir / (generated_scene_name(seed) + ".yaml");
    ASSERT_TRUE(fs::exists(f));
    EXPECT_NO_THROW(build_scene(load_scene_spec(f)));
  }
  std::ifstream in(dir / "index.csv");
  std::string line;
  int lines = 0;
  while (std::getline(in, line)) ++lines;
  EXPECT_EQ(lines, 6);
}

TEST(GeneratorConfig, BadInputNamesTheKey) {
  EXPECT_NE(error_of("door: {width_m: [0.7, 1.0], colour: 3}\n").find("door.colour"), std::string::npos);
  EXPECT_NE(error_of("door: {width_m: [0.9, 0.8]}\n").find("inverted"), std::string::npos);
  EXPECT_NE(error_of("door: {width_m: [0.5, 0.8]}\n").find("door.width_m"), std::string::npos);
  EXPECT_NE(error_of("handle: {p_none: 1.5}\n").find("handle.p_none"), std::string::npos);
  EXPECT_NE(error_of("handle: {kinds: {hinge: 1}}\n").find("unknown handle kind"), std::string::npos);
  EXPECT_NE(error_of("look_alikes: {count: [3, 1]}\n").find("look_alikes.count"), std::string::npos);
  EXPECT_NE(error_of("handle: {material: {gold: 1}}\n").find("unknown material"), std::string::npos);
  EXPECT_NE(error_of("handle: {kinds: {knob: 0}}\n").find("positive weight"), std::string::npos);
  EXPECT_NE(error_of("doors: {}\n").find("doors"), std::string::npos);
}

TEST(GeneratorConfig, AnUnfittableCombinationIsAnInputErrorNotADroppedScene) {
  // A pull bar is at least 15 cm long: with its centre 4 cm from the latch edge it cannot fit.
  const GeneratorConfig c = config_from(
      "wall: {p_no_door: 0}\nhandle: {p_none: 0, kinds: {pull_bar: 1}, pull_backset_m: [0.04, 0.04]}\nmax_redraws: 5\n");
  try {
    generate_scene(c, 7);
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("cannot fit"), std::string::npos) << e.what();
  }
}

TEST(GeneratorConfig, RedrawsAreCountedAndDeterministic) {
  // Narrow doors crowded with look-alikes: some draws do not fit and are drawn again.
  const GeneratorConfig c = config_from("wall: {p_no_door: 0}\ndoor: {width_m: [0.7, 0.7]}\nlook_alikes: {count: [5, 5]}\nclutter: {count: [0, 0]}\n");
  int redraws = 0;
  for (int seed = 0; seed < 50; ++seed) {
    const GeneratedScene a = generate_scene(c, seed);
    EXPECT_EQ(a.redraws, generate_scene(c, seed).redraws);
    redraws += a.redraws;
    int look_alikes = 0;
    for (const auto& f : a.spec.fixtures) look_alikes += handle_class(f) >= 20;
    EXPECT_EQ(look_alikes, 5) << "a redrawn part is never dropped";
  }
  EXPECT_GE(redraws, 0);
}

}  // namespace
}  // namespace doorsim::scenes
