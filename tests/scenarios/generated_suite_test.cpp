// Generated scenes in suites and datasets: the exam and dev suites, the reserved seed ranges,
// random approaches and provenance tags. No rendering.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "doorsim/core/data_dir.h"
#include "doorsim/core/input_error.h"
#include "doorsim/scenarios/dataset.h"
#include "doorsim/scenarios/provenance.h"
#include "doorsim/scenarios/suite.h"
#include "doorsim/scenes/catalog.h"
#include "doorsim/scenes/scene_builder.h"

namespace doorsim::scenarios {
namespace {
namespace fs = std::filesystem;

fs::path write_suite(const std::string& name, const std::string& text) {
  const fs::path file = fs::temp_directory_path() / name;
  std::ofstream(file) << text;
  return file;
}

bool overlaps(std::pair<std::uint64_t, std::uint64_t> a, std::pair<std::uint64_t, std::uint64_t> b) {
  return a.first <= b.second && b.first <= a.second;
}

TEST(SeedRanges, NothingInTheRepositoryDrawsFromTheExamsRange) {
  const SuiteSpec exam = load_suite(data_dir() / "scenarios" / "suites" / "exam.yaml");
  ASSERT_FALSE(exam.generated_seeds.empty());
  int datasets = 0, suites = 0;
  for (const auto& e : fs::directory_iterator(data_dir() / "scenarios" / "datasets")) {
    if (e.path().extension() != ".yaml") continue;
    const DatasetConfig c = load_dataset_config(e.path());
    ++datasets;
    for (const auto& [split, range] : c.generated_seeds)
      for (const auto& x : exam.generated_seeds) EXPECT_FALSE(overlaps(range, x)) << e.path() << " " << split;
  }
  for (const auto& e : fs::directory_iterator(data_dir() / "scenarios" / "suites")) {
    if (e.path().extension() != ".yaml" || e.path().filename() == "exam.yaml") continue;
    const SuiteSpec s = load_suite(e.path());
    ++suites;
    for (const auto& range : s.generated_seeds)
      for (const auto& x : exam.generated_seeds) EXPECT_FALSE(overlaps(range, x)) << e.path();
  }
  EXPECT_GE(datasets, 2);
  EXPECT_GE(suites, 4);  // smoke, safety, sweep, dev
}

TEST(ExamSuite, ThousandsOfViewsOfUnseenDoorsAThirdWithoutAHandle) {
  const SuiteSpec exam = load_suite(data_dir() / "scenarios" / "suites" / "exam.yaml");
  EXPECT_GE(exam.scenarios.size(), 300u);
  EXPECT_GE(expand_views(exam).size(), 6000u);
  int handle_less = 0;
  for (const auto& sc : exam.scenarios) {
    EXPECT_EQ(sc.provenance, "unseen") << sc.name;
    EXPECT_FALSE(sc.scene_yaml.empty()) << "triage needs the scene's file";
    handle_less += scenes::build_scene(sc.scene).truth.handles.empty();
  }
  EXPECT_GE(3 * handle_less, static_cast<int>(exam.scenarios.size()));
}

TEST(GeneratedScenarios, OneScenarioPerSeedWithItsOwnFile) {
  const SuiteSpec s = load_suite(write_suite("doorsim_gen_suite.yaml", R"(
suite: gen
seed: 3
scenarios:
  - generated: {config: default, seeds: [10, 14]}
    approach: {random: {count: 3, distance_m: [0.8, 1.2], lateral_m: [-0.1, 0.1], yaw_deg: [-10, 10]}}
)"));
  ASSERT_EQ(s.scenarios.size(), 5u);
  EXPECT_EQ(s.scenarios[0].name, "gen_0000010");
  EXPECT_EQ(s.scenarios[4].name, "gen_0000014");
  for (const auto& sc : s.scenarios) {
    ASSERT_EQ(sc.poses.size(), 3u);
    for (const auto& p : sc.poses) {
      EXPECT_GE(p.distance_m, 0.8);
      EXPECT_LE(p.distance_m, 1.2);
      EXPECT_LE(std::abs(p.lateral_m), 0.1);
    }
    EXPECT_EQ(scenes::parse_scene_spec(sc.scene_yaml, "x").name, sc.name);
  }
  // Poses differ between scenarios (drawn from each one's name) and repeat from the seed.
  EXPECT_NE(s.scenarios[0].poses[0].distance_m, s.scenarios[1].poses[0].distance_m);
  const SuiteSpec again = load_suite(write_suite("doorsim_gen_suite.yaml", R"(
suite: gen
seed: 3
scenarios:
  - generated: {config: default, seeds: [10, 14]}
    approach: {random: {count: 3, distance_m: [0.8, 1.2], lateral_m: [-0.1, 0.1], yaw_deg: [-10, 10]}}
)"));
  EXPECT_EQ(again.scenarios[2].poses[1].distance_m, s.scenarios[2].poses[1].distance_m);
  EXPECT_EQ(again.hash, s.hash);
}

TEST(GeneratedScenarios, BadRangesAreInputErrors) {
  const auto error = [](const std::string& body) {
    try {
      load_suite(write_suite("doorsim_gen_bad.yaml", "suite: bad\nscenarios:\n  - " + body + "\n"));
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(error("generated: {config: default, seeds: [20, 10]}").find("seeds"), std::string::npos);
  EXPECT_NE(error("generated: {config: nosuch, seeds: [1, 2]}").find("config"), std::string::npos);
  EXPECT_NE(error("generated: {seeds: [1, 2], colour: red}").find("colour"), std::string::npos);
  EXPECT_NE(error("generated: {seeds: [1, 2]}\n    approach: {random: {count: 2, distance_m: [1.5, 0.7]}}").find("distance_m"),
            std::string::npos);
  EXPECT_NE(error("scene: oak_lever_matte\n    generated: {seeds: [1, 2]}").find("exactly one"), std::string::npos);
}

TEST(Provenance, CatalogueFamiliesBySplitGeneratedScenesBySeedRange) {
  DatasetConfig c;
  c.split_of_family = {{"oak_panel", "train"}, {"dark_walnut", "test"}};
  c.generated_seeds = {{"train", {100, 199}}, {"val", {200, 209}}};
  scenes::SceneSpec s;
  s.family = "oak_panel";
  EXPECT_EQ(provenance_of(s, c), "train");
  s.family = "dark_walnut";
  EXPECT_EQ(provenance_of(s, c), "test");
  s.family = "hand_made";
  EXPECT_EQ(provenance_of(s, c), "unseen");
  s.family = "gen_0000150";
  EXPECT_EQ(provenance_of(s, c), "train");
  s.family = "gen_0000205";
  EXPECT_EQ(provenance_of(s, c), "val");
  s.family = "gen_0000210";
  EXPECT_EQ(provenance_of(s, c), "unseen");
  s.family = "gen_12x";
  EXPECT_EQ(provenance_of(s, c), "unseen");
  // Against the default dataset: the catalogue's training families are `train`.
  EXPECT_EQ(provenance_of(scenes::load_catalog_scene("oak_lever_matte")), "train");
}

TEST(DatasetConfig, GeneratedSplitsMustNotOverlap) {
  const fs::path file = write_suite("doorsim_gen_dataset.yaml",
                                    "generated: {config: default, train: [100, 200], val: [150, 160]}\n");
  try {
    load_dataset_config(file);
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("overlaps"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace doorsim::scenarios
