#include "doorsim/scenarios/suite_runner.h"

#include <fmt/format.h>
#include <tbb/global_control.h>
#include <tbb/parallel_for.h>

#include <atomic>
#include <chrono>
#include <fstream>
#include <map>
#include <mutex>
#include <set>

#include "doorsim/core/atomic_write.h"
#include "doorsim/core/fingerprint.h"
#include "doorsim/core/input_error.h"
#include "doorsim/perception/detection_io.h"
#include "doorsim/perception/handle_detector.h"
#include "doorsim/robot_model/look_at.h"
#include "doorsim/scenarios/classify_candidates.h"
#include "doorsim/scenarios/view_perturbation.h"
#include "doorsim/scenes/scene_builder.h"
#include "doorsim/sim/frame_io.h"
#include "doorsim/sim/scene_model.h"
#include "doorsim/sim/sensor_profile.h"

namespace doorsim::scenarios {
namespace fs = std::filesystem;
namespace {

constexpr int kBlock = 32;  // views per rendering context (each new one JIT-compiles llvmpipe shaders)

std::string shard_name(int shard, int count) { return fmt::format("shard-{}-of-{}.jsonl", shard, count); }

nlohmann::json shard_header(const SuiteSpec& suite, const RunOptions& o, std::size_t views) {
  return {{"format", "doorsim.shard/1"}, {"suite", suite.name}, {"suite_hash", suite.hash},
          {"inputs_hash", inputs_fingerprint(suite)}, {"program", o.program_version}, {"model_hash", o.model_hash},
          {"shard", o.shard}, {"shard_count", o.shard_count}, {"filter", o.filter}, {"model", o.model}, {"views", views}};
}

// A scene's part of a fingerprint: a catalogue scene's or scene file's contents; an inline or
// generated scene is in the suite's text or its generator config, both in suite.hash.
void add_scene(Fingerprint& f, const scenes::SceneSpec& scene) {
  if (!scene.source_file.empty() && fs::is_regular_file(scene.source_file)) {
    f.file("scene", scene.source_file);
  } else {
    f.text("scene", scene.source_file);
  }
}

void write_triage(const fs::path& dir, const sim::Frame& frame, const Eigen::Isometry3d& X_BC_nominal,
                  const perception::Detection& det,
                  const std::vector<ensemble::Decision>& decisions, const ViewResult& r, const std::string& command,
                  const std::string& scene_yaml, bool with_frame) {
  // A false positive's folder holds the whole frame (cloud, depth, labels, truth); a miss's only
  // what a person looks at first — overlay, shadow images, candidates — and the command that
  // renders the rest: a suite misses far more often than it errs, and frames are 5 MB each.
  if (with_frame) sim::write_frame(dir, frame);
  std::vector<perception::CandidateMark> marks;
  nlohmann::json cls = nlohmann::json::array();
  for (std::size_t i = 0; i < decisions.size(); ++i) {
    const auto& d = decisions[i];
    const bool fp = std::find(r.fp_candidates.begin(), r.fp_candidates.end(), static_cast<int>(i)) != r.fp_candidates.end();
    marks.push_back({fp ? cv::Scalar(40, 40, 255) : (d.is_handle() ? cv::Scalar(60, 220, 60) : cv::Scalar(150, 150, 150)),
                     fp ? d.label() + " FALSE POSITIVE" : d.label()});
    cls.push_back({{"index", i}, {"type", d.type}, {"label", d.label()}, {"accepted", d.accepted}, {"margin", d.margin},
                   {"false_positive", fp}, {"outputs", {d.outputs[0], d.outputs[1], d.outputs[2]}}});
    if (!d.veto.empty()) cls.back()["veto"] = d.veto;
    if (!d.out_of_envelope.empty()) cls.back()["out_of_envelope"] = d.out_of_envelope;
  }
  perception::write_detection(dir, *frame.cloud_C, det, X_BC_nominal, false, {{"classification", cls}, {"view", r.to_json()}},
                              &marks);
  if (!scene_yaml.empty()) write_text_atomically(dir / "scene.yaml", scene_yaml);
  write_text_atomically(dir / "reproduce.txt", command + "\n");
}

}  // namespace

std::string inputs_fingerprint(const SuiteSpec& suite) {
  Fingerprint f;
  f.text("suite", suite.hash).file("sensor profile", sim::sensor_profile_path(suite.sensor));
  for (const ScenarioSpec& sc : suite.scenarios) add_scene(f, sc.scene);
  return f.hex();
}

std::vector<std::string> scenario_fingerprints(const SuiteSpec& suite, const RunOptions& o) {
  // What every view shares: the suite's text with its detector parameters and generator configs
  // (SuiteSpec::hash), the sensor profile file, the model and the program.
  Fingerprint base;
  base.text("suite", suite.hash)
      .file("sensor profile", sim::sensor_profile_path(suite.sensor))
      .text("model", o.model)
      .text("caller", o.fingerprint)
      .number("program", program_fingerprint())
      .number("triage", o.triage ? 1 : 0);
  std::vector<std::string> out;
  for (const ScenarioSpec& sc : suite.scenarios) {
    Fingerprint f = base;
    f.text("scenario", sc.name);
    add_scene(f, sc.scene);
    out.push_back(f.hex());
  }
  return out;
}

ShardOutput run_suite(const SuiteSpec& suite, const ensemble::StackedEnsemble& model, const RunOptions& o, const fs::path& out,
                      const RunProgress& progress) {
  const auto t0 = std::chrono::steady_clock::now();
  if (o.shard_count < 1 || o.shard < 0 || o.shard >= o.shard_count) {
    throw InputError("command line", "--shard", fmt::format("{}/{}", o.shard, o.shard_count), "need 0 <= I < N");
  }
  std::vector<ViewSpec> all;
  for (const auto& v : expand_views(suite))
    if (name_matches(suite.scenarios[v.scenario].name, o.filter)) all.push_back(v);
  if (all.empty()) throw InputError(suite.file, "--filter", "'" + o.filter + "'", "no scenario of the suite matches");
  const std::vector<ViewSpec> views = shard_views(all, o.shard, o.shard_count);
  const sim::SensorProfile sensor = sim::load_sensor_profile(suite.sensor);

  // Finished views of an earlier run, each reused only when its record's fingerprint is the one
  // this run would give it (scenario_fingerprints): another suite text, detector parameters,
  // generator config, scene file, sensor profile, model or program redoes the view.
  const fs::path records = out / ".views";
  fs::create_directories(records);
  // What a killed run was writing when it died: never published, never needed.
  remove_orphan_temporaries(out);
  remove_orphan_temporaries(records);
  const std::vector<std::string> keys = scenario_fingerprints(suite, o);
  const auto record = [&](int view) { return records / fmt::format("{:07d}.json", view); };
  ShardOutput result;
  std::vector<ViewResult> done_views(views.size());
  std::vector<char> have(views.size(), 0);
  for (std::size_t i = 0; i < views.size(); ++i) {
    std::ifstream in(record(views[i].index));
    if (!in) continue;
    try {
      const nlohmann::json j = nlohmann::json::parse(in);
      if (j.is_object() && j.value("fingerprint", "") == keys[views[i].scenario] && j.contains("result")) {
        done_views[i] = ViewResult::from_json(j["result"]);
        have[i] = 1;
        ++result.resumed;
        continue;
      }
    } catch (const std::exception&) {
      // a damaged record (atomic writes should make it impossible): the view runs again
    }
    ++result.redone;
  }
  // Blocks of views of one scenario share a rendering context.
  std::vector<std::vector<std::size_t>> blocks;
  for (std::size_t i = 0; i < views.size(); ++i) {
    if (have[i]) continue;
    if (blocks.empty() || blocks.back().size() >= kBlock || views[blocks.back().front()].scenario != views[i].scenario) {
      blocks.emplace_back();
    }
    blocks.back().push_back(i);
  }
  std::atomic<int> done{result.resumed};
  const int total = static_cast<int>(views.size());
  if (progress) progress(done, total);
  auto robot = std::make_shared<robot_model::ReemModel>(robot_model::ReemModel::load_default());
  const perception::HandleDetector detector(detector_params_for(model, suite.detector));
  std::map<int, std::shared_ptr<const sim::SceneModel>> models;
  std::map<int, scenes::SceneTruth> truths;
  std::mutex models_mutex;
  const auto scene_of = [&](int s) {
    std::lock_guard<std::mutex> lock(models_mutex);
    auto it = models.find(s);
    if (it == models.end()) {
      const scenes::SceneBuild build = scenes::build_scene(suite.scenarios[s].scene);
      it = models.emplace(s, sim::SceneModel::compile(build, robot_model::CameraIntrinsics::xtion())).first;
    }
    return it->second;
  };
  tbb::global_control limit(tbb::global_control::max_allowed_parallelism, std::max(1, o.jobs));
  tbb::parallel_for(std::size_t{0}, blocks.size(), [&](std::size_t b) {
    const ScenarioSpec& sc = suite.scenarios[views[blocks[b].front()].scenario];
    sim::FrameSource source(scene_of(views[blocks[b].front()].scenario), robot, sensor);
    for (std::size_t i : blocks[b]) {
      const ViewSpec& vs = views[i];
      sim::ViewRequest req;
      req.X_WB = robot_model::base_pose(sc.poses[vs.pose]);
      double prior_pan_deg = 0, prior_tilt_deg = 0;
      switch (sc.head.mode) {
        case HeadSpec::Mode::kLookAtHandle: req.aim = sim::HeadAim::kLookAtHandle; break;
        case HeadSpec::Mode::kLookAtDoor: req.aim = sim::HeadAim::kLookAtDoorCentre; break;
        case HeadSpec::Mode::kJoints:
          req.aim = sim::HeadAim::kJoints;
          req.joints.head_1 = sc.head.pan_deg * M_PI / 180.0;
          req.joints.head_2 = sc.head.tilt_deg * M_PI / 180.0;
          break;
        case HeadSpec::Mode::kDoorPrior: {
          // Aimed from the map's door, with its error; the joints go through degrees exactly as
          // the reproduce command's `--head "pan tilt"` will, so that command renders this view.
          const Eigen::Vector3d p_WT = door_prior_point(source.scene().truth(), suite.head_prior, vs.sensor_seed);
          const robot_model::JointValues q = robot_model::look_at(*robot, req.X_WB, p_WT, req.joints).joints;
          req.aim = sim::HeadAim::kJoints;
          prior_pan_deg = q.head_1 * 180.0 / M_PI;
          prior_tilt_deg = q.head_2 * 180.0 / M_PI;
          req.joints.head_1 = prior_pan_deg * M_PI / 180.0;
          req.joints.head_2 = prior_tilt_deg * M_PI / 180.0;
          break;
        }
      }
      req.sensor_seed = vs.sensor_seed;
      const sim::Frame frame = source.render(req);
      // The detector gets the nominal camera pose (the calibration), not the one rendered from.
      const Eigen::Isometry3d X_BC_nominal =
          frame.X_BC * draw_calibration_error(suite.extrinsics_error, vs.sensor_seed).X_err();
      const perception::Detection det = detector.detect(*frame.cloud_C, X_BC_nominal, frame.intrinsics);
      // The map's door opening, whatever aimed the head: the robot knows its doors. It goes through
      // the text `detect --door-opening` takes, as the joints go through degrees, so the reproduce
      // command checks the same opening.
      std::optional<perception::DoorOpening> opening;
      std::string opening_text;
      if (const auto o = door_opening_prior(source.scene().truth(), suite.head_prior, vs.sensor_seed, req.X_WB)) {
        opening_text = perception::door_opening_text(*o);
        opening = perception::via_text(*o);
      }
      const std::vector<ensemble::Decision> decisions =
          classify_candidates(model, det, detector.params(), opening ? &*opening : nullptr);
      ViewResult r = score_view(det, decisions, frame, &detector.params());
      r.view = vs.index;
      r.scenario = sc.name;
      r.pose = vs.pose;
      r.repeat = vs.repeat;
      r.distance_m = sc.poses[vs.pose].distance_m;
      r.lateral_m = sc.poses[vs.pose].lateral_m;
      r.yaw_deg = sc.pose_yaw_deg[vs.pose];
      r.pan_deg = frame.joints.head_1 * 180.0 / M_PI;
      r.tilt_deg = frame.joints.head_2 * 180.0 / M_PI;
      if (sc.head.mode == HeadSpec::Mode::kDoorPrior) r.pan_deg = prior_pan_deg, r.tilt_deg = prior_tilt_deg;
      r.sensor_seed = vs.sensor_seed;
      r.door_opening = opening_text;
      if ((r.fp > 0 || r.misses > 0) && o.triage) {
        r.triage = fmt::format("triage/{}_v{:06d}", sc.name, vs.index);
        remove_orphan_temporaries(out / r.triage);  // a killed run's half-written triage files
        write_triage(out / r.triage, frame, X_BC_nominal, det, decisions, r,
                     reproduce_command(suite, sc, r, o.model, r.triage), sc.scene_yaml, r.fp > 0);
      }
      write_text_atomically(record(vs.index),
                            nlohmann::json{{"fingerprint", keys[vs.scenario]}, {"result", r.to_json()}}.dump() + "\n");
      done_views[i] = std::move(r);
      if (progress) progress(++done, total);
    }
  });
  result.views = std::move(done_views);
  result.shard_file = write_shard_file(suite, o, result.views, out);
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return result;
}

fs::path write_shard_file(const SuiteSpec& suite, const RunOptions& o, const std::vector<ViewResult>& views, const fs::path& out) {
  std::ostringstream shard;
  shard << shard_header(suite, o, views.size()).dump() << "\n";
  for (const auto& v : views) shard << v.to_json().dump() << "\n";
  const fs::path file = out / shard_name(o.shard, o.shard_count);
  write_text_atomically(file, shard.str());
  return file;
}

nlohmann::json read_shard_header(std::istream& in, const fs::path& file) {
  std::string line;
  nlohmann::json h;
  try {
    std::getline(in, line);
    h = nlohmann::json::parse(line);
  } catch (const std::exception&) {
    throw InputError(file.string(), "header", "", "not a doorsim shard file");
  }
  const auto is_string = [&](const char* key) { return h.is_object() && h.contains(key) && h[key].is_string(); };
  if (!is_string("format") || h["format"] != "doorsim.shard/1") {
    throw InputError(file.string(), "format", is_string("format") ? "'" + h["format"].get<std::string>() + "'" : "",
                     "not a doorsim shard file (expected doorsim.shard/1)");
  }
  // Every field merge_shards reads, of its type: a header from elsewhere is checked, not trusted.
  for (const char* key : {"suite", "suite_hash", "filter", "model"}) {
    if (!is_string(key)) throw InputError(file.string(), key, h.contains(key) ? h[key].dump() : "", "expected a string");
  }
  for (const char* key : {"shard", "shard_count", "views"}) {
    if (!h.contains(key) || !h[key].is_number_unsigned() || h[key].get<std::uint64_t>() > 100000000) {
      throw InputError(file.string(), key, h.contains(key) ? h[key].dump() : "", "expected a whole number from 0 to 100,000,000");
    }
  }
  if (h["shard_count"].get<std::uint64_t>() < 1 || h["shard"].get<std::uint64_t>() >= h["shard_count"].get<std::uint64_t>()) {
    throw InputError(file.string(), "shard", h["shard"].dump() + " of " + h["shard_count"].dump(), "need 0 <= shard < shard_count");
  }
  return h;
}

std::vector<ViewResult> merge_shards(const SuiteSpec& suite, const std::vector<fs::path>& dirs, const fs::path& out,
                                     const ShardExpectation& expect, std::string* filter, std::string* model,
                                     std::string* model_hash) {
  std::vector<ViewResult> views;
  std::set<int> shards_seen, view_seen;
  int count = -1;
  std::string the_filter, the_model, the_model_hash;
  const std::string inputs = inputs_fingerprint(suite);
  std::vector<fs::path> files;
  for (const auto& d : dirs) {
    if (!fs::is_directory(d)) throw InputError(d.string(), "", "", "not a folder");
    for (const auto& e : fs::directory_iterator(d)) {
      const std::string n = e.path().filename().string();
      if (n.rfind("shard-", 0) == 0 && e.path().extension() == ".jsonl") files.push_back(e.path());
    }
  }
  std::sort(files.begin(), files.end());
  if (files.empty()) throw InputError(dirs.empty() ? "" : dirs[0].string(), "", "", "no shard-I-of-N.jsonl files");
  for (const auto& f : files) {
    std::ifstream in(f);
    std::string line;
    const nlohmann::json h = read_shard_header(in, f);
    if (h.value("suite_hash", "") != suite.hash) {
      throw InputError(f.string(), "suite_hash", h.value("suite_hash", ""), "a shard of another suite (or another version of " + suite.file + ")");
    }
    // Another program or model gives other results: a report never mixes them.
    if (h.value("program", "") != expect.program_version) {
      throw InputError(f.string(), "program", "'" + h.value("program", "") + "'",
                       "a shard made by another doorsim version (this is '" + expect.program_version + "'): run it again with this one");
    }
    const std::string model_hash_here = expect.model_hash ? expect.model_hash(h.value("model", "")) : "";
    if (!model_hash_here.empty() && h.value("model_hash", "") != model_hash_here) {
      throw InputError(f.string(), "model_hash", "'" + h.value("model_hash", "") + "'",
                       "a shard made with another ensemble file (" + h.value("model", "") + " here hashes to " +
                           model_hash_here + "): run it again with this model");
    }
    if (h.value("inputs_hash", "") != inputs) {
      throw InputError(f.string(), "inputs_hash", "'" + h.value("inputs_hash", "") + "'",
                       "a shard made from other scene files or sensor profile than " + suite.file +
                           " reads here (inputs hash " + inputs + ")");
    }
    const int c = h.value("shard_count", -1), s = h.value("shard", -1);
    if (count < 0) {
      count = c, the_filter = h.value("filter", ""), the_model = h.value("model", "");
      the_model_hash = h.value("model_hash", "");
    }
    if (c != count) throw InputError(f.string(), "shard_count", std::to_string(c), fmt::format("other shards say {}", count));
    if (h.value("filter", "") != the_filter || h.value("model", "") != the_model || h.value("model_hash", "") != the_model_hash) {
      throw InputError(f.string(), "filter/model/model_hash",
                       h.value("filter", "") + " " + h.value("model", "") + " " + h.value("model_hash", ""),
                       "differs from the other shards'");
    }
    if (!shards_seen.insert(s).second) throw InputError(f.string(), "shard", std::to_string(s), "given twice");
    std::size_t n = 0;
    while (std::getline(in, line)) {
      if (line.empty()) continue;
      ViewResult v;
      try {
        v = ViewResult::from_json(nlohmann::json::parse(line));
      } catch (const std::exception&) {
        throw InputError(f.string(), fmt::format("line {}", n + 2), "", "a damaged view record");
      }
      if (!view_seen.insert(v.view).second) throw InputError(f.string(), "view", std::to_string(v.view), "in two shards");
      views.push_back(std::move(v));
      ++n;
    }
    if (n != h.value("views", std::size_t{0})) {
      throw InputError(f.string(), "views", std::to_string(n), fmt::format("the header says {}: truncated", h.value("views", 0)));
    }
    const fs::path triage = f.parent_path() / "triage";
    if (fs::is_directory(triage) && fs::absolute(triage) != fs::absolute(out / "triage")) {
      fs::create_directories(out / "triage");
      fs::copy(triage, out / "triage", fs::copy_options::recursive | fs::copy_options::update_existing);
    }
  }
  for (int s = 0; s < count; ++s)
    if (!shards_seen.count(s)) {
      throw InputError(dirs[0].string(), "shards", fmt::format("{} of {}", shards_seen.size(), count),
                       fmt::format("shard {} of {} is missing", s, count));
    }
  std::sort(views.begin(), views.end(), [](const auto& a, const auto& b) { return a.view < b.view; });
  if (filter) *filter = the_filter;
  if (model) *model = the_model;
  if (model_hash) *model_hash = the_model_hash;
  return views;
}

}  // namespace doorsim::scenarios
