#include "doorsim/scenarios/dataset.h"

#include <fmt/format.h>
#include <tbb/global_control.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <random>
#include <set>
#include <sstream>

#include "doorsim/core/atomic_write.h"
#include "doorsim/core/data_dir.h"
#include "doorsim/core/fingerprint.h"
#include "doorsim/core/hash.h"
#include "doorsim/core/image_write.h"
#include "doorsim/core/input_error.h"
#include "doorsim/core/yaml_node.h"
#include "doorsim/ensemble/training_run.h"
#include "doorsim/perception/handle_detector.h"
#include "doorsim/perception/handle_geometry.h"
#include "doorsim/robot_model/base_pose.h"
#include "doorsim/robot_model/look_at.h"
#include "doorsim/scenarios/scene_variant.h"
#include "doorsim/scenarios/dataset_label.h"
#include "doorsim/scenarios/truth_match.h"
#include "doorsim/scenarios/view_perturbation.h"
#include "doorsim/scenes/catalog.h"
#include "doorsim/scenes/generator.h"
#include "doorsim/sim/frame_source.h"
#include "doorsim/sim/sensor_profile.h"

namespace doorsim::scenarios {
namespace fs = std::filesystem;
namespace {

std::pair<double, double> range_of(const YamlNode& n, const std::string& key, std::pair<double, double> fallback,
                                   double lo, double hi) {
  const auto v = n.numbers_or(key, {fallback.first, fallback.second}, lo, hi);
  if (v[1] < v[0]) n.fail_key(key, "the range's end is below its start");
  return {v[0], v[1]};
}

struct Task {
  std::string scene;
  std::string family;
  std::string split;
  int scene_index = 0;
  int variant = 0;
  int first_view = 0;  ///< global view index of its first view
  int views = 0;
};

std::string view_record(const fs::path& out, int view) { return (out / ".views" / fmt::format("{:06d}.csv", view)).string(); }

// A view record's first line: its fingerprint (the manifest leaves it out).
const char* kFingerprintPrefix = "#fingerprint,";

// Every parsed setting of the config, for configs made in code (a file's contents are hashed
// too, comments included).
std::string config_text(const DatasetConfig& c) {
  std::string t = fmt::format("seed {} sensor {} variants {} envelope {} {} {} {} {} {} jitter {} generator {} head {} "
                              "extrinsics {} {} type0 {}",
                              c.seed, c.sensor, c.variants_per_scene, c.distance_min_m, c.distance_max_m, c.lateral_min_m,
                              c.lateral_max_m, c.yaw_min_deg, c.yaw_max_deg, c.head_jitter_deg, c.generator,
                              c.head_door_prior, c.extrinsics_angle_deg, c.extrinsics_offset_m, c.max_type0_per_view);
  if (c.type0_plausible_first) t += " type0_plausible_first";  // absent: the fingerprints of older configs
  if (c.height_images) t += " height_images";
  if (!c.train_generator.empty()) t += " train_generator " + c.train_generator;  // absent: as before
  if (!c.val_generator.empty()) t += " val_generator " + c.val_generator;
  for (const auto& [k, v] : c.views_per_variant) t += fmt::format(" views {} {}", k, v);
  for (const auto& [k, v] : c.split_of_family) t += fmt::format(" family {} {}", k, v);
  for (const auto& n : c.scenes) t += " scene " + n;
  for (const auto& [k, v] : c.generated_seeds) t += fmt::format(" seeds {} {} {}", k, v.first, v.second);
  for (const auto& [k, v] : c.generated_views) t += fmt::format(" generated_views {} {}", k, v);
  return t;
}

// The first line of a view record ("" when it has none or cannot be read) and the images its
// rows name.
std::string record_fingerprint(const std::string& file, std::vector<std::string>* images) {
  std::ifstream in(file);
  std::string first, line;
  if (!std::getline(in, first) || first.rfind(kFingerprintPrefix, 0) != 0) first.clear();
  else first = first.substr(std::string(kFingerprintPrefix).size());
  if (images) {
    in.clear();
    in.seekg(0);
    while (std::getline(in, line))
      if (!line.empty() && line[0] != '#') images->push_back(line.substr(0, line.find(',')));
  }
  return first;
}

const char* kManifestHeader =
    "image,split,label,scene,family,variant,view,candidate,kind,distance_m,lateral_m,yaw_deg,sensor_seed,"
    "nearest_handle_m,extent_x_m,extent_y_m,extent_z_m,off_grasp,hit,edge_distance_m,beyond_opening_m,top_width_m,plane,glint_px";

}  // namespace

fs::path default_dataset_config() { return data_dir() / "scenarios" / "datasets" / "default.yaml"; }

DatasetConfig load_dataset_config(const fs::path& file) {
  const YamlNode root = YamlNode::load_file(file);
  if (!root.is_map()) root.fail("a dataset config must be a YAML map");
  root.allow_only({"seed", "sensor", "variants_per_scene", "views_per_variant", "envelope", "splits", "scenes", "generated",
                   "head", "extrinsics_error", "max_type0_per_view", "type0_plausible_first", "height_images", "detector"});
  DatasetConfig c;
  c.source_file = file.string();
  c.seed = static_cast<std::uint64_t>(root.number_or("seed", static_cast<double>(c.seed), 0, 9.0e15));
  c.sensor = root.string_or("sensor", c.sensor);
  c.variants_per_scene = root.integer_or("variants_per_scene", c.variants_per_scene, 1, 100);
  if (root.has("views_per_variant")) {
    const YamlNode v = root["views_per_variant"];
    v.allow_only({"train", "val", "test"});
    for (const char* split : {"train", "val", "test"}) c.views_per_variant[split] = v.integer_or(split, c.views_per_variant[split], 0, 10000);
  }
  if (root.has("envelope")) {
    const YamlNode e = root["envelope"];
    e.allow_only({"distance_m", "lateral_m", "yaw_deg", "head_jitter_deg"});
    std::tie(c.distance_min_m, c.distance_max_m) = range_of(e, "distance_m", {c.distance_min_m, c.distance_max_m}, 0.5, 4.0);
    std::tie(c.lateral_min_m, c.lateral_max_m) = range_of(e, "lateral_m", {c.lateral_min_m, c.lateral_max_m}, -2.0, 2.0);
    std::tie(c.yaw_min_deg, c.yaw_max_deg) = range_of(e, "yaw_deg", {c.yaw_min_deg, c.yaw_max_deg}, -80, 80);
    c.head_jitter_deg = e.number_or("head_jitter_deg", c.head_jitter_deg, 0, 20);
  }
  if (root.has("generated")) {
    const YamlNode g = root["generated"];
    if (!g.is_map()) g.fail("expected {config: NAME, train: [first, last], val: [...], test: [...]}");
    g.allow_only({"config", "train_config", "val_config", "train", "val", "test", "views"});
    if (g.has("views")) {
      const YamlNode v = g["views"];
      v.allow_only({"train", "val", "test"});
      for (const char* split : {"train", "val", "test"})
        if (v.has(split)) c.generated_views[split] = v.integer_or(split, 0, 0, 10000);
    }
    c.generator = g.string_or("config", c.generator);
    try {
      scenes::resolve_generator_config(c.generator);
    } catch (const InputError& e) {
      g.fail_key("config", e.what());
    }
    for (const auto& [key, name] : {std::pair{"train_config", &c.train_generator}, std::pair{"val_config", &c.val_generator}}) {
      if (!g.has(key)) continue;
      *name = g.string_or(key, "");
      try {
        scenes::resolve_generator_config(*name);
      } catch (const InputError& e) {
        g.fail_key(key, e.what());
      }
    }
    for (const char* split : {"train", "val", "test"}) {
      if (!g.has(split)) continue;
      const std::vector<double> r = g.numbers_or(split, {0, 0}, 0, 9e12);
      if (r[1] < r[0] || std::floor(r[0]) != r[0] || std::floor(r[1]) != r[1]) {
        g.fail_key(split, "expected whole seeds [first, last] with last >= first");
      }
      const std::pair<std::uint64_t, std::uint64_t> range{static_cast<std::uint64_t>(r[0]), static_cast<std::uint64_t>(r[1])};
      for (const auto& [other, o] : c.generated_seeds)
        if (range.first <= o.second && o.first <= range.second) g.fail_key(split, "overlaps the " + other + " split's seeds");
      c.generated_seeds[split] = range;
    }
  }
  c.head_door_prior = root.choice_or("head", "look_at_handle", {"look_at_handle", "door_prior"}) == "door_prior";
  if (root.has("extrinsics_error")) {
    const ExtrinsicsError e = read_extrinsics_error(root["extrinsics_error"], {0.0, 0.0});
    c.extrinsics_angle_deg = e.angle_deg;
    c.extrinsics_offset_m = e.offset_m;
  }
  c.max_type0_per_view = root.integer_or("max_type0_per_view", 0, 0, 1000);
  c.type0_plausible_first = root.boolean_or("type0_plausible_first", false);
  c.height_images = root.boolean_or("height_images", false);
  if (root.has("detector")) {
    const std::string name = root.string_or("detector", "");
    const fs::path params = file.parent_path() / name;
    if (name.empty() || !fs::is_regular_file(params)) root["detector"].fail("no such detector parameters file: " + params.string());
    perception::load_detector_params(params);  // bad parameters: an input error now, naming the file and key
    c.detector_file = params.string();
  }
  if (!root.has("splits") && !c.generated_seeds.empty()) return c;
  const YamlNode splits = root["splits"];
  splits.allow_only({"train", "val", "test"});
  for (const char* split : {"train", "val", "test"}) {
    if (!splits.has(split)) continue;
    const YamlNode list = splits[split];
    for (std::size_t i = 0; i < list.size(); ++i) {
      const std::string family = list.at(i).as_string();
      if (c.split_of_family.count(family)) list.at(i).fail("family already in the " + c.split_of_family[family] + " split");
      c.split_of_family[family] = split;
    }
  }
  if (root.has("scenes")) {
    const YamlNode list = root["scenes"];
    for (std::size_t i = 0; i < list.size(); ++i) c.scenes.push_back(list.at(i).as_string());
  }
  // Every listed scene must exist and belong to a split.
  for (std::size_t i = 0; i < c.scenes.size(); ++i) {
    const scenes::SceneSpec s = scenes::resolve_scene(c.scenes[i]);
    if (!c.split_of_family.count(s.family)) {
      root["scenes"].at(i).fail("its family '" + s.family + "' is in no split");
    }
  }
  return c;
}

DatasetSummary generate_dataset(const DatasetConfig& config, const fs::path& out, int jobs, const Progress& progress,
                                const std::string& program) {
  const auto start = std::chrono::steady_clock::now();
  const sim::SensorProfile sensor = sim::load_sensor_profile(config.sensor);
  std::vector<std::string> names = config.scenes;
  if (names.empty()) {
    for (const auto& n : scenes::catalog_names()) {
      if (config.split_of_family.count(scenes::load_catalog_scene(n).family)) names.push_back(n);
    }
  }
  std::sort(names.begin(), names.end());
  std::vector<Task> tasks;
  std::vector<scenes::SceneSpec> specs;
  int view = 0;
  for (std::size_t i = 0; i < names.size(); ++i) {
    specs.push_back(scenes::resolve_scene(names[i]));
    const std::string split = config.split_of_family.at(specs.back().family);
    for (int v = 0; v < config.variants_per_scene; ++v) {
      Task t{names[i], specs.back().family, split, static_cast<int>(i), v, view, config.views_per_variant.at(split)};
      view += t.views;
      if (t.views > 0) tasks.push_back(t);
    }
  }
  // The generator configs, read once: their scenes here, their files in the fingerprints below.
  std::map<std::string, std::string> generator_file;  // split → the generator config file its seeds are drawn with
  if (!config.generated_seeds.empty()) {
    const scenes::GeneratorConfig generator = scenes::resolve_generator_config(config.generator);
    const scenes::GeneratorConfig train_generator =
        config.train_generator.empty() ? generator : scenes::resolve_generator_config(config.train_generator);
    const scenes::GeneratorConfig val_generator =
        config.val_generator.empty() ? generator : scenes::resolve_generator_config(config.val_generator);
    const std::map<std::string, const scenes::GeneratorConfig*> of_split = {
        {"train", &train_generator}, {"val", &val_generator}, {"test", &generator}};
    for (const auto& [split, g] : of_split) generator_file[split] = g->source_file;
    for (const char* split : {"train", "val", "test"}) {
      const auto it = config.generated_seeds.find(split);
      if (it == config.generated_seeds.end()) continue;
      for (std::uint64_t seed = it->second.first; seed <= it->second.second; ++seed) {
        specs.push_back(scenes::generate_scene(*of_split.at(split), seed).spec);
        const auto views = config.generated_views.find(split);
        Task t{specs.back().name, specs.back().family, split, static_cast<int>(specs.size() - 1), 0, view,
               views != config.generated_views.end() ? views->second : config.views_per_variant.at(split)};
        view += t.views;
        if (t.views > 0) tasks.push_back(t);
      }
    }
  }
  const int total_views = view;
  // What determines a view besides its index: the config (its file and its settings), the sensor
  // profile file, the scene's file (catalogue or path) or the generator config, and the program.
  // A record with another fingerprint is redone (DatasetSummary::views_redone).
  Fingerprint common;
  common.file("config", config.source_file)
      .text("settings", config_text(config))
      .file("sensor profile", sim::sensor_profile_path(config.sensor))
      .text("program", program)
      .number("executable", program_fingerprint());
  if (!config.detector_file.empty()) common.file("detector parameters", config.detector_file);
  std::vector<std::string> task_keys;
  for (const Task& t : tasks) {
    Fingerprint f = common;
    f.text("scene", t.scene).number("variant", static_cast<std::uint64_t>(t.variant));
    const std::string& src = specs[t.scene_index].source_file;
    if (!src.empty() && fs::is_regular_file(src)) {
      f.file("scene file", src);
    } else {
      const auto g = generator_file.find(t.split);
      f.file("generator", g != generator_file.end() ? g->second : std::string());
    }
    task_keys.push_back(f.hex());
  }
  fs::create_directories(out / ".views");
  for (const char* split : {"train", "val", "test"})
    for (const char* label : {"type0", "type1", "type2"}) {
      fs::create_directories(out / split / label);
      if (config.height_images) fs::create_directories(out / ensemble::height_image_path(std::string(split) + "/" + label));
    }
  // What a killed run was writing when it died: never published, never needed.
  remove_orphan_temporaries(out);
  remove_orphan_temporaries(out / ".views");
  for (const char* split : {"train", "val", "test"})
    for (const char* label : {"type0", "type1", "type2"}) {
      remove_orphan_temporaries(out / split / label);
      if (config.height_images) remove_orphan_temporaries(out / ensemble::height_image_path(std::string(split) + "/" + label));
    }

  DatasetSummary summary;
  summary.views = total_views;
  std::atomic<int> done{0}, resumed{0}, redone{0}, redraws{0};
  auto robot = std::make_shared<robot_model::ReemModel>(robot_model::ReemModel::load_default());
  // Every candidate gets its images, those of no handle's size included (a run never classifies
  // them): the datasets and so the ensembles stay what they were before runs skipped them.
  perception::DetectorParams params =
      config.detector_file.empty() ? perception::DetectorParams{} : perception::load_detector_params(config.detector_file);
  params.images_for_unclassified = true;
  params.height_image = params.height_image || config.height_images;
  const perception::HandleDetector detector(params);
  tbb::global_control limit(tbb::global_control::max_allowed_parallelism, std::max(1, jobs));
  tbb::parallel_for(std::size_t{0}, tasks.size(), [&](std::size_t ti) {
    const Task& t = tasks[ti];
    // Views this task still owes (a resumed run skips finished ones, and the GL context too).
    std::vector<int> todo;
    for (int k = 0; k < t.views; ++k) {
      const std::string file = view_record(out, t.first_view + k);
      if (!fs::exists(file)) {
        todo.push_back(k);
        continue;
      }
      std::vector<std::string> images;
      if (record_fingerprint(file, &images) == task_keys[ti]) {
        ++resumed;
        if (progress) progress(++done, total_views);
        continue;
      }
      // A record of other inputs: its images go (the view may give other candidates now) and
      // the view runs again.
      ++redone;
      std::error_code ec;
      for (const auto& image : images) {
        fs::remove(out / image, ec);
        fs::remove(out / ensemble::height_image_path(image), ec);  // a height_images dataset's
      }
      fs::remove(file, ec);
      todo.push_back(k);
    }
    if (todo.empty()) return;
    const std::uint64_t task_seed = hash_of(config.seed, static_cast<std::uint64_t>(t.scene_index), t.variant);
    int task_redraws = 0;
    const scenes::SceneBuild build = scene_variant(specs[t.scene_index], t.variant, task_seed, &task_redraws);
    redraws += task_redraws;
    auto scene = sim::SceneModel::compile(build, robot_model::CameraIntrinsics::xtion());
    sim::FrameSource source(scene, robot, sensor);
    for (int k : todo) {
      const int view_index = t.first_view + k;
      std::mt19937_64 rng(hash_of(task_seed, static_cast<std::uint64_t>(k), 0x5eed));
      const double d = uniform(rng, config.distance_min_m, config.distance_max_m);
      const double l = uniform(rng, config.lateral_min_m, config.lateral_max_m);
      const double yaw = uniform(rng, config.yaw_min_deg, config.yaw_max_deg);
      sim::ViewRequest req;
      req.X_WB = robot_model::base_pose({d, l, yaw * M_PI / 180.0});
      req.aim = sim::HeadAim::kLookAtHandle;
      robot_model::JointValues q;
      std::optional<std::uint64_t> prior_seed;  // the map's error of the door, when the head is aimed from it
      if (config.head_door_prior) {
        // As a suite aims by default: the door from its map, with the prior's error.
        prior_seed = rng();
        q = robot_model::look_at(*robot, req.X_WB, door_prior_point(build.truth, HeadPrior{}, *prior_seed), req.joints).joints;
      } else {
        q = sim::resolve_joints(*robot, build.truth, req);
        const double jitter = config.head_jitter_deg * M_PI / 180.0;
        q.head_1 = std::clamp(q.head_1 + uniform(rng, -jitter, jitter), robot->head_1_limit().lower, robot->head_1_limit().upper);
        q.head_2 = std::clamp(q.head_2 + uniform(rng, -jitter, jitter), robot->head_2_limit().lower, robot->head_2_limit().upper);
      }
      req.aim = sim::HeadAim::kJoints;
      req.joints = q;
      req.sensor_seed = rng();
      const sim::Frame f = source.render(req);
      // The detector is given the nominal camera pose when the config says so, as a suite run does.
      const Eigen::Isometry3d X_BC_nominal =
          f.X_BC * draw_calibration_error({config.extrinsics_angle_deg, config.extrinsics_offset_m}, req.sensor_seed).X_err();
      const perception::Detection det = detector.detect(*f.cloud_C, X_BC_nominal, f.intrinsics);
      std::ostringstream rows;
      rows << kFingerprintPrefix << task_keys[ti] << "\n";
      const TruthMatch match = match_to_truth(det, f);
      // The map's door opening, as a suite run gives it to the door-opening check.
      const std::optional<perception::DoorOpening> opening =
          prior_seed ? door_opening_prior(build.truth, HeadPrior{}, *prior_seed, req.X_WB) : std::nullopt;
      const std::optional<perception::DoorOpening> checked = opening ? std::optional(perception::via_text(*opening)) : std::nullopt;
      // A seeded subset of the view's Type 0 candidates when the config bounds them.
      std::vector<char> keep(det.candidates.size(), 1);
      if (config.max_type0_per_view > 0) {
        std::vector<std::size_t> negatives;
        for (std::size_t c = 0; c < det.candidates.size(); ++c)
          if (match.candidates[c].type == 0) negatives.push_back(c);
        if (static_cast<int>(negatives.size()) > config.max_type0_per_view) {
          std::mt19937_64 pick(hash_of(req.sensor_seed, 0x7e0));
          for (std::size_t i = negatives.size(); i > 1; --i) std::swap(negatives[i - 1], negatives[pick() % i]);
          if (config.type0_plausible_first) {  // a handle's size first, in the seeded order
            std::stable_partition(negatives.begin(), negatives.end(), [&](std::size_t c) {
              return perception::implausible_handle_geometry(det.candidates[c], 1, params).empty() ||
                     perception::implausible_handle_geometry(det.candidates[c], 2, params).empty();
            });
          }
          for (std::size_t i = static_cast<std::size_t>(config.max_type0_per_view); i < negatives.size(); ++i) keep[negatives[i]] = 0;
        }
      }
      for (std::size_t c = 0; c < det.candidates.size(); ++c) {
        if (!keep[c]) continue;
        const auto labelled = dataset_label(match.candidates[c], t.split);
        if (!labelled) continue;
        const int type = labelled->type;
        const bool off_grasp = labelled->off_grasp;
        const double nearest = match.candidates[c].nearest_m;
        const std::string label = "type" + std::to_string(type);
        const std::string name = fmt::format("{}_v{}_{:06d}_c{}.png", t.scene, t.variant, view_index, c);
        const fs::path rel = fs::path(t.split) / label / name;
        write_image_atomically(out / rel, det.candidates[c].shadow_image);
        if (config.height_images) write_image_atomically(out / ensemble::height_image_path(rel.string()), det.candidates[c].height_image);
        const Eigen::Vector3d& e = det.candidates[c].extent_m;
        const double edge_m = det.candidates[c].edge_distance_m;
        const std::string beyond =
            checked ? fmt::format("{:.4f}", perception::beyond_opening_m(*checked, det.candidates[c].p_BG)) : std::string();
        const Eigen::Vector2d& top = det.candidates[c].top_extent_m;
        const std::string top_width = top.minCoeff() > 0 ? fmt::format("{:.4f}", top.minCoeff()) : std::string();
        rows << fmt::format("{},{},{},{},{},{},{},{},{},{:.4f},{:.4f},{:.3f},{},{:.4f},{:.4f},{:.4f},{:.4f},{},{},{},{},{},{},{}\n", rel.string(),
                            t.split, label, t.scene, t.family, t.variant, view_index, c,
                            perception::to_string(det.candidates[c].kind), d, l, yaw, req.sensor_seed, nearest, e.x(), e.y(),
                            e.z(), off_grasp ? 1 : 0, match.candidates[c].hit,
                            std::isfinite(edge_m) ? fmt::format("{:.4f}", edge_m) : std::string(), beyond, top_width,
                            det.candidates[c].plane_index,
                            det.candidates[c].glint_px >= 0 ? std::to_string(det.candidates[c].glint_px) : std::string());
      }
      // The view's record, written last: its presence means the view is complete.
      write_text_atomically(view_record(out, view_index), rows.str());
      if (progress) progress(++done, total_views);
    }
  });
  summary.views_resumed = resumed;
  summary.views_redone = redone;
  summary.variant_redraws = redraws;

  // The manifest, in view order, from the per-view records.
  std::ostringstream manifest;
  manifest << kManifestHeader << "\n";
  for (int v = 0; v < total_views; ++v) {
    std::ifstream in(view_record(out, v));
    std::string line;
    while (std::getline(in, line)) {
      if (line.empty() || line[0] == '#') continue;
      manifest << line << "\n";
      ++summary.images;
      std::istringstream cells(line);
      std::string image, split, label;
      std::getline(cells, image, ',');
      std::getline(cells, split, ',');
      std::getline(cells, label, ',');
      summary.counts[split][label]++;
    }
  }
  // The detector the candidates came from, before the manifest (written last: a complete dataset).
  if (config.detector_file.empty()) {
    fs::remove(out / kDatasetDetectorFile);
  } else {
    std::ifstream in(config.detector_file, std::ios::binary);
    std::ostringstream text;
    if (!(text << in.rdbuf())) throw InputError(config.detector_file, "detector", config.detector_file, "cannot be read");
    write_text_atomically(out / kDatasetDetectorFile, text.str());
  }
  write_text_atomically(out / "manifest.csv", manifest.str());
  summary.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return summary;
}

perception::DetectorParams dataset_detector_params(const fs::path& dataset) {
  const fs::path file = dataset / kDatasetDetectorFile;
  return fs::exists(file) ? perception::load_detector_params(file) : perception::DetectorParams{};
}

}  // namespace doorsim::scenarios
