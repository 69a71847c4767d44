// Dataset generation end to end on a small config: layout, labels from truth, determinism
// whatever the thread count, resuming, and bad configs.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <cstdio>
#include <map>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <sstream>

#include "doorsim/core/input_error.h"
#include "doorsim/ensemble/training_run.h"
#include "doorsim/scenarios/dataset.h"
#include "doorsim/scenarios/dataset_label.h"
#include "doorsim/perception/candidate.h"
#include "doorsim/perception/detector_params.h"
#include "doorsim/perception/handle_geometry.h"

namespace doorsim::scenarios {
namespace {

namespace fs = std::filesystem;

std::string read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// A manifest row's cells. A solid candidate's glint_px, the last column, is empty, which getline
// gives no cell for: it is added back.
std::vector<std::string> manifest_cells(const std::string& line) {
  std::vector<std::string> cell;
  std::stringstream ss(line);
  for (std::string x; std::getline(ss, x, ',');) cell.push_back(x);
  if (!line.empty() && line.back() == ',') cell.emplace_back();
  return cell;
}

fs::path write_config(const std::string& name, const std::string& text) {
  const fs::path p = fs::temp_directory_path() / name;
  std::ofstream(p) << text;
  return p;
}

// A dataset generated afresh from `text` into the temporary folder `name` (its config NAME.yaml
// beside it); `config` gets the config it was made from.
fs::path generated_afresh(const std::string& name, const std::string& text, DatasetConfig* config = nullptr) {
  const fs::path dir = fs::temp_directory_path() / name;
  fs::remove_all(dir);
  const DatasetConfig c = load_dataset_config(write_config(name + ".yaml", text));
  generate_dataset(c, dir, 2);
  if (config) *config = c;
  return dir;
}

// Three catalogue scenes, one family in each split: `val_scene` is of the hotel_room family.
std::string small_config(const std::string& val_scene) {
  return R"(seed: 7
variants_per_scene: 2
views_per_variant: {train: 2, val: 2, test: 1}
splits:
  train: [oak_panel]
  val: [hotel_room]
  test: [narrow_pine]
scenes: [oak_lever_matte, )" +
         val_scene + ", pine_knob_matte]\n";
}
const std::string kSmall = small_config("hotel_knob_brushed");

TEST(Dataset, LayoutLabelsDeterminismAndResume) {
  const DatasetConfig c = load_dataset_config(write_config("doorsim_ds_small.yaml", kSmall));
  const fs::path a = fs::temp_directory_path() / "doorsim_ds_a", b = fs::temp_directory_path() / "doorsim_ds_b";
  fs::remove_all(a);
  fs::remove_all(b);
  const DatasetSummary sa = generate_dataset(c, a, 1);
  EXPECT_EQ(sa.views, 2 * 2 + 2 * 2 + 2 * 1);
  ASSERT_GT(sa.images, 0);
  // Every manifest row names an image that exists, in its split/label folder; labels follow truth.
  std::ifstream manifest(a / "manifest.csv");
  std::string line;
  std::getline(manifest, line);
  EXPECT_EQ(line.substr(0, 12), "image,split,");
  EXPECT_EQ(line.substr(line.rfind(',') + 1), "glint_px");
  int rows = 0, handles = 0;
  while (std::getline(manifest, line)) {
    ++rows;
    const std::vector<std::string> cell = manifest_cells(line);
    ASSERT_EQ(cell.size(), 24u) << line;
    // A hole's returns in front of the door (a chrome knob's glint): a count; blank for a solid.
    if (cell[8] == "specular") {
      ASSERT_FALSE(cell[23].empty()) << line;
      EXPECT_GE(std::stoi(cell[23]), 0) << line;
    } else {
      EXPECT_EQ(cell[23], "") << line;
    }
    EXPECT_EQ(cell[20], "") << line;
    // The candidate's door plane (what one handle per door groups by): 0, 1 or 2 (max_planes 3).
    EXPECT_TRUE(cell[22] == "0" || cell[22] == "1" || cell[22] == "2") << line;
    // The door-edge distance: empty (none within side_max_edge_distance_m) or 0 … 0.40 m.
    if (!cell[19].empty()) {
      EXPECT_GE(std::stod(cell[19]), 0.0) << line;
      EXPECT_LE(std::stod(cell[19]), 0.4 + 1e-9) << line;
    }
    // Off-grasp candidates (on a handle, grasp point over 5 cm off): only in the test split, as Type 0.
    ASSERT_TRUE(cell[17] == "0" || cell[17] == "1") << line;
    if (cell[17] == "1") {
      EXPECT_EQ(cell[1], "test") << line;
      EXPECT_EQ(cell[2], "type0") << line;
    }
    // The candidate's measured extents (what the geometry check decides on): a size, not a blank.
    const double width_m = std::stod(cell[14]), height_m = std::stod(cell[15]), depth_m = std::stod(cell[16]);
    EXPECT_GT(width_m, 0.0) << line;
    EXPECT_GT(height_m, 0.0) << line;
    EXPECT_GE(depth_m, 0.0) << line;
    if (cell[8] == "specular") EXPECT_EQ(depth_m, 0.0) << line;
    EXPECT_TRUE(fs::exists(a / cell[0])) << cell[0];
    EXPECT_EQ(fs::path(cell[0]).parent_path(), fs::path(cell[1]) / cell[2]);
    const double nearest = std::stod(cell[13]);
    if (cell[2] != "type0") {
      ++handles;
      EXPECT_LT(nearest, 0.05) << line;
      // A handle's label outside test: its pixels show a handle (not the bare door beside it).
      if (cell[1] != "test") EXPECT_TRUE(hit_is_handle(cell[18])) << line;
    } else {
      EXPECT_TRUE(nearest < 0 || nearest >= 0.05) << line;
    }
    // Families never cross splits.
    const std::map<std::string, std::string> split_of = {{"oak_panel", "train"}, {"hotel_room", "val"}, {"narrow_pine", "test"}};
    EXPECT_EQ(cell[1], split_of.at(cell[4])) << line;
  }
  EXPECT_EQ(rows, sa.images);
  EXPECT_GT(handles, 4);  // most views find their handle
  // Two threads: the same bytes.
  const DatasetSummary sb = generate_dataset(c, b, 2);
  EXPECT_EQ(sb.images, sa.images);
  EXPECT_EQ(read(a / "manifest.csv"), read(b / "manifest.csv"));
  std::ifstream m2(a / "manifest.csv");
  std::getline(m2, line);
  std::getline(m2, line);
  const std::string first_image = line.substr(0, line.find(','));
  EXPECT_EQ(read(a / first_image), read(b / first_image));
  // Interrupted run: lose some views' records and images, run again — nothing duplicated or lost.
  int removed = 0;
  for (const auto& e : fs::directory_iterator(b / ".views")) {
    if (removed++ % 2 == 0) fs::remove(e.path());
  }
  fs::remove(b / "manifest.csv");
  const DatasetSummary sc = generate_dataset(c, b, 2);
  EXPECT_GT(sc.views_resumed, 0);
  EXPECT_LT(sc.views_resumed, sc.views);
  EXPECT_EQ(read(a / "manifest.csv"), read(b / "manifest.csv"));
  int files = 0;
  for (const auto& e : fs::recursive_directory_iterator(b)) files += e.path().extension() == ".png" ? 1 : 0;
  EXPECT_EQ(files, sa.images);
  fs::remove_all(a);
  fs::remove_all(b);
}

// type0_plausible_first: the per-view cap keeps the Type 0 candidates of a handle's size (those
// a run classifies) before the rest. Same number of images, more of them the ones that matter.
TEST(Dataset, TheType0CapKeepsCandidatesOfAHandlesSizeFirst) {
  const std::string base = R"(seed: 5
head: door_prior
max_type0_per_view: 1
generated:
  config: default
  train: [100000, 100011]
  views: {train: 2}
)";
  const auto plausible_type0 = [](const fs::path& dir, int* type0) {
    std::ifstream manifest(dir / "manifest.csv");
    std::string line;
    std::getline(manifest, line);
    int plausible = 0;
    *type0 = 0;
    perception::DetectorParams params;
    while (std::getline(manifest, line)) {
      const std::vector<std::string> cell = manifest_cells(line);
      // Aimed from the map: a row of a door's scene records how far it lies beyond the map's
      // opening, and no handle lies beyond the check's tolerance.
      EXPECT_EQ(cell.size(), 24u) << line;
      if (cell.size() == 24u && cell[2] != "type0") {
        EXPECT_FALSE(cell[20].empty()) << line;
        if (!cell[20].empty()) EXPECT_LT(std::stod(cell[20]), perception::DetectorParams{}.door_opening_tolerance_m) << line;
      }
      if (cell[2] != "type0") continue;
      ++*type0;
      perception::Candidate c;
      c.kind = cell[8] == "specular" ? perception::CandidateKind::kSpecular : perception::CandidateKind::kSolid;
      c.extent_m = {std::stod(cell[14]), std::stod(cell[15]), std::stod(cell[16])};
      plausible += perception::implausible_handle_geometry(c, 1, params).empty() ||
                   perception::implausible_handle_geometry(c, 2, params).empty();
    }
    return plausible;
  };
  DatasetConfig first;
  const fs::path a = generated_afresh("doorsim_ds_random", base),
                 b = generated_afresh("doorsim_ds_plausible", base + "type0_plausible_first: true\n", &first);
  EXPECT_TRUE(first.type0_plausible_first);
  int type0_random = 0, type0_first = 0;
  const int plausible_random = plausible_type0(a, &type0_random), plausible_first = plausible_type0(b, &type0_first);
  std::printf("Type 0 of a handle's size: %d of %d (random) against %d of %d (first)\n", plausible_random, type0_random,
              plausible_first, type0_first);
  EXPECT_EQ(type0_first, type0_random);  // the cap is the same: one a view
  EXPECT_GT(plausible_first, plausible_random);
  fs::remove_all(a);
  fs::remove_all(b);
}

// `detector: FILE`: the candidates come from the detector with those parameters (here without the
// specular stage: no hole candidates at all), and editing the file redoes every view.
TEST(Dataset, TheDetectorFileDecidesTheCandidates) {
  const std::string base = small_config("hotel_lever_chrome");
  const auto specular_rows = [](const fs::path& dir) {
    std::ifstream manifest(dir / "manifest.csv");
    std::string line;
    std::getline(manifest, line);
    int rows = 0, specular = 0;
    while (std::getline(manifest, line)) {
      ++rows;
      specular += line.find(",specular,") != std::string::npos;
    }
    EXPECT_GT(rows, 0);
    return specular;
  };
  const fs::path a = fs::temp_directory_path() / "doorsim_ds_det_default", b = fs::temp_directory_path() / "doorsim_ds_det_params";
  fs::remove_all(a);
  fs::remove_all(b);
  generate_dataset(load_dataset_config(write_config("doorsim_ds_det_default.yaml", base)), a, 2);
  const fs::path params = write_config("doorsim_ds_det_params.params.yaml", "detect_specular: false\n");
  const fs::path config = write_config("doorsim_ds_det_params.yaml", base + "detector: " + params.filename().string() + "\n");
  const DatasetConfig c = load_dataset_config(config);
  EXPECT_EQ(fs::path(c.detector_file), params);
  const DatasetSummary first = generate_dataset(c, b, 2);
  EXPECT_GT(specular_rows(a), 0);  // the chrome lever's hole, with the defaults
  EXPECT_EQ(specular_rows(b), 0);
  // The dataset keeps its detector's parameters, for the ensemble's geometry checks and margins.
  EXPECT_FALSE(fs::exists(a / kDatasetDetectorFile));
  EXPECT_TRUE(dataset_detector_params(a).detect_specular);
  EXPECT_EQ(read(b / kDatasetDetectorFile), "detect_specular: false\n");
  EXPECT_FALSE(dataset_detector_params(b).detect_specular);
  EXPECT_EQ(generate_dataset(c, b, 2).views_resumed, first.views);
  std::ofstream(params) << "detect_specular: true\n";
  const DatasetSummary edited = generate_dataset(load_dataset_config(config), b, 2);
  EXPECT_EQ(edited.views_redone, first.views);
  EXPECT_EQ(read(a / "manifest.csv"), read(b / "manifest.csv"));  // the defaults' candidates again
  EXPECT_TRUE(dataset_detector_params(b).detect_specular);
  // Generated again without a detector file: the defaults, and no stale copy left behind.
  generate_dataset(load_dataset_config(write_config("doorsim_ds_det_default.yaml", base)), b, 2);
  EXPECT_FALSE(fs::exists(b / kDatasetDetectorFile));
  // A dataset folder holding a bad detector file is an input error naming it, not the defaults.
  std::ofstream(b / kDatasetDetectorFile) << "hole_split_width_m: -1\n";
  try {
    dataset_detector_params(b);
    ADD_FAILURE() << "a bad detector.yaml was read";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("detector.yaml"), std::string::npos) << e.what();
  }
  fs::remove_all(a);
  fs::remove_all(b);
}

// `generated.train_config`: the train split's designs come from that generator config, val's and
// test's from `config` as before; editing the train config redoes the train views alone.
TEST(Dataset, TheTrainConfigDrawsTheTrainSplitAlone) {
  const std::string base = R"(seed: 5
head: door_prior
generated:
  config: default
  train: [100000, 100003]
  val: [200000, 200002]
  views: {train: 1, val: 1}
)";
  const fs::path hard = write_config("doorsim_ds_hard.generator.yaml", "look_alikes: {count: [4, 4], p_near_handle: 1, kinds: {towel_bar: 1}}\n");
  std::string with_hard = base;
  with_hard.insert(with_hard.find("  train:"), "  train_config: " + hard.string() + "\n");
  const auto rows_of = [](const fs::path& dir, const std::string& split) {
    std::ifstream manifest(dir / "manifest.csv");
    std::string line, out;
    while (std::getline(manifest, line))
      if (line.find("," + split + ",") != std::string::npos) out += line + "\n";
    return out;
  };
  const fs::path a = fs::temp_directory_path() / "doorsim_ds_plain", b = fs::temp_directory_path() / "doorsim_ds_hard";
  fs::remove_all(a);
  fs::remove_all(b);
  generate_dataset(load_dataset_config(write_config("doorsim_ds_plain.yaml", base)), a, 2);
  const fs::path config = write_config("doorsim_ds_hard.yaml", with_hard);
  const DatasetConfig c = load_dataset_config(config);
  EXPECT_EQ(c.train_generator, hard.string());
  const DatasetSummary first = generate_dataset(c, b, 2);
  EXPECT_FALSE(rows_of(a, "val").empty());
  EXPECT_EQ(rows_of(a, "val"), rows_of(b, "val"));    // val: the default's designs, image for image
  EXPECT_NE(rows_of(a, "train"), rows_of(b, "train"));  // train: four towel bars by each handle
  write_config("doorsim_ds_hard.generator.yaml", "look_alikes: {count: [3, 3], p_near_handle: 1, kinds: {towel_bar: 1}}\n");
  const DatasetSummary edited = generate_dataset(load_dataset_config(config), b, 2);
  EXPECT_EQ(edited.views_redone, 4);  // the four train views
  EXPECT_EQ(edited.views_resumed, first.views - 4);
  // `generated.val_config` the same for val (a new config file: every view is redone); train's
  // designs and images stay as they were.
  std::string with_hard_val = with_hard;
  with_hard_val.insert(with_hard_val.find("  train:"), "  val_config: " + hard.string() + "\n");
  const DatasetConfig cv = load_dataset_config(write_config("doorsim_ds_hard.yaml", with_hard_val));
  EXPECT_EQ(cv.val_generator, hard.string());
  const std::string train_before = rows_of(b, "train");
  const DatasetSummary val_hard = generate_dataset(cv, b, 2);
  EXPECT_EQ(val_hard.views, first.views);
  EXPECT_EQ(rows_of(b, "train"), train_before);
  EXPECT_NE(rows_of(a, "val"), rows_of(b, "val"));  // val: three towel bars by each handle
  fs::remove_all(a);
  fs::remove_all(b);
}

// `height_images: true`: every candidate's height image beside its shadow image under height/, of
// its size, with the handle above its door; the shadow images and the manifest are those of the
// same config without it, and the ensemble reads both as one two-channel image.
TEST(Dataset, HeightImagesAreWrittenBesideTheShadowImages) {
  DatasetConfig c;
  const fs::path a = generated_afresh("doorsim_ds_shadow_only", kSmall),
                 b = generated_afresh("doorsim_ds_height", kSmall + "height_images: true\n", &c);
  EXPECT_TRUE(c.height_images);
  EXPECT_EQ(read(a / "manifest.csv"), read(b / "manifest.csv"));
  EXPECT_FALSE(fs::exists(a / "height"));
  int raised = 0, handles = 0;
  for (const char* split : {"train", "val", "test"}) {
    const ensemble::LabelledImages li = ensemble::read_split(b, split);
    ASSERT_FALSE(li.files.empty()) << split;
    const std::vector<cv::Mat> both = ensemble::read_images_with_height(b, li.files);
    for (std::size_t i = 0; i < li.files.size(); ++i) {
      EXPECT_EQ(read(a / li.files[i]), read(b / li.files[i])) << li.files[i];  // the shadow image as before
      const cv::Mat height = cv::imread((b / ensemble::height_image_path(li.files[i])).string(), cv::IMREAD_UNCHANGED);
      ASSERT_EQ(height.type(), CV_8UC1) << li.files[i];
      const cv::Mat shadow = cv::imread((b / li.files[i]).string(), cv::IMREAD_GRAYSCALE);
      ASSERT_EQ(height.size(), shadow.size());
      ASSERT_EQ(both[i].type(), CV_8UC2);
      cv::Mat channel;
      cv::extractChannel(both[i], channel, 1);
      EXPECT_EQ(cv::norm(channel, height, cv::NORM_INF), 0.0);
      cv::extractChannel(both[i], channel, 0);
      EXPECT_EQ(cv::norm(channel, shadow, cv::NORM_INF), 0.0);
      if (li.types[i] != 0 && !li.geometry.empty() && !li.geometry[i].specular) {
        ++handles;
        // A solid handle stands above its door: pixels well above the door's own height (1).
        raised += cv::countNonZero(height > 128) > 20;
      }
    }
  }
  EXPECT_GT(handles, 0);
  EXPECT_EQ(raised, handles);
  // A dataset without them cannot feed the height members: an input error naming the image.
  try {
    ensemble::read_images_with_height(a, ensemble::read_split(a, "val").files);
    ADD_FAILURE() << "height images read from a dataset without them";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("height_images: true"), std::string::npos) << e.what();
  }
  fs::remove_all(a);
  fs::remove_all(b);
}

TEST(Dataset, BadConfigsNameTheKey) {
  auto error_of = [](const std::string& text) {
    try {
      load_dataset_config(write_config("doorsim_ds_bad.yaml", text));
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(error_of("splits: {train: [oak_panel], test: [oak_panel]}\n").find("splits.test[0]"), std::string::npos);
  EXPECT_NE(error_of("splits: {train: [oak_panel]}\nscenes: [hotel_knob_brushed]\n").find("scenes[0]"), std::string::npos);
  EXPECT_NE(error_of("splits: {train: [oak_panel]}\nenvelope: {distance_m: [1.5, 0.7]}\n").find("envelope.distance_m"),
            std::string::npos);
  EXPECT_NE(error_of("splits: {train: [oak_panel]}\nviews: 3\n").find("views"), std::string::npos);
  EXPECT_NE(error_of("splits: {train: [oak_panel]}\nscenes: [no_such_scene]\n").find("no_such_scene"), std::string::npos);
  EXPECT_NE(error_of("splits: {train: [oak_panel]}\ntype0_plausible_first: maybe\n").find("type0_plausible_first"),
            std::string::npos);
  EXPECT_NE(error_of("splits: {train: [oak_panel]}\ndetector: doorsim_no_such_params.yaml\n").find("detector"),
            std::string::npos);
  EXPECT_NE(error_of("generated: {config: default, train_config: no_such_generator, train: [100000, 100001]}\n")
                .find("generated.train_config"),
            std::string::npos);
  EXPECT_NE(error_of("generated: {config: default, val_config: no_such_generator, val: [200000, 200001]}\n")
                .find("generated.val_config"),
            std::string::npos);
  write_config("doorsim_ds_bad.params.yaml", "hole_split_width_m: 7\n");
  EXPECT_NE(error_of("splits: {train: [oak_panel]}\ndetector: doorsim_ds_bad.params.yaml\n").find("hole_split_width_m"),
            std::string::npos);
}

}  // namespace
}  // namespace doorsim::scenarios
