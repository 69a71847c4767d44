// Dataset → grid → classifiers that beat chance by a wide margin on their validation folds.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "doorsim/core/input_error.h"
#include "doorsim/ensemble/model_file.h"
#include "doorsim/ensemble/training_run.h"
#include "doorsim/scenarios/dataset.h"

namespace doorsim {
namespace {

namespace fs = std::filesystem;

TEST(TrainEndToEnd, SmallDatasetThenGridBeatsChance) {
  const fs::path dir = fs::temp_directory_path() / "doorsim_e2e";
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(dir / "dataset.yaml") << "seed: 11\nvariants_per_scene: 2\nviews_per_variant: {train: 6, val: 0, test: 0}\n"
                                         "splits:\n  train: [oak_panel, white_office, grey_steel]\n";
  const auto config = scenarios::load_dataset_config(dir / "dataset.yaml");
  const auto summary = scenarios::generate_dataset(config, dir / "data", 2);
  ASSERT_GT(summary.images, 60);
  std::ofstream(dir / "grid.yaml") << "features: [COV]\npca: [0.85]\nclassifiers: [KNN-7, RT-7]\ntypes: [0, 2]\nfolds: 3\nseed: 3\n";
  const ensemble::Grid grid = ensemble::load_grid((dir / "grid.yaml").string());
  const auto results = ensemble::run_grid(dir / "data", grid, dir / "out", 2);
  ASSERT_EQ(results.size(), 4u);
  for (const auto& r : results) {
    // Type 0 is most of the data: "always type 0" would score F0.5 ≈ 0.8 for it but is flagged;
    // the lever/bar problem (type 2) has no such easy way out.
    EXPECT_FALSE(r.single_class) << r.classifier.name();
    EXPECT_GT(r.mean_f05, r.type == 2 ? 0.7 : 0.85) << "type " << r.type << " " << r.classifier.name();
  }
  for (const char* f : {"results.csv", "summary.csv", "tables.md", "misclassified.csv", "finished.csv"}) EXPECT_TRUE(fs::exists(dir / "out" / f)) << f;
  // finished.csv: a header and one row per configuration, as they finished.
  std::ifstream finished(dir / "out" / "finished.csv");
  int rows = 0;
  for (std::string line; std::getline(finished, line);) rows += !line.empty();
  EXPECT_EQ(rows, 1 + 4);
  // The grid records its dataset: the same manifest passes, another is an InputError naming the
  // record and both hashes.
  EXPECT_NO_THROW(ensemble::verify_grid_dataset(dir / "out", dir / "data" / "manifest.csv"));
  std::ofstream(dir / "other.csv") << "image,split,label,scene,family,variant\n";
  try {
    ensemble::verify_grid_dataset(dir / "out", dir / "other.csv");
    ADD_FAILURE() << "another dataset's manifest passed";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find((dir / "out" / "dataset.yaml").string()), std::string::npos) << m;
    EXPECT_NE(m.find(ensemble::file_hash(dir / "data" / "manifest.csv")), std::string::npos) << m;
    EXPECT_NE(m.find(ensemble::file_hash(dir / "other.csv")), std::string::npos) << m;
  }
  fs::remove_all(dir);
}

}  // namespace
}  // namespace doorsim
