// doorsim evaluate: a user's own recorded frames (the folder layout `detect --frames` reads)
// through the detector and the ensemble, scored against hand labels (scenarios/hand_labels.h):
// precision of the accepted answers and recall of the labelled handles with their Clopper–Pearson
// intervals, and a triage folder per false positive and per miss.
#include <fmt/format.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <filesystem>
#include <iostream>
#include <map>
#include <opencv2/imgproc.hpp>
#include <sstream>

#include "cli_values.h"
#include "commands.h"
#include "default_ensemble.h"
#include "doorsim/core/atomic_write.h"
#include "doorsim/core/image_write.h"
#include "doorsim/core/input_error.h"
#include "doorsim/perception/cloud_io.h"
#include "doorsim/perception/depth_image_io.h"
#include "doorsim/perception/detection_io.h"
#include "doorsim/perception/frame_folder.h"
#include "doorsim/perception/handle_detector.h"
#include "doorsim/scenarios/classify_candidates.h"
#include "doorsim/scenarios/hand_labels.h"
#include "doorsim/core/rate_stats.h"

namespace doorsim::tools {
namespace {
namespace fs = std::filesystem;

struct EvaluateArgs {
  std::string frames, labels, model = "default", intrinsics, joints, camera_pose, params, out;
  double depth_scale = 0.001, radius_px = scenarios::kLabelMatchRadiusPx;
  bool auto_level = false;
};

// A two-sided 95% Clopper–Pearson interval: the one-sided 97.5% bounds.
nlohmann::json rate_json(int k, int n) {
  nlohmann::json j = {{"k", k}, {"n", n}};
  if (n == 0) {
    j["rate"] = nullptr;
    j["ci95"] = nullptr;
    return j;
  }
  j["rate"] = static_cast<double>(k) / n;
  j["ci95"] = {core::clopper_pearson_lower(k, n, 0.975), core::clopper_pearson_upper(k, n, 0.975)};
  return j;
}

std::string rate_text(int k, int n) {
  if (n == 0) return fmt::format("– (0/0)");
  return fmt::format("{:.3f} ({}/{}; 95% CI {:.3f}–{:.3f})", static_cast<double>(k) / n, k, n,
                     core::clopper_pearson_lower(k, n, 0.975), core::clopper_pearson_upper(k, n, 0.975));
}

std::string shell_quote(const std::string& s) {
  if (!s.empty() && s.find_first_of(" \t'\"$\\") == std::string::npos) return s;
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

// The frame's image with the labels circled (radius = the match radius): green found, red
// missed, white on a "none" frame there are none; the candidates boxed by decision.
cv::Mat labelled_overlay(const perception::CloudC& cloud, const perception::Detection& det, bool has_colour,
                         const std::vector<perception::CandidateMark>& marks, const scenarios::FrameLabels& labels,
                         const scenarios::LabelScore& score, double radius_px) {
  cv::Mat img = perception::overlay_image(cloud, det, has_colour, &marks);
  for (std::size_t h = 0; h < labels.handles.size(); ++h) {
    const auto& l = labels.handles[h];
    const bool missed = std::find(score.missed_labels.begin(), score.missed_labels.end(), static_cast<int>(h)) !=
                        score.missed_labels.end();
    const cv::Scalar colour = missed ? cv::Scalar(0, 0, 255) : cv::Scalar(60, 220, 60);
    const cv::Point c(static_cast<int>(std::lround(l.u_px)), static_cast<int>(std::lround(l.v_px)));
    cv::circle(img, c, static_cast<int>(std::lround(radius_px)), colour, 1);
    cv::drawMarker(img, c, colour, cv::MARKER_CROSS, 8, 1);
    cv::putText(img, fmt::format("label {} type {}", h, l.type), c + cv::Point(6, -6), cv::FONT_HERSHEY_SIMPLEX, 0.4, colour, 1);
  }
  return img;
}

struct Totals {
  int frames = 0, none_frames = 0, failed = 0, accepted = 0, correct = 0, fp = 0, wrong_type = 0, labels = 0, found = 0;
  int frames_with_fp = 0, out_of_envelope = 0, candidates = 0;
  std::map<std::string, int> misses_by_cause;
};

int run_evaluate(const EvaluateArgs& a) {
  const auto labels = scenarios::load_hand_labels(a.labels);
  const auto frames = perception::list_depth_frames(a.frames);
  // Every frame labelled, every label on a frame: a typo in a name would otherwise pass silently.
  std::map<std::string, const perception::DepthFrameFiles*> by_name;
  for (const auto& f : frames) by_name[f.name] = &f;
  for (const auto& [name, l] : labels) {
    if (!by_name.count(name)) throw InputError(a.labels, "frame", "'" + name + "'", "no such frame in " + a.frames);
  }
  for (const auto& f : frames) {
    if (!labels.count(f.name)) {
      throw InputError(a.labels, "frame", "'" + f.name + "'",
                       "frame in " + a.frames + " without a label (a row '" + f.name + ",,,none' if it shows no handle)");
    }
  }
  if (!(a.radius_px > 0 && a.radius_px < 1000)) {
    throw InputError("command line", "--match-radius-px", fmt::format("{}", a.radius_px), "need 0 < radius < 1000 px");
  }
  if (a.joints.empty() && a.camera_pose.empty() && !a.auto_level) {
    throw InputError("command line", "--joints/--camera-pose/--auto-level", "", "the frames need their camera pose: give one of them");
  }
  const std::optional<Eigen::Isometry3d> X_BC_given = given_camera_pose(a.joints, a.camera_pose);
  std::optional<robot_model::CameraIntrinsics> K_given;
  if (!a.intrinsics.empty()) K_given = perception::parse_intrinsics(a.intrinsics);
  perception::DetectorParams params;
  if (!a.params.empty()) params = perception::load_detector_params(a.params);
  const ensemble::StackedEnsemble model = load_model_or_default(a.model == "default" ? "" : a.model, false, 2);
  params = scenarios::detector_params_for(model, params);
  const perception::HandleDetector detector(params);

  const fs::path out = a.out;
  fs::create_directories(out);
  const std::string pose_args = !a.joints.empty()        ? "--joints " + shell_quote(a.joints)
                                : !a.camera_pose.empty() ? "--camera-pose " + shell_quote(a.camera_pose)
                                                         : std::string("--auto-level");
  Totals t;
  nlohmann::json frame_list = nlohmann::json::array();
  std::ostringstream csv;
  csv << "frame,labels,candidates,accepted,correct,fp,wrong_type,found,misses,out_of_envelope,triage,notes\n";
  std::string first_error;
  for (const auto& f : frames) {
    const scenarios::FrameLabels& fl = labels.at(f.name);
    ++t.frames;
    t.none_frames += fl.no_handle;
    t.labels += static_cast<int>(fl.handles.size());
    try {
      robot_model::CameraIntrinsics K;
      const perception::LoadedCloud loaded = perception::load_depth_frame(f, K_given, a.depth_scale, &K);
      const Eigen::Isometry3d X_BC = X_BC_given ? *X_BC_given : perception::auto_level(*loaded.cloud_C, f.depth.string());
      const perception::Detection det = detector.detect(*loaded.cloud_C, X_BC, K);
      const std::vector<ensemble::Decision> decisions = scenarios::classify_candidates(model, det, params);
      const scenarios::LabelScore s = scenarios::score_against_labels(det, decisions, X_BC, K, fl, a.radius_px);
      std::vector<perception::CandidateMark> marks;
      nlohmann::json cls = nlohmann::json::array();
      for (std::size_t i = 0; i < decisions.size(); ++i) {
        const auto& d = decisions[i];
        const bool fp = std::find(s.fp_candidates.begin(), s.fp_candidates.end(), static_cast<int>(i)) != s.fp_candidates.end();
        const cv::Scalar colour = fp ? cv::Scalar(0, 0, 255)
                                  : d.is_handle() ? cv::Scalar(60, 220, 60)
                                  : !d.out_of_envelope.empty() ? cv::Scalar(255, 0, 255)
                                  : !d.accepted ? cv::Scalar(0, 220, 255) : cv::Scalar(150, 150, 150);
        marks.push_back({colour, fp ? d.label() + " FALSE POSITIVE" : d.label()});
        nlohmann::json c = {{"index", i}, {"type", d.type}, {"label", d.label()}, {"accepted", d.accepted},
                            {"handle", d.is_handle()}, {"margin", d.margin}, {"false_positive", fp}};
        if (s.candidate_px[i]) c["pixel"] = {s.candidate_px[i]->x(), s.candidate_px[i]->y()};
        if (!d.veto.empty()) c["veto"] = d.veto;
        if (!d.out_of_envelope.empty()) c["out_of_envelope"] = d.out_of_envelope;
        cls.push_back(c);
      }
      nlohmann::json jl = nlohmann::json::array();
      for (std::size_t h = 0; h < fl.handles.size(); ++h) {
        const auto& l = fl.handles[h];
        const auto it = std::find(s.missed_labels.begin(), s.missed_labels.end(), static_cast<int>(h));
        nlohmann::json x = {{"index", h}, {"pixel", {l.u_px, l.v_px}}, {"type", l.type}, {"line", l.line},
                            {"found", it == s.missed_labels.end()}};
        if (it != s.missed_labels.end()) x["miss_cause"] = s.miss_causes[it - s.missed_labels.begin()];
        jl.push_back(x);
      }
      const fs::path frame_dir = out / "frames" / f.name;
      const nlohmann::json extra = {{"source", f.depth.string()}, {"classification", cls}, {"model", a.model},
                                    {"labels", {{"no_handle", fl.no_handle}, {"handles", jl}}}};
      perception::write_detection(frame_dir, *loaded.cloud_C, det, X_BC, loaded.has_colour, extra, &marks);
      const cv::Mat overlay = labelled_overlay(*loaded.cloud_C, det, loaded.has_colour, marks, fl, s, a.radius_px);
      write_image_atomically(frame_dir / "labels_overlay.png", overlay);
      // Triage: a folder per false positive and per miss, with what a person needs to look.
      const std::string reproduce = fmt::format(
          "doorsim detect --depth {} --intrinsics \"{} {} {} {}\" --depth-scale {} {}{} --model {} --out OUT\n",
          shell_quote(f.depth.string()), K.fx, K.fy, K.cx, K.cy, a.depth_scale, pose_args,
          a.params.empty() ? "" : " --params " + shell_quote(a.params), shell_quote(a.model));
      std::vector<std::string> triage;
      for (std::size_t k = 0; k < s.fp_candidates.size(); ++k) {
        const int c = s.fp_candidates[k];
        const std::string rel = fmt::format("triage/{}_fp{}", f.name, k);
        write_image_atomically(out / rel / "overlay.png", overlay);
        if (!det.candidates[c].shadow_image.empty()) {
          write_image_atomically(out / rel / "shadow.png", det.candidates[c].shadow_image);
        }
        write_text_atomically(out / rel / "candidate.json",
                              nlohmann::json({{"frame", f.name}, {"candidate", cls[c]},
                                              {"p_BG", {det.candidates[c].p_BG.x(), det.candidates[c].p_BG.y(), det.candidates[c].p_BG.z()}},
                                              {"labels", jl}}).dump(2) + "\n");
        write_text_atomically(out / rel / "reproduce.txt", reproduce);
        triage.push_back(rel);
      }
      for (std::size_t k = 0; k < s.missed_labels.size(); ++k) {
        const std::string rel = fmt::format("triage/{}_miss{}", f.name, k);
        write_image_atomically(out / rel / "overlay.png", overlay);
        nlohmann::json near = nlohmann::json::array();  // the candidates within the radius, with their answers
        const auto& l = fl.handles[s.missed_labels[k]];
        for (std::size_t c = 0; c < s.candidate_px.size(); ++c) {
          if (!s.candidate_px[c] || (*s.candidate_px[c] - Eigen::Vector2d(l.u_px, l.v_px)).norm() > a.radius_px) continue;
          near.push_back(cls[c]);
          // Candidates that are never classified (of no handle's size, out of envelope) have none.
          if (!det.candidates[c].shadow_image.empty()) {
            write_image_atomically(out / rel / fmt::format("shadow_{:02d}.png", c), det.candidates[c].shadow_image);
          }
        }
        write_text_atomically(out / rel / "label.json",
                              nlohmann::json({{"frame", f.name}, {"label", jl[s.missed_labels[k]]},
                                              {"cause", s.miss_causes[k]}, {"candidates_within_radius", near}}).dump(2) + "\n");
        write_text_atomically(out / rel / "reproduce.txt", reproduce);
        triage.push_back(rel);
      }
      t.candidates += static_cast<int>(det.candidates.size());
      t.accepted += s.accepted;
      t.correct += s.correct;
      t.fp += s.fp;
      t.frames_with_fp += s.fp > 0;
      t.wrong_type += s.wrong_type;
      t.found += s.found;
      t.out_of_envelope += s.out_of_envelope;
      for (const auto& c : s.miss_causes) t.misses_by_cause[c]++;
      std::string notes, triage_cell;
      for (const auto& n : det.notes) notes += (notes.empty() ? "" : "; ") + n;
      for (const auto& r : triage) triage_cell += (triage_cell.empty() ? "" : ";") + r;
      csv << fmt::format("{},{},{},{},{},{},{},{},{},{},{},\"{}\"\n", f.name, fl.no_handle ? "none" : std::to_string(fl.handles.size()),
                         det.candidates.size(), s.accepted, s.correct, s.fp, s.wrong_type, s.found, s.missed_labels.size(),
                         s.out_of_envelope, triage_cell, notes);
      frame_list.push_back({{"frame", f.name}, {"no_handle", fl.no_handle}, {"labels", jl}, {"candidates", det.candidates.size()},
                            {"accepted", s.accepted}, {"correct", s.correct}, {"false_positives", s.fp},
                            {"wrong_type", s.wrong_type}, {"found", s.found}, {"out_of_envelope", s.out_of_envelope},
                            {"triage", triage}});
      std::cout << fmt::format("  {}: {} candidate(s), {} accepted ({} false positive), {} of {} label(s) found{}\n", f.name,
                               det.candidates.size(), s.accepted, s.fp, s.found, fl.handles.size(),
                               fl.no_handle ? " (no-handle frame)" : "");
    } catch (const InputError& e) {
      ++t.failed;
      if (first_error.empty()) first_error = e.what();
      // A frame that could not be read counts its labels as missed: nothing was found there.
      t.misses_by_cause["frame unreadable"] += static_cast<int>(fl.handles.size());
      csv << fmt::format("{},{},,,,,,,,,,\"error: {}\"\n", f.name, fl.no_handle ? "none" : std::to_string(fl.handles.size()), e.what());
      frame_list.push_back({{"frame", f.name}, {"error", e.what()}});
      std::cout << fmt::format("  {}: {}\n", f.name, e.what());
    }
  }
  const nlohmann::json report = {
      {"format", "doorsim.evaluate/1"},
      {"frames_dir", a.frames},
      {"labels_file", a.labels},
      {"model", a.model},
      {"match_radius_px", a.radius_px},
      {"frames", t.frames},
      {"no_handle_frames", t.none_frames},
      {"failed_frames", t.failed},
      {"candidates", t.candidates},
      {"accepted", t.accepted},
      {"false_positives", t.fp},
      {"frames_with_false_positive", t.frames_with_fp},
      {"wrong_type", t.wrong_type},
      {"out_of_envelope", t.out_of_envelope},
      {"labelled_handles", t.labels},
      {"found", t.found},
      {"misses_by_cause", t.misses_by_cause},
      {"precision", rate_json(t.correct, t.accepted)},
      {"recall", rate_json(t.found, t.labels)},
      {"frame_results", frame_list}};
  write_text_atomically(out / "evaluate.json", report.dump(2) + "\n");
  write_text_atomically(out / "frames.csv", csv.str());
  std::ostringstream md;
  md << fmt::format("# doorsim evaluate: {} frames of `{}` against `{}`\n\n", t.frames, a.frames, a.labels);
  md << fmt::format("Model `{}`; an accepted answer matches a label when its grasp point, projected into the depth image, is "
                    "within {:.0f} px of it. Intervals: two-sided 95% Clopper–Pearson.\n\n",
                    a.model, a.radius_px);
  md << "| measure | value |\n|---|---|\n";
  md << fmt::format("| precision of accepted answers (on a labelled handle / accepted) | {} |\n", rate_text(t.correct, t.accepted));
  md << fmt::format("| recall of labelled handles (found / labelled) | {} |\n", rate_text(t.found, t.labels));
  md << fmt::format("| false positives (frames with one) | {} ({}) |\n", t.fp, t.frames_with_fp);
  md << fmt::format("| wrong type (on a handle, other type) | {} |\n", t.wrong_type);
  md << fmt::format("| out of envelope (never accepted) | {} of {} candidates |\n", t.out_of_envelope, t.candidates);
  md << fmt::format("| frames (labelled \"none\"; unreadable) | {} ({}; {}) |\n", t.frames, t.none_frames, t.failed);
  md << "\n## Misses by cause\n\n| cause | handles |\n|---|---|\n";
  for (const auto& [c, k] : t.misses_by_cause) md << fmt::format("| {} | {} |\n", c, k);
  write_text_atomically(out / "summary.md", md.str());
  std::cout << fmt::format("precision {}\nrecall    {}\n{} false positive(s) in {} frame(s); {} out of envelope; "
                           "triage in {}/triage, summary in {}\n",
                           rate_text(t.correct, t.accepted), rate_text(t.found, t.labels), t.fp, t.frames_with_fp,
                           t.out_of_envelope, a.out, (out / "summary.md").string());
  if (t.failed > 0) {
    throw InputError(a.frames, "--frames", "", fmt::format("{} of {} frame(s) failed, first: {} (see frames.csv)", t.failed,
                                                            t.frames, first_error));
  }
  return 0;
}

}  // namespace

void add_evaluate_command(CLI::App& app, Runner& run) {
  auto a = std::make_shared<EvaluateArgs>();
  CLI::App* cmd = app.add_subcommand(
      "evaluate", "Score your own recorded frames against hand labels: precision of accepted answers, recall of "
                  "labelled handles (Clopper-Pearson 95%), a triage folder per false positive and per miss");
  cmd->add_option("--frames", a->frames, "Folder of frames, as detect --frames reads it (DIR/*/depth.png or DIR/*.png)")->required();
  cmd->add_option("--labels", a->labels, "Hand labels CSV: frame,u_px,v_px,type (type 1, 2 or none; docs/FORMATS.md)")->required();
  cmd->add_option("--model", a->model, "Ensemble file (\"default\": the default ensemble)")->capture_default_str();
  cmd->add_option("--intrinsics", a->intrinsics, "\"fx fy cx cy\" (px) or a camera_info YAML (else FRAME/camera_info.yaml)");
  cmd->add_option("--depth-scale", a->depth_scale, "Metres per depth unit")->capture_default_str();
  auto* joints = cmd->add_option("--joints", a->joints, "REEM joints \"torso_1 torso_2 head_1 head_2\" in deg");
  auto* pose = cmd->add_option("--camera-pose", a->camera_pose, "Camera in the base frame \"x y z roll pitch yaw\" (m, deg)");
  auto* level = cmd->add_flag("--auto-level", a->auto_level, "Estimate the camera height and tilt from the floor, per frame");
  joints->excludes(pose)->excludes(level);
  pose->excludes(level);
  cmd->add_option("--params", a->params, "Detector parameters YAML");
  cmd->add_option("--match-radius-px", a->radius_px, "An accepted answer matches a label within this many pixels")
      ->capture_default_str();
  cmd->add_option("--out", a->out, "Output folder")->required();
  cmd->callback([&run, a] { run = [a] { return run_evaluate(*a); }; });
}

}  // namespace doorsim::tools
