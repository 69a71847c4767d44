// End-to-end tests of the doorsim command line, as a user runs it.
#include <gtest/gtest.h>

#include "file_bytes.h"
#include <mujoco/mujoco.h>
#include <pcl/io/pcd_io.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <fmt/format.h>
#include <sstream>
#include <opencv2/imgcodecs.hpp>
#include <sys/wait.h>
#include <Eigen/Geometry>

namespace fs = std::filesystem;

namespace {

struct Result {
  int status = -1;
  std::string out;  // stdout and stderr
};

Result run(const std::string& args, const std::string& env = "") {
  const std::string cmd = env + std::string(DOORSIM_EXE) + " " + args + " 2>&1";
  Result r;
  FILE* pipe = popen(cmd.c_str(), "r");
  std::array<char, 4096> buf{};
  while (std::fgets(buf.data(), buf.size(), pipe) != nullptr) r.out += buf.data();
  const int raw = pclose(pipe);
  r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  return r;
}

fs::path temp_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("doorsim_cli_" + name);
  fs::remove_all(d);
  return d;
}

int line_count(const std::string& s) { return static_cast<int>(std::count(s.begin(), s.end(), '\n')); }

TEST(Cli, HelpExplainsEverySubcommand) {
  const Result r = run("--help");
  EXPECT_EQ(r.status, 0);
  for (const char* sub : {"demo", "scenes", "render", "detect", "sensor-check", "sensor-compare", "dataset", "train",
                          "ensemble", "classify", "run", "merge", "evaluate"}) {
    EXPECT_NE(r.out.find(sub), std::string::npos) << sub;
  }
  for (const char* sub : {"demo", "scenes", "render", "scenes list", "scenes export", "scenes generate", "detect", "sensor-check",
                          "sensor-compare", "dataset", "train", "ensemble", "classify", "run", "merge", "evaluate"}) {
    const Result h = run(std::string(sub) + " --help");
    EXPECT_EQ(h.status, 0) << sub;
    EXPECT_NE(h.out.find("Usage"), std::string::npos) << sub;
  }
}

TEST(Cli, RenderWritesARegisteredFrame) {
  const fs::path out = temp_dir("render");
  const Result r = run("render --scene oak_lever_matte --approach \"1.0 0.1 10\" --look-at-handle --out " + out.string());
  ASSERT_EQ(r.status, 0) << r.out;
  for (const char* f : {"cloud.pcd", "depth.png", "rgb.png", "labels.png", "truth.json"}) {
    EXPECT_TRUE(fs::exists(out / f)) << f;
  }
  const cv::Mat depth = cv::imread((out / "depth.png").string(), cv::IMREAD_UNCHANGED);
  ASSERT_EQ(depth.type(), CV_16UC1);
  ASSERT_EQ(depth.cols, 640);
  ASSERT_EQ(depth.rows, 480);
  const cv::Mat labels = cv::imread((out / "labels.png").string(), cv::IMREAD_UNCHANGED);
  ASSERT_EQ(labels.type(), CV_8UC1);
  std::ifstream jf(out / "truth.json");
  const nlohmann::json truth = nlohmann::json::parse(jf);
  EXPECT_EQ(truth["scene"], "oak_lever_matte");
  ASSERT_EQ(truth["handles"].size(), 1u);
  const auto& h = truth["handles"][0];
  EXPECT_EQ(h["type"], 2);
  // Looking at the handle: its grasp point is at the image centre, on pixels labelled lever (11),
  // whose depth is a little nearer than the grasp point.
  const double u = h["pixel"][0], v = h["pixel"][1];
  EXPECT_NEAR(u, 319.5, 1.0);
  EXPECT_NEAR(v, 239.5, 1.0);
  EXPECT_EQ(labels.at<unsigned char>(static_cast<int>(v), static_cast<int>(u)), 11);
  const double z_mm = depth.at<std::uint16_t>(static_cast<int>(v), static_cast<int>(u));
  const double p_CG_z = h["p_CG"][2];
  EXPECT_GT(z_mm, 1000 * p_CG_z - 40);
  EXPECT_LT(z_mm, 1000 * p_CG_z);
  // The cloud is organized 640×480 and agrees with the depth image.
  pcl::PointCloud<pcl::PointXYZRGBA> cloud;
  ASSERT_EQ(pcl::io::loadPCDFile((out / "cloud.pcd").string(), cloud), 0);
  EXPECT_EQ(cloud.width, 640u);
  EXPECT_EQ(cloud.height, 480u);
  EXPECT_NEAR(cloud.at(static_cast<int>(u), static_cast<int>(v)).z * 1000, z_mm, 0.6);
  // truth.json's camera pose has a unit quaternion.
  const auto& q = truth["X_WC"]["quaternion_xyzw"];
  EXPECT_NEAR(double(q[0]) * double(q[0]) + double(q[1]) * double(q[1]) + double(q[2]) * double(q[2]) +
                  double(q[3]) * double(q[3]),
              1.0, 1e-9);
  fs::remove_all(out);
}

TEST(Cli, BadInputIsOneLineAndExitTwo) {
  const fs::path out = temp_dir("bad");
  const fs::path spec = fs::temp_directory_path() / "doorsim_cli_bad_spec.yaml";
  std::ofstream(spec) << "family: t\ndoor: {width: 0.9}\nfixtures:\n  - {kind: lever, backset: 2.0}\n";
  const fs::path suite = fs::path(DOORSIM_SOURCE_DIR) / "scenarios" / "suites" / "smoke.yaml";
  const fs::path bad_suite = fs::temp_directory_path() / "doorsim_cli_bad_suite.yaml";
  std::ofstream(bad_suite) << "scenarios:\n  - scene: oak_lever_matte\n    approach: {sweep: {distance_m: [1, 1.2, 2], yaw_deg: [20, -20, 3]}}\n";
  const fs::path bad_ensemble = fs::temp_directory_path() / "doorsim_cli_bad_ensemble.yaml";
  std::ofstream(bad_ensemble) << "members: [T9-HOG-75-KNN-3]\n";
  fs::create_directories(out);
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"render --scene no_such_scene --out " + out.string(), "no_such_scene"},
      {"render --scene oak_lever_matte --approach \"1 0\" --out " + out.string(), "--approach"},
      {"render --scene oak_lever_matte --approach \"1 0 x\" --out " + out.string(), "'x'"},
      {"render --scene oak_lever_matte --head \"0 80\" --out " + out.string(), "head_2_joint"},
      {"render --scene " + spec.string() + " --out " + out.string(), "fixtures[0].backset"},
      {"render --scene /nonexistent/spec.yaml --out " + out.string(), "/nonexistent/spec.yaml"},
      {"render --scene oak_lever_matte --bogus-option --out " + out.string(), "bogus"},
      {"scenes export no_such_scene --out " + out.string() + "/x.xml", "no_such_scene"},
      {"demo --set /nonexistent/set.yaml --out " + out.string(), "set.yaml"},
      {"run /nonexistent/suite.yaml --out " + out.string(), "/nonexistent/suite.yaml"},
      {"run " + suite.string() + " --shard 3/2 --out " + out.string(), "--shard"},
      {"run " + suite.string() + " --shard two --out " + out.string(), "--shard"},
      {"run " + suite.string() + " --filter 'zzz*' --model " + out.string() + "/none.yml.gz --out " + out.string(), "none.yml.gz"},
      {"run " + bad_suite.string() + " --out " + out.string(), "scenarios[0].approach.sweep.yaw_deg[1]"},
      {"merge " + suite.string() + " " + out.string() + " --out " + out.string(), "shard"},
      {"classify --model /nonexistent/e.yml.gz x.png", "/nonexistent/e.yml.gz"},
      {"ensemble --config " + bad_ensemble.string() + " --out " + out.string() + "/e.yml.gz", "members[0]"},
      {"train --data /tmp --grid-results /tmp --out " + out.string(), "--grid-results"},
  };
  for (const auto& [args, needle] : cases) {
    const Result r = run(args);
    EXPECT_EQ(r.status, 2) << args << "\n" << r.out;
    EXPECT_EQ(line_count(r.out), 1) << args << "\n" << r.out;
    EXPECT_NE(r.out.find(needle), std::string::npos) << args << "\n" << r.out;
  }
  EXPECT_FALSE(fs::exists(out / "cloud.pcd"));
  fs::remove(spec);
}

TEST(Cli, DetectOnARenderedSceneFindsTheHandle) {
  const fs::path out = temp_dir("detect_scene");
  const Result r = run("detect --scene oak_lever_chrome --approach \"1.0 0.1 10\" --seed 3 --out " + out.string());
  ASSERT_EQ(r.status, 0) << r.out;
  for (const char* f : {"candidates.json", "overlay.png", "shadow_00.png", "cloud.pcd", "truth.json"}) {
    EXPECT_TRUE(fs::exists(out / f)) << f;
  }
  std::ifstream jf(out / "candidates.json");
  const nlohmann::json j = nlohmann::json::parse(jf);
  EXPECT_EQ(j["format"], "doorsim.candidates/1");
  bool found = false;
  for (const auto& h : j["truth"]["handles"]) found = found || h["found"].get<bool>();
  EXPECT_TRUE(found) << j.dump(1);
  const cv::Mat shadow = cv::imread((out / "shadow_00.png").string(), cv::IMREAD_UNCHANGED);
  EXPECT_EQ(shadow.rows, 150);
  EXPECT_EQ(shadow.type(), CV_8UC1);
  fs::remove_all(out);
}

TEST(Cli, DetectOnTheRealKinectCloud) {
  const fs::path out = temp_dir("detect_kinect");
  const std::string pcd = std::string(DOORSIM_TEST_DATA_DIR) + "/real-kinect/floor_laptop_box.pcd";
  const Result r = run("detect --cloud " + pcd + " --auto-level --out " + out.string());
  ASSERT_EQ(r.status, 0) << r.out;
  std::ifstream jf(out / "candidates.json");
  const nlohmann::json j = nlohmann::json::parse(jf);
  EXPECT_TRUE(j["candidates"].empty());
  EXPECT_TRUE(fs::exists(out / "overlay.png"));
  // Bad real-cloud input: one line, exit 2.
  const fs::path cut = fs::temp_directory_path() / "doorsim_cli_cut.pcd";
  fs::copy_file(pcd, cut, fs::copy_options::overwrite_existing);
  fs::resize_file(cut, fs::file_size(cut) / 3);
  for (const std::string& args : {"detect --cloud " + cut.string() + " --auto-level --out " + out.string(),
                                  "detect --cloud " + pcd + " --out " + out.string(),
                                  "detect --cloud " + pcd + " --joints \"0 0 0 90\" --out " + out.string(),
                                  "detect --cloud " + pcd + " --camera-pose \"0 0 1\" --out " + out.string()}) {
    const Result bad = run(args);
    EXPECT_EQ(bad.status, 2) << args << "\n" << bad.out;
    EXPECT_EQ(line_count(bad.out), 1) << args << "\n" << bad.out;
  }
  fs::remove(cut);
  fs::remove_all(out);
}

TEST(Cli, SensorCheckPassesOnXtion) {
  const Result r = run("sensor-check --sensor xtion --seed 2");
  EXPECT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("24 of 24 checks within tolerance"), std::string::npos) << r.out;
  const Result ideal = run("sensor-check --sensor ideal");
  EXPECT_EQ(ideal.status, 1) << ideal.out;  // a perfect sensor is not an Xtion
}

// The real Kinect frame's floor patch against the same plane rendered through kinect_v1: both
// columns, with numbers a real Kinect and the profile give.
TEST(Cli, SensorCompareOnTheRealKinectFloor) {
  const std::string pcd = std::string(DOORSIM_TEST_DATA_DIR) + "/real-kinect/floor_laptop_box.pcd";
  const Result r = run("sensor-compare --real " + pcd + " --box \"20 60 120 140\" --sensor kinect_v1 --seed 3");
  ASSERT_EQ(r.status, 0) << r.out;
  // "| measure | real | sim |" rows: read both columns of a row by its label.
  auto columns = [&r](const std::string& label) {
    const auto at = r.out.find("| " + label);
    EXPECT_NE(at, std::string::npos) << label << "\n" << r.out;
    std::istringstream line(r.out.substr(at, r.out.find('\n', at) - at));
    std::string bar, skip;
    std::getline(line, skip, '|');
    std::getline(line, skip, '|');
    std::string real, sim;
    std::getline(line, real, '|');
    std::getline(line, sim, '|');
    return std::pair<double, double>{std::stod(real), std::stod(sim)};
  };
  EXPECT_NE(r.out.find("|      real |       sim |"), std::string::npos) << r.out;
  const auto [real_sigma, sim_sigma] = columns("residual sigma in depth (mm)");
  // Depth (z) residual of the floor at 1.27 m and 60° incidence: 3.33 mm measured; Nguyen's
  // model gives less (2.6 head-on, more at this slant).
  EXPECT_GT(real_sigma, 3.0);
  EXPECT_LT(real_sigma, 3.6);
  EXPECT_GT(sim_sigma, 2.0);
  EXPECT_LT(sim_sigma, 3.6);
  const auto [real_normal, sim_normal] = columns("residual sigma along the normal (mm)");
  EXPECT_GT(real_normal, 1.6);
  EXPECT_LT(real_normal, 2.2);
  EXPECT_GT(sim_normal, 1.0);
  const auto [real_lag1, sim_lag1] = columns("autocorrelation along a row, lag 1 px");
  EXPECT_NEAR(real_lag1, 0.82, 0.02);
  EXPECT_NEAR(sim_lag1, real_lag1, 0.1);
  const auto [real_col1, sim_col1] = columns("autocorrelation along a column, lag 1 px");
  EXPECT_NEAR(real_col1, 0.67, 0.02);
  EXPECT_NEAR(sim_col1, real_col1, 0.15);
  const auto [real_step, sim_step] = columns("smallest depth step (mm)");
  EXPECT_NEAR(real_step, 4.0, 0.5);  // 1/8 px of disparity at 1.14 m, the box's nearest depth
  EXPECT_NEAR(sim_step, real_step, 0.8);
  const auto [real_none, sim_none] = columns("pixels without return (%)");
  EXPECT_LT(real_none, 5.0);
  EXPECT_LT(sim_none, 5.0);
  // Bad input: one line, exit 2.
  for (const std::string& args : std::vector<std::string>{"sensor-compare --real " + pcd + " --box \"600 400 700 470\"",
                                  "sensor-compare --real " + pcd + " --box \"20 60 120\"",
                                  "sensor-compare --real /nonexistent.pcd --box \"20 60 120 140\""}) {
    const Result bad = run(args);
    EXPECT_EQ(bad.status, 2) << args << "\n" << bad.out;
    EXPECT_EQ(line_count(bad.out), 1) << args << "\n" << bad.out;
  }
}

TEST(Cli, DatasetThenTrainWithABestModelSaved) {
  const fs::path dir = temp_dir("dataset_train");
  fs::create_directories(dir);
  std::ofstream(dir / "ds.yaml") << "seed: 3\nvariants_per_scene: 1\nviews_per_variant: {train: 6}\n"
                                    "splits: {train: [oak_panel, apartment]}\n";
  std::ofstream(dir / "grid.yaml") << "features: [COV]\npca: [0.85]\nclassifiers: [KNN-3]\ntypes: [0]\nfolds: 3\n";
  const Result d = run("dataset --config " + (dir / "ds.yaml").string() + " --out " + (dir / "data").string());
  ASSERT_EQ(d.status, 0) << d.out;
  EXPECT_NE(d.out.find("manifest"), std::string::npos);
  EXPECT_TRUE(fs::exists(dir / "data" / "manifest.csv"));
  const Result t = run("train --data " + (dir / "data").string() + " --grid " + (dir / "grid.yaml").string() +
                       " --out " + (dir / "train").string() + " --save-best");
  ASSERT_EQ(t.status, 0) << t.out;
  for (const char* f : {"results.csv", "summary.csv", "tables.md", "misclassified.csv", "model_type0.yml.gz"}) {
    EXPECT_TRUE(fs::exists(dir / "train" / f)) << f;
  }
  // A training image that no longer loads: exit 2, one line naming the manifest and the image.
  {
    std::ifstream manifest(dir / "data" / "manifest.csv");
    std::string line;
    std::getline(manifest, line);
    std::getline(manifest, line);
    const std::string image = line.substr(0, line.find(','));
    std::ofstream(dir / "data" / image) << "not a png";
    const Result bad = run("train --data " + (dir / "data").string() + " --grid " + (dir / "grid.yaml").string() +
                           " --out " + (dir / "train2").string() + " --save-best");
    EXPECT_EQ(bad.status, 2) << bad.out;
    EXPECT_EQ(line_count(bad.out), 1) << bad.out;
    EXPECT_NE(bad.out.find(image), std::string::npos) << bad.out;
  }
  // Bad input: a folder that is no dataset, an unknown grid entry.
  std::ofstream(dir / "bad_grid.yaml") << "features: [SIFT]\npca: [0.85]\nclassifiers: [KNN-3]\n";
  for (const std::string& args : {"train --data " + dir.string() + " --grid quick --out " + (dir / "x").string(),
                                  "train --data " + (dir / "data").string() + " --grid " + (dir / "bad_grid.yaml").string() +
                                      " --out " + (dir / "x").string(),
                                  "dataset --config " + (dir / "grid.yaml").string() + " --out " + (dir / "y").string()}) {
    const Result bad = run(args);
    EXPECT_EQ(bad.status, 2) << args << "\n" << bad.out;
    EXPECT_EQ(line_count(bad.out), 1) << args << "\n" << bad.out;
  }
  fs::remove_all(dir);
}

TEST(Cli, ScenesListAndExport) {
  const Result list = run("scenes list");
  ASSERT_EQ(list.status, 0) << list.out;
  EXPECT_GE(line_count(list.out), 42);
  EXPECT_NE(list.out.find("hotel_lever_chrome"), std::string::npos);
  const fs::path out = temp_dir("export");
  const Result exp = run("scenes export walnut_knob_chrome --out " + (out / "walnut.xml").string());
  ASSERT_EQ(exp.status, 0) << exp.out;
  char error[1000] = "";
  mjModel* m = mj_loadXML((out / "walnut.xml").string().c_str(), nullptr, error, sizeof error);
  ASSERT_NE(m, nullptr) << error;
  EXPECT_GE(mj_name2id(m, mjOBJ_GEOM, "f0_knob_knob"), 0);
  mj_deleteModel(m);
  fs::remove_all(out);
}

TEST(Cli, DemoRendersTheDemoSet) {
  const fs::path out = temp_dir("demo");
  const Result r = run("demo --out " + out.string());
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_TRUE(fs::exists(out / "overview.png"));
  int frames = 0;
  for (const auto& e : fs::directory_iterator(out)) {
    if (e.is_directory()) {
      ++frames;
      EXPECT_TRUE(fs::exists(e.path() / "truth.json")) << e.path();
    }
  }
  EXPECT_GE(frames, 8);
  EXPECT_NE(r.out.find(out.string()), std::string::npos);
  fs::remove_all(out);
}

}  // namespace

namespace {

// `ensemble --members-from`: members trained with another seed would not be the ones the
// configuration rebuilds, so they are refused, in one line naming the file and the seed.
TEST(Cli, EnsembleMembersFromAnotherSeedAreRefused) {
  const fs::path config = fs::temp_directory_path() / "doorsim_cli_seed99.yaml";
  {
    std::ifstream in(fs::path(DOORSIM_SOURCE_DIR) / "ensemble" / "configs" / "default.yaml");
    std::ofstream o(config);
    std::string line;
    while (std::getline(in, line)) o << (line.rfind("seed:", 0) == 0 ? std::string("seed: 99") : line) << "\n";
  }
  const fs::path model = fs::path(DOORSIM_SOURCE_DIR) / "out" / "models" / "default.ensemble.yml.gz";
  const fs::path out = temp_dir("members_from");
  const Result r = run("ensemble --config " + config.string() + " --members-from " + model.string() + " --out " + (out / "e.yml.gz").string());
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_EQ(line_count(r.out), 1) << r.out;
  EXPECT_NE(r.out.find("default.ensemble.yml.gz"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("seed"), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(out / "e.yml.gz"));
  fs::remove_all(out);
  fs::remove(config);
}

// An ensemble file records the configuration it was built from (its settings, not its note):
// `ensemble --if-missing` keeps a file only when both the dataset and the configuration are the
// ones asked for, and the default ensemble built before its configuration changed is refused (here
// by `classify`, which does not rebuild) instead of being used as if it were the default.
TEST(Cli, EnsembleRecordsTheConfigurationItWasBuiltFrom) {
  const fs::path dir = temp_dir("ensemble_config");
  const fs::path home = dir / "data_dir";  // a DOORSIM_DATA_DIR of the default's two files
  fs::create_directories(home / "ensemble" / "configs");
  fs::create_directories(home / "out" / "models");
  std::ofstream(dir / "ds.yaml") << "seed: 3\nvariants_per_scene: 1\nviews_per_variant: {train: 4, val: 4, test: 2}\n"
                                    "splits: {train: [oak_panel, apartment], val: [hotel_room, utility], test: [dark_walnut]}\n";
  const std::string members = "members: [T0-COV-85-KNN-3, T1-COV-85-KNN-3, T2-COV-85-KNN-3]\nfolds: 2\nseed: 1\n";
  std::ofstream(dir / "a.yaml") << "note: first words\n" << members << "hidden_layers: 1\n";
  std::ofstream(dir / "a_note.yaml") << "note: other words, the same settings\n" << members << "hidden_layers: 1\n";
  std::ofstream(dir / "b.yaml") << members << "hidden_layers: 2\n";
  const Result d = run("dataset --config " + (dir / "ds.yaml").string() + " --out " + (dir / "data").string());
  ASSERT_EQ(d.status, 0) << d.out;
  const fs::path model = home / "out" / "models" / "default.ensemble.yml.gz";
  const auto ensemble = [&](const std::string& config, const std::string& flags) {
    return run("ensemble --config " + (dir / config).string() + " --data " + (dir / "data").string() + " --out " +
               model.string() + " " + flags);
  };
  const Result a = ensemble("a.yaml", "");
  ASSERT_EQ(a.status, 0) << a.out;
  const std::string built_a = doorsim::testing::file_bytes(model);

  for (const char* same : {"a.yaml", "a_note.yaml"}) {
    const Result kept = ensemble(same, "--if-missing");
    EXPECT_EQ(kept.status, 0) << kept.out;
    EXPECT_NE(kept.out.find("kept"), std::string::npos) << same << ": " << kept.out;
    EXPECT_EQ(doorsim::testing::file_bytes(model), built_a) << same;
  }
  const Result other = ensemble("b.yaml", "--if-missing");
  ASSERT_EQ(other.status, 0) << other.out;
  EXPECT_NE(other.out.find("another configuration"), std::string::npos) << other.out;
  EXPECT_NE(other.out.find("ensemble written"), std::string::npos) << other.out;
  EXPECT_NE(doorsim::testing::file_bytes(model), built_a);

  // The default built from b, its configuration now a: refused in one line naming the key.
  fs::copy_file(dir / "a.yaml", home / "ensemble" / "configs" / "default.yaml");
  std::string image;
  {
    std::ifstream manifest(dir / "data" / "manifest.csv");
    std::string line;
    std::getline(manifest, line);
    std::getline(manifest, line);
    image = (dir / "data" / line.substr(0, line.find(','))).string();
  }
  const std::string env = "DOORSIM_ENSEMBLE= DOORSIM_DATA_DIR=" + home.string() + " ";
  const Result stale = run("classify " + image, env);
  EXPECT_EQ(stale.status, 2) << stale.out;
  EXPECT_EQ(line_count(stale.out), 1) << stale.out;
  EXPECT_NE(stale.out.find("config_hash"), std::string::npos) << stale.out;
  EXPECT_NE(stale.out.find("default.yaml"), std::string::npos) << stale.out;
  // Its own configuration: the default again.
  fs::copy_file(dir / "b.yaml", home / "ensemble" / "configs" / "default.yaml", fs::copy_options::overwrite_existing);
  const Result current = run("classify " + image, env);
  EXPECT_EQ(current.status, 0) << current.out;
  // A bad configuration is bad input, whatever the file holds.
  std::ofstream(dir / "bad.yaml") << members << "hidden_layers: lots\n";
  const Result bad = ensemble("bad.yaml", "--if-missing");
  EXPECT_EQ(bad.status, 2) << bad.out;
  EXPECT_EQ(line_count(bad.out), 1) << bad.out;
  EXPECT_NE(bad.out.find("hidden_layers"), std::string::npos) << bad.out;
  fs::remove_all(dir);
}

TEST(Cli, DefaultEnsembleClassifiesCandidatesInDetect) {
  // The default ensemble is built by the ctest fixture `default_ensemble` (doorsim ensemble).
  const fs::path out = temp_dir("detect_model");
  const Result r = run("detect --scene oak_lever_matte --approach \"1.0 0.05 5\" --seed 2 --model default --out " + out.string());
  ASSERT_EQ(r.status, 0) << r.out;
  std::ifstream jf(out / "candidates.json");
  const nlohmann::json j = nlohmann::json::parse(jf);
  ASSERT_TRUE(j.contains("classification")) << j.dump(1);
  ASSERT_EQ(j["classification"].size(), j["candidates"].size());
  bool lever = false;
  for (const auto& c : j["classification"]) {
    EXPECT_EQ(c["outputs"].size(), 3u);
    const std::string label = c["label"];
    EXPECT_TRUE(label == "type0" || label == "type1" || label == "type2" || label == "unsure") << label;
    lever = lever || (c["handle"].get<bool>() && c["type"].get<int>() == 2);
  }
  EXPECT_TRUE(lever) << r.out;  // the matte lever, head on, a metre away
  // The map's door opening: where it is (ahead, across B's y), the lever stays a handle; put 2 m
  // to the left, the lever lies beyond it and becomes "unsure", with the reason.
  const auto lever_answers = [&](const std::string& opening) {
    const Result o = run("detect --scene oak_lever_matte --approach \"1.0 0.05 5\" --seed 2 --model default --door-opening \"" +
                         opening + "\" --out " + out.string());
    EXPECT_EQ(o.status, 0) << o.out;
    const nlohmann::json k = nlohmann::json::parse(std::ifstream(out / "candidates.json"));
    std::vector<nlohmann::json> levers;
    for (const auto& c : k["classification"])
      if (c["type"].get<int>() == 2) levers.push_back(c);
    return levers;
  };
  bool kept = false;
  for (const auto& c : lever_answers("1.0 0 0.9 90")) kept = kept || c["handle"].get<bool>();
  EXPECT_TRUE(kept);
  const auto beyond = lever_answers("1.0 2.0 0.9 90");
  ASSERT_FALSE(beyond.empty());
  for (const auto& c : beyond) {
    EXPECT_FALSE(c["handle"].get<bool>()) << c.dump();
    EXPECT_NE(c.value("veto", std::string()).find("beyond the map's door opening"), std::string::npos) << c.dump();
  }
  for (const char* bad : {"1.0 0 0 90", "1.0 0 0.9", "1.0 0 wide 90"}) {
    const Result b = run("detect --scene oak_lever_matte --model default --door-opening \"" + std::string(bad) +
                         "\" --out " + out.string());
    EXPECT_EQ(b.status, 2) << bad << ": " << b.out;
    EXPECT_NE(b.out.find("--door-opening"), std::string::npos) << b.out;
  }
  const Result no_model = run("detect --scene oak_lever_matte --door-opening \"1.0 0 0.9 90\" --out " + out.string());
  EXPECT_EQ(no_model.status, 2) << no_model.out;
  EXPECT_NE(no_model.out.find("only with --model"), std::string::npos) << no_model.out;
  const Result c = run("classify " + (out / "shadow_00.png").string());
  ASSERT_EQ(c.status, 0) << c.out;
  EXPECT_NE(c.out.find("shadow_00.png: "), std::string::npos) << c.out;
  EXPECT_NE(c.out.find("margin"), std::string::npos) << c.out;
  fs::remove_all(out);
}

}  // namespace

namespace {

TEST(Cli, RunShardsFromTheEnvironmentThenMerge) {
  const fs::path dir = temp_dir("run_shards");
  fs::create_directories(dir);
  std::ofstream(dir / "s.yaml") << "suite: s\nseed: 4\ndefaults: {approach: {poses: [[1.0, 0, 0], [1.2, 0.1, 15]]}}\n"
                                   "gates: {max_fp_rate: 1.0}\nscenarios:\n  - scenes: [oak_lever_matte, wall_coat_hooks]\n";
  const std::string suite = (dir / "s.yaml").string();
  const std::string history = (dir / "history.sqlite").string();
  const Result single = run("run " + suite + " --out " + (dir / "single").string() + " --history " + history);
  ASSERT_EQ(single.status, 0) << single.out;
  EXPECT_NE(single.out.find("suite s: PASS"), std::string::npos) << single.out;
  for (int i = 0; i < 2; ++i) {
    const Result r = run("run " + suite + " --out " + (dir / ("part" + std::to_string(i))).string() +
                         " --jobs 1", "GTEST_SHARD_INDEX=" + std::to_string(i) + " GTEST_TOTAL_SHARDS=2 ");
    ASSERT_EQ(r.status, 0) << r.out;
    EXPECT_NE(r.out.find("shard " + std::to_string(i) + " of 2"), std::string::npos) << r.out;
    EXPECT_TRUE(fs::exists(dir / ("part" + std::to_string(i)) / ("shard-" + std::to_string(i) + "-of-2.jsonl")));
  }
  const Result m = run("merge " + suite + " " + (dir / "part0").string() + " " + (dir / "part1").string() + " --out " +
                       (dir / "merged").string() + " --history " + history);
  ASSERT_EQ(m.status, 0) << m.out;
  for (const char* f : {"report.json", "junit.xml", "summary.md", "views.csv", "shard-0-of-1.jsonl", "report.html"}) {
    EXPECT_TRUE(doorsim::testing::file_bytes(dir / "single" / f) == doorsim::testing::file_bytes(dir / "merged" / f)) << f;
  }
  // The merged run compared with the single one: the same views, nothing changed.
  const Result same = run("compare " + (dir / "single").string() + " " + (dir / "merged").string() + " --out " +
                          (dir / "cmp").string());
  EXPECT_EQ(same.status, 0) << same.out;
  EXPECT_NE(same.out.find("compare s: PASS — 4 views paired, 0 worse, 0 better"), std::string::npos) << same.out;
  for (const char* f : {"compare.md", "compare.json", "report.html"}) EXPECT_TRUE(fs::exists(dir / "cmp" / f)) << f;
  // A shard of another doorsim version or another ensemble file is refused: exit 2, one line
  // naming the shard file, the key and the value.
  for (const auto& [key, value] : std::vector<std::pair<std::string, std::string>>{{"program", "0.0-other"},
                                                                                   {"model_hash", "00000000deadbeef"}}) {
    fs::remove_all(dir / "foreign");
    fs::copy(dir / "part1", dir / "foreign", fs::copy_options::recursive);
    const fs::path file = dir / "foreign" / "shard-1-of-2.jsonl";
    std::ifstream in(file);
    std::string header, rest, line;
    std::getline(in, header);
    while (std::getline(in, line)) rest += line + "\n";
    in.close();
    nlohmann::json h = nlohmann::json::parse(header);
    h[key] = value;
    std::ofstream(file) << h.dump() << "\n" << rest;
    const Result foreign = run("merge " + suite + " " + (dir / "part0").string() + " " + (dir / "foreign").string() +
                               " --out " + (dir / "merged_foreign").string());
    EXPECT_EQ(foreign.status, 2) << foreign.out;
    EXPECT_EQ(line_count(foreign.out), 1) << foreign.out;
    EXPECT_NE(foreign.out.find(key), std::string::npos) << foreign.out;
    EXPECT_NE(foreign.out.find(value), std::string::npos) << foreign.out;
  }
  // A shard folder alone is not a run: no report.json.
  const Result shard_only = run("compare " + (dir / "single").string() + " " + (dir / "part0").string());
  EXPECT_EQ(shard_only.status, 2) << shard_only.out;
  EXPECT_EQ(line_count(shard_only.out), 1) << shard_only.out;
  // Both runs in the history, one line each.
  const Result h = run("history " + history + " --suite s");
  EXPECT_EQ(h.status, 0) << h.out;
  EXPECT_EQ(line_count(h.out), 3) << h.out;
  std::ofstream(dir / "not.sqlite") << "not a database, just text long enough to be read as a header\n" << std::string(100, '-');
  const Result bad = run("history " + (dir / "not.sqlite").string());
  EXPECT_EQ(bad.status, 2) << bad.out;
  EXPECT_EQ(line_count(bad.out), 1) << bad.out;
  // A gate that cannot hold: exit status 1, the reason in junit.xml.
  std::ofstream(dir / "strict.yaml") << "suite: strict\nseed: 4\ngates: {max_fp_rate: 0.001}\nscenarios:\n  - scene: wall_plain\n";
  const Result strict = run("run " + (dir / "strict.yaml").string() + " --out " + (dir / "strict").string());
  EXPECT_EQ(strict.status, 1) << strict.out;
  EXPECT_NE(doorsim::testing::file_bytes(dir / "strict" / "junit.xml").find("<failure message=\"max_fp_rate"), std::string::npos);
  EXPECT_NE(strict.out.find("2995"), std::string::npos) << strict.out;  // views a 0.1% limit needs
  fs::remove_all(dir);
}

}  // namespace

TEST(Cli, ScenesGenerateWritesLoadableSpecsAndRefusesBadConfigs) {
  const fs::path out = temp_dir("generate");
  const Result r = run("scenes generate --seed 31 --count 4 --out " + out.string());
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("wrote 4 scenes"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("redraws:"), std::string::npos) << r.out;
  EXPECT_EQ(line_count(doorsim::testing::file_bytes(out / "index.csv")), 5);
  // Same config and seed: the same bytes; the files are scene specs the other commands take.
  const std::string first = doorsim::testing::file_bytes(out / "gen_0000032.yaml");
  ASSERT_EQ(run("scenes generate --seed 32 --count 1 --out " + out.string()).status, 0);
  EXPECT_EQ(doorsim::testing::file_bytes(out / "gen_0000032.yaml"), first);
  const Result e = run("scenes export " + (out / "gen_0000033.yaml").string() + " --out " + (out / "x.xml").string());
  EXPECT_EQ(e.status, 0) << e.out;
  // Bad input: one line naming the file, key and value, exit 2.
  std::ofstream(out / "bad.yaml") << "door: {width_m: [0.9, 0.8]}\n";
  const Result bad = run("scenes generate --config " + (out / "bad.yaml").string() + " --seed 1 --out " + out.string());
  EXPECT_EQ(bad.status, 2) << bad.out;
  EXPECT_EQ(line_count(bad.out), 1) << bad.out;
  EXPECT_NE(bad.out.find("door.width_m"), std::string::npos) << bad.out;
  std::ofstream(out / "unfit.yaml") << "wall: {p_no_door: 0}\nhandle: {p_none: 0, kinds: {pull_bar: 1}, pull_backset_m: [0.04, 0.04]}\n";
  const Result unfit = run("scenes generate --config " + (out / "unfit.yaml").string() + " --seed 1 --out " + out.string());
  EXPECT_EQ(unfit.status, 2) << unfit.out;
  EXPECT_NE(unfit.out.find("cannot fit"), std::string::npos) << unfit.out;
}

namespace {

// REEM's joints of a rendered frame (truth.json, rad) as `detect --joints` takes them (deg).
std::string joints_deg(const nlohmann::json& truth) {
  const auto& j = truth["joints_rad"];
  std::string s;
  for (const char* k : {"torso_1_joint", "torso_2_joint", "head_1_joint", "head_2_joint"}) {
    s += (s.empty() ? "" : " ") + std::to_string(j[k].get<double>() * 180.0 / M_PI);
  }
  return s;
}

nlohmann::json read_json(const fs::path& f) {
  std::ifstream in(f);
  return nlohmann::json::parse(in);
}

}  // namespace

TEST(Cli, DetectOnADepthPngOfARenderedFrame) {
  const fs::path frame = temp_dir("depth_frame");
  const fs::path out = temp_dir("depth_detect");
  ASSERT_EQ(run("render --scene oak_lever_matte --approach \"1.0 0 0\" --out " + frame.string()).status, 0);
  const nlohmann::json truth = read_json(frame / "truth.json");
  const nlohmann::json cam = truth["camera"];
  // The frame's camera as a ROS camera_info YAML.
  const fs::path info = frame / "camera_info.yaml";
  std::ofstream(info) << "image_width: " << cam["width"] << "\nimage_height: " << cam["height"]
                      << "\ncamera_matrix:\n  rows: 3\n  cols: 3\n  data: [" << cam["fx"] << ", 0, " << cam["cx"]
                      << ", 0, " << cam["fy"] << ", " << cam["cy"] << ", 0, 0, 1]\n";
  const std::string depth = (frame / "depth.png").string();
  const Result r = run("detect --depth " + depth + " --rgb " + (frame / "rgb.png").string() + " --intrinsics " +
                       info.string() + " --joints \"" + joints_deg(truth) + "\" --out " + out.string());
  ASSERT_EQ(r.status, 0) << r.out;
  const nlohmann::json j = read_json(out / "candidates.json");
  ASSERT_FALSE(j["candidates"].empty()) << r.out;
  // A candidate at the lever's grasp point (in B through the frame's camera pose).
  const auto& q = truth["X_BC"]["quaternion_xyzw"];
  const auto& t = truth["X_BC"]["translation"];
  const auto& c_G = truth["handles"][0]["p_CG"];
  const Eigen::Vector3d p_BG = Eigen::Quaterniond(q[3], q[0], q[1], q[2]) * Eigen::Vector3d(c_G[0], c_G[1], c_G[2]) +
                               Eigen::Vector3d(t[0], t[1], t[2]);
  double best = 1e9;
  for (const auto& c : j["candidates"]) {
    best = std::min(best, (Eigen::Vector3d(c["p_BG"][0], c["p_BG"][1], c["p_BG"][2]) - p_BG).norm());
  }
  EXPECT_LT(best, 0.05) << r.out;
  EXPECT_TRUE(fs::exists(out / "overlay.png"));
  // Four numbers work too.
  const std::string k4 = "\"" + cam["fx"].dump() + " " + cam["fy"].dump() + " " + cam["cx"].dump() + " " + cam["cy"].dump() + "\"";
  EXPECT_EQ(run("detect --depth " + depth + " --intrinsics " + k4 + " --joints \"" + joints_deg(truth) + "\" --out " +
                (out / "k4").string()).status, 0);
  // Bad input: one line, exit 2, naming what is wrong.
  const fs::path rgb_as_depth = frame / "rgb.png";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"detect --depth " + rgb_as_depth.string() + " --intrinsics " + k4 + " --auto-level --out " + out.string(), "rgb.png"},
      {"detect --depth " + depth + " --intrinsics \"570 570 900 240\" --auto-level --out " + out.string(), "cx = 900"},
      {"detect --depth " + depth + " --intrinsics \"0 570 320 240\" --auto-level --out " + out.string(), "fx"},
      {"detect --depth " + depth + " --intrinsics " + k4 + " --depth-scale 0 --auto-level --out " + out.string(), "--depth-scale"},
      {"detect --depth " + depth + " --auto-level --out " + out.string(), "--intrinsics"},
      {"detect --depth " + depth + " --intrinsics " + k4 + " --out " + out.string(), "--auto-level"},
  };
  for (const auto& [args, needle] : cases) {
    const Result bad = run(args);
    EXPECT_EQ(bad.status, 2) << args << "\n" << bad.out;
    EXPECT_EQ(line_count(bad.out), 1) << args << "\n" << bad.out;
    EXPECT_NE(bad.out.find(needle), std::string::npos) << args << "\n" << bad.out;
  }
  fs::remove_all(frame);
  fs::remove_all(out);
}

TEST(Cli, DetectOnAFolderOfFramesWritesOneFolderEachAndASummary) {
  const fs::path frames = temp_dir("frames_in");
  const fs::path out = temp_dir("frames_out");
  // Two frames from one camera pose (the same head joints), two approaches.
  ASSERT_EQ(run("render --scene oak_lever_matte --approach \"1.0 0 0\" --head \"-15 10\" --out " + (frames / "a_near").string()).status, 0);
  ASSERT_EQ(run("render --scene oak_lever_matte --approach \"1.3 0 0\" --head \"-15 10\" --out " + (frames / "b_far").string()).status, 0);
  const nlohmann::json cam = read_json(frames / "a_near" / "truth.json")["camera"];
  const std::string k4 = "\"" + cam["fx"].dump() + " " + cam["fy"].dump() + " " + cam["cx"].dump() + " " + cam["cy"].dump() + "\"";
  const Result r = run("detect --frames " + frames.string() + " --intrinsics " + k4 + " --joints \"0 0 -15 10\" --out " + out.string());
  ASSERT_EQ(r.status, 0) << r.out;
  for (const char* f : {"a_near", "b_far"}) EXPECT_TRUE(fs::exists(out / f / "candidates.json")) << f;
  std::ifstream in(out / "summary.csv");
  std::string header, l1, l2, extra;
  std::getline(in, header);
  std::getline(in, l1);
  std::getline(in, l2);
  EXPECT_FALSE(static_cast<bool>(std::getline(in, extra)));
  EXPECT_EQ(header, "frame,candidates,accepted,out_of_envelope,notes");
  EXPECT_EQ(l1.rfind("a_near,", 0), 0u) << l1;
  EXPECT_EQ(l2.rfind("b_far,", 0), 0u) << l2;
  EXPECT_GT(std::stoi(l1.substr(7)), 0) << l1;
  // A frame that cannot be read is a row with its error, and the run exits 2.
  std::ofstream(frames / "c_broken.png") << "not a png";
  const Result bad = run("detect --frames " + frames.string() + " --intrinsics " + k4 + " --joints \"0 0 -15 10\" --out " + out.string());
  EXPECT_EQ(bad.status, 2) << bad.out;
  std::ifstream in2(out / "summary.csv");
  const std::string all((std::istreambuf_iterator<char>(in2)), std::istreambuf_iterator<char>());
  EXPECT_NE(all.find("c_broken,,,,error: "), std::string::npos) << all;
  fs::remove_all(frames);
  fs::remove_all(out);
}

namespace {

// The tiny labelled example: rendered frames in the layout a recording has (FRAME/depth.png,
// FRAME/camera_info.yaml), one lever door at 1.0 m and one plain wall, from the same head joints.
struct LabelledExample {
  fs::path frames;
  std::string joints;       // --joints value
  double u = 0, v = 0;      // the lever's grasp point in the image (truth.json)
};

LabelledExample make_labelled_example(const fs::path& root) {
  LabelledExample ex;
  ex.frames = root / "frames";
  const fs::path probe = root / "probe";
  EXPECT_EQ(run("render --scene oak_lever_matte --approach \"1.0 0 0\" --no-rgb --out " + probe.string()).status, 0);
  const nlohmann::json truth = read_json(probe / "truth.json");
  const double pan = truth["joints_rad"]["head_1_joint"].get<double>() * 180 / M_PI;
  const double tilt = truth["joints_rad"]["head_2_joint"].get<double>() * 180 / M_PI;
  const std::string head = fmt::format("\"{:.4f} {:.4f}\"", pan, tilt);
  ex.joints = fmt::format("\"0 0 {:.4f} {:.4f}\"", pan, tilt);
  for (const auto& [name, scene] : std::vector<std::pair<std::string, std::string>>{{"a_lever", "oak_lever_matte"}, {"b_wall", "wall_plain"}}) {
    const fs::path dir = root / "render" / name;
    EXPECT_EQ(run("render --scene " + scene + " --approach \"1.0 0 0\" --head " + head + " --no-rgb --out " + dir.string()).status, 0);
    fs::create_directories(ex.frames / name);
    fs::copy_file(dir / "depth.png", ex.frames / name / "depth.png");
    const nlohmann::json cam = read_json(dir / "truth.json")["camera"];
    std::ofstream(ex.frames / name / "camera_info.yaml")
        << "image_width: " << cam["width"] << "\nimage_height: " << cam["height"] << "\ncamera_matrix: {rows: 3, cols: 3, data: ["
        << cam["fx"] << ", 0, " << cam["cx"] << ", 0, " << cam["fy"] << ", " << cam["cy"] << ", 0, 0, 1]}\n";
    if (name == "a_lever") {
      const auto px = read_json(dir / "truth.json")["handles"][0]["pixel"];
      ex.u = px[0].get<double>();
      ex.v = px[1].get<double>();
    }
  }
  return ex;
}

}  // namespace

TEST(Cli, EvaluateScoresRecordedFramesAgainstHandLabels) {
  const fs::path root = temp_dir("evaluate");
  const LabelledExample ex = make_labelled_example(root);
  const fs::path labels = root / "labels.csv";
  std::ofstream(labels) << "frame,u_px,v_px,type\n# the lever door\n" << fmt::format("a_lever,{:.1f},{:.1f},2\n", ex.u, ex.v)
                        << "b_wall,,,none\n";
  const fs::path out = root / "out";
  const Result r = run("evaluate --frames " + ex.frames.string() + " --labels " + labels.string() + " --joints " + ex.joints +
                       " --model default --out " + out.string());
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("precision"), std::string::npos) << r.out;
  const nlohmann::json j = read_json(out / "evaluate.json");
  EXPECT_EQ(j["format"], "doorsim.evaluate/1");
  EXPECT_EQ(j["frames"], 2);
  EXPECT_EQ(j["no_handle_frames"], 1);
  EXPECT_EQ(j["labelled_handles"], 1);
  // The matte lever head-on at 1.0 m is the easiest handle there is: found, no false positive.
  EXPECT_EQ(j["found"], 1) << j.dump(2);
  EXPECT_EQ(j["false_positives"], 0) << j.dump(2);
  EXPECT_EQ(j["recall"]["k"], 1);
  EXPECT_EQ(j["recall"]["n"], 1);
  EXPECT_LT(j["recall"]["ci95"][0].get<double>(), 0.1);  // one handle bounds recall only by 0.025
  EXPECT_EQ(j["precision"]["n"], j["accepted"]);
  for (const char* f : {"summary.md", "frames.csv", "frames/a_lever/candidates.json", "frames/a_lever/labels_overlay.png",
                        "frames/b_wall/candidates.json"}) {
    EXPECT_TRUE(fs::exists(out / f)) << f;
  }
  // The same frames with the label 150 px off the lever: the lever's answer is now a false
  // positive and the label a miss, each with its triage folder.
  std::ofstream(labels) << "frame,u_px,v_px,type\n" << fmt::format("a_lever,{:.1f},{:.1f},2\n", ex.u + 150, ex.v)
                        << "b_wall,,,none\n";
  const fs::path out2 = root / "out2";
  const Result r2 = run("evaluate --frames " + ex.frames.string() + " --labels " + labels.string() + " --joints " + ex.joints +
                        " --model default --out " + out2.string());
  ASSERT_EQ(r2.status, 0) << r2.out;
  const nlohmann::json j2 = read_json(out2 / "evaluate.json");
  EXPECT_EQ(j2["found"], 0);
  EXPECT_GE(j2["false_positives"].get<int>(), 1);
  EXPECT_EQ(j2["misses_by_cause"]["not detected"], 1) << j2.dump(2);
  for (const char* f : {"triage/a_lever_fp0/overlay.png", "triage/a_lever_fp0/shadow.png", "triage/a_lever_fp0/reproduce.txt",
                        "triage/a_lever_miss0/label.json", "triage/a_lever_miss0/overlay.png"}) {
    EXPECT_TRUE(fs::exists(out2 / f)) << f;
  }
  // Bad labels: one line naming the file, the line and the value; exit 2.
  const std::vector<std::pair<std::string, std::string>> bad = {
      {"frame,u_px,v_px,type\na_lever,12x,40,2\nb_wall,,,none\n", "labels.csv:2: u_px = '12x'"},
      {"frame,u_px,v_px,type\na_lever,120,40,3\nb_wall,,,none\n", "labels.csv:2: type = '3'"},
      {"frame,u_px,v_px,type\na_lever,120,40\nb_wall,,,none\n", "labels.csv:2: row"},
      {"frame,u,v,type\na_lever,120,40,2\n", "labels.csv:1: header"},
      {"frame,u_px,v_px,type\na_lever,120,40,2\nb_wall,,,none\nc_missing,,,none\n", "frame = 'c_missing'"},
      {"frame,u_px,v_px,type\na_lever,120,40,2\n", "frame = 'b_wall'"},
      {"frame,u_px,v_px,type\nb_wall,,,none\nb_wall,10,10,1\na_lever,,,none\n", "labels.csv:3: frame = 'b_wall'"},
  };
  for (const auto& [text, expect] : bad) {
    std::ofstream(labels) << text;
    const Result b = run("evaluate --frames " + ex.frames.string() + " --labels " + labels.string() + " --joints " + ex.joints +
                         " --model default --out " + (root / "bad").string());
    EXPECT_EQ(b.status, 2) << text << b.out;
    EXPECT_NE(b.out.find(expect), std::string::npos) << expect << "\n" << b.out;
    EXPECT_EQ(line_count(b.out), 1) << b.out;
  }
  fs::remove_all(root);
}

TEST(Cli, DetectReportsFarCandidatesOutOfEnvelope) {
  // 3.0 m from the door, beyond max_range_m (2.5 m): whatever the detector finds there is reported
  // "out of envelope" and never accepted.
  const fs::path out = temp_dir("far");
  const Result r = run("detect --scene oak_lever_matte --approach \"3.0 0 0\" --look-at-door --model default --out " + out.string());
  ASSERT_EQ(r.status, 0) << r.out;
  const nlohmann::json j = read_json(out / "candidates.json");
  ASSERT_FALSE(j["candidates"].empty());  // the door, its casing and the wall give candidates from there
  for (const auto& c : j["candidates"]) {
    ASSERT_TRUE(c["out_of_envelope"].is_string()) << c.dump();
    EXPECT_NE(c["out_of_envelope"].get<std::string>().find("max_range_m"), std::string::npos);
  }
  for (const auto& c : j["classification"]) {
    EXPECT_EQ(c["label"], "out_of_envelope");
    EXPECT_FALSE(c["handle"].get<bool>());
  }
  EXPECT_NE(r.out.find("OUT OF ENVELOPE"), std::string::npos) << r.out;
  // A parameter file can move the envelope: with max_range_m 5 m the same candidates are inside.
  const fs::path params = out / "far_params.yaml";
  std::ofstream(params) << "max_range_m: 5.0\nenvelope_min_height_m: 0.5\nenvelope_max_height_m: 1.5\n";
  const Result r2 = run("detect --scene oak_lever_matte --approach \"3.0 0 0\" --look-at-door --params " + params.string() +
                        " --out " + (out / "wide").string());
  ASSERT_EQ(r2.status, 0) << r2.out;
  for (const auto& c : read_json(out / "wide" / "candidates.json")["candidates"]) EXPECT_TRUE(c["out_of_envelope"].is_null());
  fs::remove_all(out);
}

TEST(Cli, SensorCheckAndCompareWorkWithTheRealSenseProfile) {
  const Result r = run("sensor-check --sensor realsense_d435");
  EXPECT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("stereo: left-edge invalid band"), std::string::npos) << r.out;
  // sensor-compare on a depth PNG (as a D435 recording is saved): a wall rendered through the
  // profile, compared with the same profile, gives the same noise in both columns.
  const fs::path dir = temp_dir("d435_wall");
  ASSERT_EQ(run("render --scene wall_plain --approach \"2.0 0 0\" --head \"0 -15\" --sensor realsense_d435 --no-rgb --out " +
                dir.string()).status, 0);
  const nlohmann::json cam = read_json(dir / "truth.json")["camera"];
  const std::string k4 = "\"" + cam["fx"].dump() + " " + cam["fy"].dump() + " " + cam["cx"].dump() + " " + cam["cy"].dump() + "\"";
  const Result c = run("sensor-compare --real " + (dir / "depth.png").string() + " --intrinsics " + k4 +
                       " --box \"260 140 380 240\" --sensor realsense_d435 --seed 4");
  ASSERT_EQ(c.status, 0) << c.out;
  const auto at = c.out.find("| residual sigma in depth (mm)");
  ASSERT_NE(at, std::string::npos) << c.out;
  std::istringstream line(c.out.substr(at, c.out.find('\n', at) - at));
  std::string skip, real, sim;
  std::getline(line, skip, '|');
  std::getline(line, skip, '|');
  std::getline(line, real, '|');
  std::getline(line, sim, '|');
  // The D435's σz at the wall's ~2.2 m is about 20 mm (the PNG's 1 mm steps add little).
  EXPECT_GT(std::stod(real), 10.0) << c.out;
  EXPECT_NEAR(std::stod(real), std::stod(sim), 0.35 * std::stod(sim)) << c.out;
  const Result no_k = run("sensor-compare --real " + (dir / "depth.png").string() + " --box \"260 140 380 240\"");
  EXPECT_EQ(no_k.status, 2) << no_k.out;
  fs::remove_all(dir);
}
