// doorsim detect: run the handle detector on a real cloud (PCD) or on a rendered sensor frame.
#include <fmt/format.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <sstream>
#include <optional>

#include "cli_values.h"
#include "commands.h"
#include "doorsim/core/csv_field.h"
#include "doorsim/core/input_error.h"
#include "doorsim/perception/cloud_io.h"
#include "doorsim/perception/depth_image_io.h"
#include "doorsim/perception/frame_folder.h"
#include "doorsim/core/atomic_write.h"
#include "doorsim/perception/detection_io.h"
#include "doorsim/scenes/catalog.h"
#include "doorsim/sim/frame_io.h"
#include "doorsim/scenarios/classify_candidates.h"
#include "doorsim/scenarios/truth_match.h"
#include "doorsim/scenarios/view_perturbation.h"
#include "default_ensemble.h"
#include "view_render.h"

namespace doorsim::tools {
namespace {

struct DetectArgs {
  std::string depth, intrinsics, rgb, frames;
  double depth_scale = 0.001;
  std::string cloud, joints, camera_pose, scene, approach, base, head, sensor = "xtion", params, band, out, extrinsics_error;
  std::string model, door_opening;
  bool auto_level = false, look_at_door = false, extra_images = false;
  std::uint64_t seed = 0;
};

// With --model: the ensemble's decision per candidate, for candidates.json, the overlay and stdout.
struct Classified {
  std::vector<ensemble::Decision> decisions;
  std::vector<perception::CandidateMark> marks;
  nlohmann::json json;
};

Classified classify(const ensemble::StackedEnsemble& e, const perception::Detection& det,
                    const perception::DetectorParams& params, const std::optional<perception::DoorOpening>& opening) {
  Classified c;
  c.decisions = scenarios::classify_candidates(e, det, params, opening ? &*opening : nullptr);
  c.json = nlohmann::json::array();
  for (std::size_t i = 0; i < c.decisions.size(); ++i) {
    const auto& d = c.decisions[i];
    // Accepted handles green, "unsure" yellow, out of envelope magenta, Type 0 grey.
    const cv::Scalar colour = d.is_handle()                   ? cv::Scalar(60, 220, 60)
                              : !d.out_of_envelope.empty() ? cv::Scalar(255, 0, 255)
                              : !d.accepted                ? cv::Scalar(0, 220, 255)
                                                           : cv::Scalar(150, 150, 150);
    c.marks.push_back({colour, d.label()});
    c.json.push_back({{"index", i}, {"type", d.type}, {"label", d.label()}, {"accepted", d.accepted},
                      {"handle", d.is_handle()}, {"margin", d.margin},
                      {"outputs", {d.outputs[0], d.outputs[1], d.outputs[2]}}});
    if (!d.veto.empty()) c.json.back()["veto"] = d.veto;
    if (!d.out_of_envelope.empty()) c.json.back()["out_of_envelope"] = d.out_of_envelope;
  }
  return c;
}

void print_detection(const perception::Detection& det, const Eigen::Isometry3d* X_WB, const Classified* cls = nullptr) {
  for (const auto& n : det.notes) std::cout << "  note: " << n << "\n";
  if (det.plane.found) {
    const auto& c = det.plane.coefficients_B;
    std::cout << fmt::format("  door plane in B: {:.3f} x + {:.3f} y + {:.3f} z + {:.3f} = 0 ({} voxels)\n", c[0],
                             c[1], c[2], c[3], det.plane.inliers);
  }
  std::cout << fmt::format("  {} candidate(s) in {:.1f} ms\n", det.candidates.size(), det.times.total);
  for (std::size_t i = 0; i < det.candidates.size(); ++i) {
    const auto& c = det.candidates[i];
    std::cout << fmt::format("  #{} {:<8} p_BG = ({:.3f}, {:.3f}, {:.3f}) m, side {}", i, perception::to_string(c.kind),
                             c.p_BG.x(), c.p_BG.y(), c.p_BG.z(), perception::to_string(c.side));
    if (cls) {
      const auto& d = cls->decisions[i];
      std::cout << fmt::format(", {} (margin {:.2f}{})", d.label(), d.margin,
                               d.type == 0 ? "" : (d.accepted ? ", accepted" : ", rejected"));
    }
    if (X_WB) {
      const Eigen::Vector3d p_WG = *X_WB * c.p_BG;
      std::cout << fmt::format(", p_WG = ({:.3f}, {:.3f}, {:.3f}) m", p_WG.x(), p_WG.y(), p_WG.z());
    }
    if (!c.out_of_envelope.empty()) std::cout << ", OUT OF ENVELOPE: " << c.out_of_envelope;
    std::cout << "\n";
  }
}

struct FrameRow {
  int candidates = 0;
  int out_of_envelope = 0;
  std::optional<int> accepted;
  std::vector<std::string> notes;
};

// --frames DIR: every frame through the depth-image path, one output folder each, summary.csv.
// A frame that cannot be read (or levelled) is a row with its error; the run then exits 2.
template <typename DetectOne>
int detect_frames(const DetectArgs& a, const std::optional<robot_model::CameraIntrinsics>& K_given,
                  const DetectOne& detect_one) {
  namespace fs = std::filesystem;
  const fs::path dir = a.frames;
  const std::vector<perception::DepthFrameFiles> items = perception::list_depth_frames(dir);
  const fs::path out = a.out;
  fs::create_directories(out);
  std::ostringstream csv;
  csv << "frame,candidates,accepted,out_of_envelope,notes\n";
  int failed = 0;
  std::string first_error;
  for (const auto& it : items) {
    std::string cells;
    try {
      robot_model::CameraIntrinsics used;
      const auto loaded = perception::load_depth_frame(it, K_given, a.depth_scale, &used);
      const FrameRow row = detect_one(loaded, it.depth.string(), used, out / it.name);
      std::string notes;
      for (const auto& n : row.notes) notes += (notes.empty() ? "" : "; ") + n;
      cells = fmt::format("{},{},{},{}", row.candidates, row.accepted ? std::to_string(*row.accepted) : "",
                          row.out_of_envelope, csv_field(notes));
    } catch (const InputError& e) {
      ++failed;
      if (first_error.empty()) first_error = e.what();
      std::cout << fmt::format("  frame {}: {}\n", it.name, e.what());
      cells = ",,," + csv_field(std::string("error: ") + e.what());
    }
    csv << csv_field(it.name) << "," << cells << "\n";
  }
  write_text_atomically(out / "summary.csv", csv.str());
  std::cout << fmt::format("{} frame(s) from {} into {}/ ({} failed), summary in {}\n", items.size(), a.frames,
                           a.out, failed, (out / "summary.csv").string());
  if (failed > 0) {
    throw InputError(a.frames, "--frames", "", fmt::format("{} of {} frame(s) failed, first: {} (see summary.csv)",
                                                            failed, items.size(), first_error));
  }
  return 0;
}

}  // namespace

void add_detect_command(CLI::App& app, Runner& run) {
  auto a = std::make_shared<DetectArgs>();
  CLI::App* cmd = app.add_subcommand(
      "detect", "Run the handle detector on a PCD cloud (--cloud) or on a rendered sensor frame (--scene): "
                "candidates.json, overlay.png, shadow_NN.png");
  auto* cloud = cmd->add_option("--cloud", a->cloud, "Organized or unorganized PCD file, points in the camera frame");
  auto* scene = cmd->add_option("--scene", a->scene, "Catalog scene or scene spec YAML to render and detect in");
  auto* depth = cmd->add_option("--depth", a->depth,
                                "16-bit depth PNG (0 = no return; metres = value x --depth-scale), with --intrinsics");
  auto* frames = cmd->add_option("--frames", a->frames,
                                 "Folder of frames: DIR/*/depth.png (as `render` writes them; rgb.png and "
                                 "camera_info.yaml beside it are used) or DIR/*.png; one output folder per frame "
                                 "and --out/summary.csv");
  cmd->add_option("--intrinsics", a->intrinsics,
                  "With --depth/--frames: \"fx fy cx cy\" (px) or a ROS camera_info YAML (image_width, "
                  "image_height, camera_matrix.data or K)");
  cmd->add_option("--rgb", a->rgb, "With --depth: colour image of the same size (for the overlay)");
  cmd->add_option("--depth-scale", a->depth_scale, "With --depth/--frames: metres per depth unit")->capture_default_str();
  cloud->excludes(scene)->excludes(depth)->excludes(frames);
  scene->excludes(cloud)->excludes(depth)->excludes(frames);
  depth->excludes(frames);
  auto* joints = cmd->add_option("--joints", a->joints,
                                 "With --cloud/--depth/--frames: REEM joints \"torso_1 torso_2 head_1 head_2\" in deg (camera pose "
                                 "through robot_model)");
  auto* pose = cmd->add_option("--camera-pose", a->camera_pose,
                               "With --cloud/--depth/--frames: camera in the base frame \"x y z roll pitch yaw\" (m, deg; body axes "
                               "x forward, y left, z up)");
  auto* level = cmd->add_flag("--auto-level", a->auto_level,
                              "With --cloud/--depth/--frames: estimate the camera height and tilt from the floor in the cloud");
  joints->excludes(pose)->excludes(level);
  pose->excludes(level);
  auto* approach = cmd->add_option("--approach", a->approach, "With --scene: \"distance_m lateral_m yaw_deg\"");
  auto* base = cmd->add_option("--base", a->base, "With --scene: base pose in W \"x_m y_m yaw_deg\"");
  approach->excludes(base);
  auto* head = cmd->add_option("--head", a->head, "With --scene: head \"pan_deg tilt_deg\" (default: look at the handle)");
  auto* lad = cmd->add_flag("--look-at-door", a->look_at_door, "With --scene: aim the head at the door centre");
  head->excludes(lad);
  cmd->add_option("--extrinsics-error", a->extrinsics_error,
                  "With --scene: camera calibration error \"roll_deg pitch_deg yaw_deg x_m y_m z_m\" (about and along "
                  "the optical frame C): the detector gets X_BC_true * X_err, as `doorsim run` does per view");
  cmd->add_option("--sensor", a->sensor, "With --scene: sensor profile (xtion, kinect_v1, ideal, FILE.yaml)")
      ->capture_default_str();
  cmd->add_option("--seed", a->seed, "With --scene: sensor noise seed")->capture_default_str();
  cmd->add_option("--params", a->params, "Detector parameters YAML (defaults: perception/detector_params.h)");
  cmd->add_option("--height-band", a->band, "Height band \"min_m max_m\" (default 0.70 1.10)");
  cmd->add_flag("--extra-images", a->extra_images, "Also write the depth-height and hole images");
  cmd->add_option("--model", a->model,
                  "Classify every candidate with this ensemble file (\"default\": the default ensemble): type, "
                  "outputs and decision in candidates.json, the overlay coloured by decision");
  cmd->add_option("--door-opening", a->door_opening,
                  "With --model: the door opening from the map, in the base frame, \"x_m y_m width_m across_yaw_deg\" "
                  "(its centre, its width, the direction across it: 90 for a door straight ahead); handle answers "
                  "more than door_opening_tolerance_m beyond it become \"unsure\", as `doorsim run` checks each view");
  cmd->add_option("--out", a->out, "Output folder")->required();
  cmd->callback([&run, a] {
    run = [a] {
      if (a->cloud.empty() && a->scene.empty() && a->depth.empty() && a->frames.empty()) {
        throw InputError("command line", "--cloud/--depth/--frames/--scene", "",
                         "give a cloud or depth image(s) to read or a scene to render");
      }
      perception::DetectorParams params;
      if (!a->params.empty()) params = perception::load_detector_params(a->params);
      if (!a->band.empty()) {
        const auto b = parse_numbers("--height-band", a->band, 2);
        if (!(b[0] >= 0 && b[1] > b[0] && b[1] < 3)) {
          throw InputError("command line", "--height-band", "'" + a->band + "'", "need 0 <= min < max < 3 m");
        }
        params.min_height_m = b[0];
        params.max_height_m = b[1];
        // The user said where the handles are: the envelope's height band follows.
        params.envelope_min_height_m = b[0];
        params.envelope_max_height_m = b[1];
      }
      params.extra_images = params.extra_images || a->extra_images;
      std::optional<ensemble::StackedEnsemble> model;
      if (!a->model.empty()) model = load_model_or_default(a->model == "default" ? "" : a->model, false, 2);
      if (model) params = scenarios::detector_params_for(*model, params);
      const perception::HandleDetector detector(params);
      std::optional<perception::DoorOpening> opening;
      if (!a->door_opening.empty()) {
        if (a->model.empty()) throw InputError("command line", "--door-opening", "'" + a->door_opening + "'", "only with --model");
        const auto o = parse_numbers("--door-opening", a->door_opening, 4);
        if (!(o[2] > 0.0 && o[2] <= 5.0)) {
          throw InputError("command line", "--door-opening", "'" + a->door_opening + "'", "the width must be in (0, 5] m");
        }
        opening = perception::door_opening_from(o[0], o[1], o[2], o[3]);
      }
      const auto classified = [&](const perception::Detection& det) -> std::optional<Classified> {
        if (!model) return std::nullopt;
        return classify(*model, det, params, opening);
      };

      const bool real = !a->cloud.empty() || !a->depth.empty() || !a->frames.empty();
      if (real) {
        if (!a->approach.empty() || !a->base.empty() || !a->head.empty() || a->look_at_door || !a->extrinsics_error.empty()) {
          throw InputError("command line", "--approach/--base/--head/--extrinsics-error", "", "only with --scene");
        }
        if (a->joints.empty() && a->camera_pose.empty() && !a->auto_level) {
          throw InputError("command line", "--joints/--camera-pose/--auto-level", "",
                           "a cloud needs its camera pose: give one of them");
        }
        if (a->cloud.empty() && a->intrinsics.empty() && a->frames.empty()) {
          throw InputError("command line", "--intrinsics", "", "a depth image needs its intrinsics (\"fx fy cx cy\" or a camera_info YAML)");
        }
        if (!a->cloud.empty() && (!a->intrinsics.empty() || !a->rgb.empty())) {
          throw InputError("command line", "--intrinsics/--rgb", "", "only with --depth or --frames");
        }
        if (!a->rgb.empty() && a->depth.empty()) {
          throw InputError("command line", "--rgb", a->rgb, "only with --depth (--frames takes FRAME/rgb.png)");
        }
        // The camera pose, from the joints or the pose given, else from the floor.
        const std::optional<Eigen::Isometry3d> X_BC_given = given_camera_pose(a->joints, a->camera_pose);
        std::optional<robot_model::CameraIntrinsics> K_given;
        if (!a->intrinsics.empty()) K_given = perception::parse_intrinsics(a->intrinsics);
        const auto detect_one = [&](const perception::LoadedCloud& loaded, const std::string& source,
                                    const std::optional<robot_model::CameraIntrinsics>& K,
                                    const std::filesystem::path& out) -> FrameRow {
          const Eigen::Isometry3d X_BC = X_BC_given ? *X_BC_given : perception::auto_level(*loaded.cloud_C, source);
          const perception::Detection det = detector.detect(*loaded.cloud_C, X_BC, K);
          const auto cls = classified(det);
          nlohmann::json extra = {{"source", source}};
          if (cls) extra["classification"] = cls->json, extra["model"] = a->model;
          perception::write_detection(out, *loaded.cloud_C, det, X_BC, loaded.has_colour, extra,
                                      cls ? &cls->marks : nullptr);
          std::cout << fmt::format("detected in {} ({}x{}, {}) into {}/\n", source, loaded.cloud_C->width,
                                   loaded.cloud_C->height, loaded.organized ? "organized" : "unorganized", out.string());
          const Eigen::Vector3d p = X_BC.translation();
          std::cout << fmt::format("  camera in B at ({:.3f}, {:.3f}, {:.3f}) m\n", p.x(), p.y(), p.z());
          print_detection(det, nullptr, cls ? &*cls : nullptr);
          FrameRow row;
          row.candidates = static_cast<int>(det.candidates.size());
          row.out_of_envelope = static_cast<int>(std::count_if(det.candidates.begin(), det.candidates.end(),
                                                               [](const perception::Candidate& c) { return !c.out_of_envelope.empty(); }));
          if (cls) {
            row.accepted = static_cast<int>(std::count_if(cls->decisions.begin(), cls->decisions.end(),
                                                          [](const ensemble::Decision& d) { return d.is_handle(); }));
          }
          row.notes = det.notes;
          return row;
        };
        if (!a->cloud.empty()) {
          detect_one(perception::load_pcd(a->cloud), a->cloud, std::nullopt, a->out);
          return 0;
        }
        if (!a->depth.empty()) {
          robot_model::CameraIntrinsics K;
          const auto loaded = perception::load_depth_image(
              a->depth, *K_given, a->depth_scale,
              a->rgb.empty() ? std::nullopt : std::optional<std::filesystem::path>(a->rgb), a->intrinsics, &K);
          detect_one(loaded, a->depth, K, a->out);
          return 0;
        }
        return detect_frames(*a, K_given, detect_one);
      }

      if (!a->joints.empty() || !a->camera_pose.empty() || a->auto_level) {
        throw InputError("command line", "--joints/--camera-pose/--auto-level", "", "only with --cloud, --depth or --frames");
      }
      const scenes::SceneSpec spec = scenes::resolve_scene(a->scene);
      const sim::SensorProfile sensor = sim::load_sensor_profile(a->sensor);
      sim::ViewRequest view;
      view.X_WB = !a->base.empty() ? parse_base("--base", a->base)
                                   : robot_model::base_pose(parse_approach(
                                         "--approach", a->approach.empty() ? "1.0 0 0" : a->approach));
      if (!a->head.empty()) {
        view.aim = sim::HeadAim::kJoints;
        parse_head("--head", a->head, view.joints);
      } else {
        view.aim = a->look_at_door ? sim::HeadAim::kLookAtDoorCentre : sim::HeadAim::kLookAtHandle;
      }
      view.with_rgb = true;
      view.sensor_seed = a->seed;
      scenarios::CalibrationError calibration;
      if (!a->extrinsics_error.empty()) {
        const auto e = parse_numbers("--extrinsics-error", a->extrinsics_error, 6);
        calibration = {e[0], e[1], e[2], e[3], e[4], e[5]};
      }
      const sim::Frame frame = render_view(spec, view, sensor);
      // What the robot believes its camera pose is; candidates come out in B through it.
      const Eigen::Isometry3d X_BC_nominal = frame.X_BC * calibration.X_err();
      const perception::Detection det = detector.detect(*frame.cloud_C, X_BC_nominal, frame.intrinsics);
      const nlohmann::json truth = scenarios::to_json(scenarios::match_to_truth(det, frame), det, frame);
      const auto cls = classified(det);
      nlohmann::json extra = {{"source", spec.name}, {"truth", truth}};
      if (!calibration.is_zero()) extra["extrinsics_error"] = calibration.text();
      if (cls) extra["classification"] = cls->json, extra["model"] = a->model;
      sim::write_frame(a->out, frame);
      perception::write_detection(a->out, *frame.cloud_C, det, X_BC_nominal, true, extra, cls ? &cls->marks : nullptr);
      std::cout << fmt::format("rendered {} ({} sensor, seed {}) and detected into {}/\n", spec.name, frame.sensor,
                               frame.sensor_seed, a->out);
      print_frame_summary(std::cout, frame);
      print_detection(det, &frame.X_WB, cls ? &*cls : nullptr);
      for (const auto& m : truth["candidates"]) {
        const double d = m["distance_m"].get<double>();
        std::cout << fmt::format("  #{}: {} ({})\n", m["index"].get<int>(), m["hit"].get<std::string>(),
                                 d < 0 ? std::string("the scene has no handle")
                                       : fmt::format("{:.3f} m from the nearest handle", d));
      }
      return 0;
    };
  });
}

}  // namespace doorsim::tools
