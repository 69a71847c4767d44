// Resumed work is keyed by what determined it: each input of a suite run and of a dataset is
// edited between two runs, and the records made from the old input are redone, not reused (the
// counts say how many), while records of unchanged inputs are reused. `merge` refuses shards of
// another program version, model or scene files.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "doorsim/core/data_dir.h"
#include "doorsim/core/input_error.h"
#include "doorsim/scenarios/dataset.h"
#include "doorsim/scenarios/suite_runner.h"
#include "file_bytes.h"
#include "synthetic_ensemble.h"

namespace doorsim::scenarios {
namespace {

namespace fs = std::filesystem;

void append(const fs::path& p, const std::string& text) { std::ofstream(p, std::ios::app) << text; }

// A data folder whose catalogue scenes and sensor profiles are copies (so a test may edit them)
// and everything else links to the real one; DOORSIM_DATA_DIR points at it while in scope.
class DataCopy {
 public:
  explicit DataCopy(const fs::path& dir) : dir_(dir), real_(data_dir()) {
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    for (const auto& e : fs::directory_iterator(real_)) {
      const std::string n = e.path().filename().string();
      if (n == "scenes" || n == "sim") {
        fs::create_directories(dir_ / n);
        for (const auto& f : fs::directory_iterator(e.path())) {
          const std::string m = f.path().filename().string();
          if (m == "catalog" || m == "profiles") {
            fs::copy(f.path(), dir_ / n / m, fs::copy_options::recursive);
          } else {
            fs::create_directory_symlink(f.path(), dir_ / n / m);
          }
        }
      } else if (n != "out" && n != "build") {
        fs::create_symlink(e.path(), dir_ / n);
      }
    }
    setenv("DOORSIM_DATA_DIR", dir_.c_str(), 1);
  }
  ~DataCopy() { unsetenv("DOORSIM_DATA_DIR"); }
  fs::path path() const { return dir_; }

 private:
  fs::path dir_, real_;
};

const char* kSceneFile = R"(name: my_door
family: test_family
door: {width: 0.9, hinge_side: left}
fixtures:
- {kind: lever, material: matte}
)";

TEST(ResumeFingerprint, SuiteViewsOfAnEditedInputAreRedone) {
  const fs::path dir = fs::temp_directory_path() / "doorsim_resume_suite";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const DataCopy data(dir / "data");
  std::ofstream(dir / "my_door.yaml") << kSceneFile;
  fs::copy_file(data.path() / "sim" / "profiles" / "xtion.yaml", dir / "sensor.yaml");
  std::ofstream(dir / "detector.yaml") << "{}\n";
  std::ofstream(dir / "tiny.yaml") << R"(suite: tiny
seed: 5
sensor: sensor.yaml
detector: detector.yaml
defaults:
  approach: {poses: [[0.9, 0.0, 0.0], [1.1, 0.1, 15]]}
scenarios:
  - scene: )" << (dir / "my_door.yaml").string() << R"(
  - scene: wall_switches_sign
)";
  // The suite names its profile relative to the working folder.
  const fs::path cwd = fs::current_path();
  fs::current_path(dir);
  const ensemble::StackedEnsemble e = testing::synthetic_ensemble();
  RunOptions o;
  o.model = "synthetic";
  o.jobs = 2;
  const auto run = [&] { return run_suite(load_suite(dir / "tiny.yaml"), e, o, dir / "out"); };
  const ShardOutput first = run();
  ASSERT_EQ(first.views.size(), 4u);
  EXPECT_EQ(first.resumed, 0);
  const auto records = [](const ShardOutput& r) {
    std::string out;
    for (const auto& v : r.views) out += v.to_json().dump() + "\n";
    return out;
  };
  const std::string bytes = records(first);
  // Nothing changed: every record is reused.
  ShardOutput again = run();
  EXPECT_EQ(again.resumed, 4);
  EXPECT_EQ(again.redone, 0);
  EXPECT_EQ(records(again), bytes);

  // The scene file of the first scenario: its two views only.
  append(dir / "my_door.yaml", "# edited\n");
  again = run();
  EXPECT_EQ(again.redone, 2);
  EXPECT_EQ(again.resumed, 2);
  // A catalogue scene file: the second scenario's views.
  append(data.path() / "scenes" / "catalog" / "wall_switches_sign.yaml", "# edited\n");
  again = run();
  EXPECT_EQ(again.redone, 2);
  EXPECT_EQ(again.resumed, 2);
  // The sensor profile, the detector parameters, the suite's text, the model/program: all views.
  for (const fs::path& f : {dir / "sensor.yaml", dir / "detector.yaml", dir / "tiny.yaml"}) {
    append(f, "# edited\n");
    again = run();
    EXPECT_EQ(again.redone, 4) << f;
    EXPECT_EQ(again.resumed, 0) << f;
  }
  o.fingerprint = "another program or model file";
  again = run();
  EXPECT_EQ(again.redone, 4);
  // Comments only: the results are the first run's, view for view.
  EXPECT_EQ(records(again), bytes);
  // A damaged record is redone too.
  std::ofstream(dir / "out" / ".views" / "0000001.json") << "{\"fingerprint\": ";
  again = run();
  EXPECT_EQ(again.redone, 1);
  EXPECT_EQ(again.resumed, 3);
  fs::current_path(cwd);
  if (!HasFailure()) fs::remove_all(dir);
}

// Rewrites the header line of a shard file with one field changed.
void edit_header(const fs::path& file, const std::string& key, const std::string& value) {
  std::ifstream in(file);
  std::string header, rest, line;
  std::getline(in, header);
  while (std::getline(in, line)) rest += line + "\n";
  in.close();
  nlohmann::json h = nlohmann::json::parse(header);
  h[key] = value;
  std::ofstream(file) << h.dump() << "\n" << rest;
}

TEST(ResumeFingerprint, MergeRefusesShardsOfAnotherProgramModelOrScenes) {
  const fs::path dir = fs::temp_directory_path() / "doorsim_resume_merge";
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(dir / "my_door.yaml") << kSceneFile;
  std::ofstream(dir / "tiny.yaml") << "suite: tiny\nseed: 5\ndefaults:\n  approach: {poses: [[0.9, 0.0, 0.0], [1.1, 0.1, 15]]}\n"
                                      "scenarios:\n  - scene: "
                                   << (dir / "my_door.yaml").string() << "\n";
  const SuiteSpec suite = load_suite(dir / "tiny.yaml");
  const ensemble::StackedEnsemble e = testing::synthetic_ensemble();
  RunOptions o;
  o.model = "synthetic";
  o.program_version = "1.2.3";
  o.model_hash = "00000000000000aa";
  o.triage = false;
  for (int i = 0; i < 2; ++i) {
    o.shard = i;
    o.shard_count = 2;
    run_suite(suite, e, o, dir / ("s" + std::to_string(i)));
  }
  ShardExpectation expect;
  expect.program_version = "1.2.3";
  expect.model_hash = [](const std::string&) { return std::string("00000000000000aa"); };
  const std::vector<fs::path> dirs{dir / "s0", dir / "s1"};
  EXPECT_EQ(merge_shards(suite, dirs, dir / "m", expect, nullptr, nullptr).size(), 2u);
  const auto message = [&](const ShardExpectation& x, const SuiteSpec& s) {
    try {
      merge_shards(s, dirs, dir / "m", x, nullptr, nullptr);
    } catch (const InputError& err) {
      return std::string(err.what());
    }
    return std::string("merged");
  };
  // Another program version here than the shards'.
  ShardExpectation newer = expect;
  newer.program_version = "1.2.4";
  EXPECT_NE(message(newer, suite).find("'1.2.3'"), std::string::npos) << message(newer, suite);
  EXPECT_NE(message(newer, suite).find("program"), std::string::npos);
  // The model file here is not the one the shards ran.
  ShardExpectation other_model = expect;
  other_model.model_hash = [](const std::string&) { return std::string("00000000000000bb"); };
  EXPECT_NE(message(other_model, suite).find("model_hash"), std::string::npos) << message(other_model, suite);
  // The scene file changed since the shards ran.
  std::ofstream(dir / "my_door.yaml", std::ios::app) << "# edited\n";
  EXPECT_NE(message(expect, load_suite(dir / "tiny.yaml")).find("inputs_hash"), std::string::npos);
  std::ofstream(dir / "my_door.yaml") << kSceneFile;
  // Shards that disagree with each other: another model, another program.
  edit_header(dir / "s1" / "shard-1-of-2.jsonl", "model_hash", "00000000000000cc");
  ShardExpectation no_model = expect;
  no_model.model_hash = {};
  EXPECT_NE(message(no_model, suite).find("model_hash"), std::string::npos) << message(no_model, suite);
  edit_header(dir / "s1" / "shard-1-of-2.jsonl", "model_hash", "00000000000000aa");
  edit_header(dir / "s1" / "shard-1-of-2.jsonl", "program", "0.9");
  EXPECT_NE(message(expect, suite).find("'0.9'"), std::string::npos) << message(expect, suite);
  if (!HasFailure()) fs::remove_all(dir);
}

const char* kDataset = R"(seed: 11
variants_per_scene: 2
views_per_variant: {train: 2, val: 1, test: 1}
splits:
  train: [test_family]
  test: [hotel_room]
)";

TEST(ResumeFingerprint, DatasetViewsOfAnEditedInputAreRedone) {
  const fs::path dir = fs::temp_directory_path() / "doorsim_resume_dataset";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const DataCopy data(dir / "data");
  std::ofstream(dir / "my_door.yaml") << kSceneFile;
  fs::copy_file(data.path() / "sim" / "profiles" / "xtion.yaml", dir / "sensor.yaml");
  const auto write_config = [&](const std::string& extra) {
    std::ofstream(dir / "ds.yaml") << kDataset << "sensor: " << (dir / "sensor.yaml").string() << "\nscenes: ["
                                   << (dir / "my_door.yaml").string() << ", hotel_knob_brushed]\n"
                                   << extra;
  };
  write_config("");
  const auto run = [&](const fs::path& out, const std::string& program = "") {
    return generate_dataset(load_dataset_config(dir / "ds.yaml"), out, 2, {}, program);
  };
  DatasetSummary s = run(dir / "out");
  ASSERT_EQ(s.views, 2 * 2 + 2 * 1);  // my_door: 2 variants x 2 train views; hotel: 2 x 1 test view
  EXPECT_EQ(s.views_redone, 0);
  s = run(dir / "out");
  EXPECT_EQ(s.views_resumed, 6);
  EXPECT_EQ(s.views_redone, 0);

  // The scene file: its 4 views; the catalogue scene file: its 2.
  append(dir / "my_door.yaml", "# edited\n");
  s = run(dir / "out");
  EXPECT_EQ(s.views_redone, 4);
  EXPECT_EQ(s.views_resumed, 2);
  append(data.path() / "scenes" / "catalog" / "hotel_knob_brushed.yaml", "# edited\n");
  s = run(dir / "out");
  EXPECT_EQ(s.views_redone, 2);
  EXPECT_EQ(s.views_resumed, 4);
  // The sensor profile, the program: every view.
  append(dir / "sensor.yaml", "# edited\n");
  EXPECT_EQ(run(dir / "out").views_redone, 6);
  EXPECT_EQ(run(dir / "out", "doorsim 9.9").views_redone, 6);
  // The config: a changed envelope redoes every view, and the manifest has no row of the old
  // envelope: it is the one a fresh folder gets, byte for byte, and so are its images.
  write_config("envelope: {distance_m: [0.8, 1.2]}\n");
  EXPECT_EQ(run(dir / "out", "doorsim 9.9").views_redone, 6);
  run(dir / "fresh", "doorsim 9.9");
  EXPECT_EQ(testing::file_bytes(dir / "out" / "manifest.csv"), testing::file_bytes(dir / "fresh" / "manifest.csv"));
  const auto images = [](const fs::path& root) {
    std::map<std::string, std::string> out;
    for (const auto& e : fs::recursive_directory_iterator(root)) {
      const std::string rel = fs::relative(e.path(), root).string();
      if (e.is_regular_file() && e.path().extension() == ".png") out[rel] = testing::file_bytes(e.path());
    }
    return out;
  };
  EXPECT_TRUE(images(dir / "out") == images(dir / "fresh"));
  if (!HasFailure()) fs::remove_all(dir);
}

}  // namespace
}  // namespace doorsim::scenarios
