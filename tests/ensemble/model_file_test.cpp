#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <opencv2/imgproc.hpp>
#include <random>
#include <sstream>

#include "doorsim/core/input_error.h"
#include "doorsim/ensemble/model_file.h"
#include "fuzz_findings.h"

namespace doorsim::ensemble {
namespace {

namespace fs = std::filesystem;

// Knob-like blobs (type 1) and lever-like bars (type 2) at random places and sizes.
void images(int n, std::uint64_t seed, std::vector<cv::Mat>& out, std::vector<int>& types) {
  std::mt19937_64 rng(seed);
  for (int i = 0; i < n; ++i) {
    cv::Mat img(150, 150, CV_8UC1, cv::Scalar(0));
    const int t = 1 + i % 2;
    const int cx = 60 + static_cast<int>(rng() % 30), cy = 60 + static_cast<int>(rng() % 30);
    if (t == 1) {
      cv::circle(img, {cx, cy}, 12 + static_cast<int>(rng() % 8), cv::Scalar(255), cv::FILLED);
    } else {
      cv::rectangle(img, {cx - 40, cy - 5}, {cx + 20, cy + 5}, cv::Scalar(255), cv::FILLED);
    }
    out.push_back(img);
    types.push_back(t);
  }
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string error_of(const fs::path& p) {
  try {
    TrainedModel::load(p);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(ModelFile, SaveLoadPredictIdentical) {
  std::vector<cv::Mat> train, test;
  std::vector<int> ttrain, ttest;
  images(60, 1, train, ttrain);
  images(40, 2, test, ttest);
  for (const char* clf : {"KNN-3", "RT-7", "ADA-DSC-2", "SVM-LIN"}) {
    const TrainedModel m = TrainedModel::train(train, ttrain, 1, FeatureKind::kCovariance, 0.85,
                                               *classifier_from_name(clf), 4, "abc123");
    const fs::path file = fs::temp_directory_path() / (std::string("doorsim_model_") + clf + ".yml.gz");
    m.save(file);
    EXPECT_GT(fs::file_size(file), 100u);
    EXPECT_GT(m.memory_bytes(), fs::file_size(file));  // compressed on disk
    const TrainedModel back = TrainedModel::load(file);
    EXPECT_EQ(back.predict(test), m.predict(test)) << clf;
    EXPECT_EQ(back.manifest_hash(), "abc123");
    EXPECT_EQ(back.classifier().name(), clf);
    int correct = 0;
    const auto p = m.predict(test);
    for (std::size_t i = 0; i < test.size(); ++i) correct += p[i] == (ttest[i] == 1 ? 1 : 0);
    EXPECT_GT(correct, 34) << clf;  // knobs from bars: far above chance
    fs::remove(file);
  }
}

TEST(ModelFile, BadFilesAreRejectedWithTheirReason) {
  std::vector<cv::Mat> train;
  std::vector<int> types;
  images(30, 3, train, types);
  const TrainedModel m = TrainedModel::train(train, types, 2, FeatureKind::kCovariance, 1.0,
                                             *classifier_from_name("KNN-3"), 1, "h");
  const fs::path plain = fs::temp_directory_path() / "doorsim_model_plain.yml";
  m.save(plain);
  const std::string text = slurp(plain);
  auto variant = [&](const std::string& name, std::string body) {
    const fs::path p = fs::temp_directory_path() / name;
    std::ofstream(p) << body;
    return p;
  };
  EXPECT_NE(error_of(fs::temp_directory_path() / "doorsim_no_model.yml.gz").find("no such model"), std::string::npos);
  EXPECT_FALSE(error_of(variant("doorsim_garbage.yml", "this: [is not, a model\n")).empty());
  std::string newer = text;
  newer.replace(newer.find("format_version: 1"), 17, "format_version: 9");
  EXPECT_NE(error_of(variant("doorsim_newer.yml", newer)).find("newer doorsim"), std::string::npos);
  std::string other = text;
  other.replace(other.find("feature_length: 1296"), 20, "feature_length: 3600");
  EXPECT_NE(error_of(variant("doorsim_other.yml", other)).find("another feature configuration"), std::string::npos);
  EXPECT_FALSE(error_of(variant("doorsim_cut.yml", text.substr(0, text.size() / 2))).empty());
  // A truncated compressed file.
  const fs::path gz = fs::temp_directory_path() / "doorsim_model_cut.yml.gz";
  m.save(gz);
  fs::resize_file(gz, fs::file_size(gz) / 2);
  EXPECT_FALSE(error_of(gz).empty());
  for (const char* f : {"doorsim_model_plain.yml", "doorsim_garbage.yml", "doorsim_newer.yml", "doorsim_other.yml",
                        "doorsim_cut.yml", "doorsim_model_cut.yml.gz"}) {
    fs::remove(fs::temp_directory_path() / f);
  }
}

// Inputs tests/fuzz found in model files (OpenCV's YAML reader hangs on them): input errors
// before OpenCV sees them.
TEST(ModelFile, DamagedFilesFromTheFuzzerAreInputErrors) {
  const fs::path corpus = fs::path(DOORSIM_TEST_DATA_DIR) / ".." / "fuzz" / "corpus" / "model_file";
  const auto findings = testing::fuzz_findings(corpus);
  for (const auto& f : findings) EXPECT_NE(error_of(f), "") << f;
  EXPECT_GE(findings.size(), 3u);
  EXPECT_NE(error_of(corpus / "finding-opencv-top-level-scalar-hang.yml").find("not a map"), std::string::npos);
  // yaml-cpp reads this one as a map; OpenCV's root ends at the `-}` line and the `-` after it hangs.
  EXPECT_NE(error_of(corpus / "finding-opencv-root-indented-hang.yml").find("line 2"), std::string::npos)
      << error_of(corpus / "finding-opencv-root-indented-hang.yml");
}

}  // namespace
}  // namespace doorsim::ensemble
