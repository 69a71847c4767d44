#pragma once
// Scenario suites (YAML, scenarios/suites/*.yaml): what a robotics team writes to run the whole
// chain headless. A suite names its seed, sensor profile, model and scenarios; a scenario names a
// catalog scene (or a scene file, or inlines a spec), the robot's approach as fixed poses or a
// sweep, the head aim, repeats per pose (fresh sensor seeds) and its gates. The suite expands into
// an ordered list of views, deterministic from the suite seed.
//
//   suite: smoke
//   seed: 7
//   sensor: xtion                 # a profile name or file
//   model: default                # the default ensemble, or an ensemble file
//   defaults: {approach: ..., head: look_at_handle, repeats: 1, gates: {...}}
//   gates: {max_fp_rate: 0.01}    # over all views of the suite
//   head_prior: {along_m: 0.10, height_m: 0.05}        # door_prior's aim error (defaults shown)
//   extrinsics_error: {angle_deg: 0.5, offset_m: 0.005} # camera calibration error (defaults; 0: none)
//   scenarios:
//     - name: oak_lever_matte     # default: the scene's name
//       scene: oak_lever_matte    # catalog name or scene YAML; or `spec: {...}` inline;
//                                 # or `scenes: [a, b, ...]` for one scenario per scene;
//                                 # or `generated: {config: default, seeds: [first, last]}` for
//                                 # one scenario per generated scene (scenes/generators/)
//       approach:
//         sweep: {distance_m: [0.7, 1.5, 5], lateral_m: [-0.3, 0.3, 3], yaw_deg: [-40, 40, 5]}
//         # [from, to, count]; or poses: [[distance_m, lateral_m, yaw_deg], ...]; or
//         # random: {count: 20, distance_m: [0.7, 1.5], lateral_m: [-0.3, 0.3], yaw_deg: [-40, 40]}
//         # (uniform draws from the suite seed and the scenario's name)
//       head: door_prior          # (default) look_at_handle, look_at_door, or [pan_deg, tilt_deg]
//       repeats: 2
//       gates: {max_fp_rate: 0.05, min_recall: 0.9, min_recall_lower_bound: 0.8,
//               max_grasp_error_m: {median: 0.02, p95: 0.05},
//               max_wrong_type_rate: 0.02, min_side_accuracy: 0.95,
//               by_kind: {knob: {min_recall: 0.9}}, by_finish: {chrome: {min_recall_lower_bound: 0.7}}}
//
// Head aim. `door_prior` (the default) is what a robot can do: it knows the door from its map, not
// the handle. The aim point is the door leaf's centre along its width at 1.0 m (a wall without a
// door: W (0, 0, 1.0)), moved per view by an error drawn uniformly in ±head_prior.along_m along
// the leaf's face (W y for a closed door) and ±head_prior.height_m in height, from an engine seeded
// by the view's sensor seed; pan/tilt are solved to it by robot_model::look_at. `look_at_handle`
// aims at the first handle's true grasp point (an oracle: for tests of the detector alone).
//
// Camera calibration error. The frame is rendered from the true camera pose X_BC; the detector is
// given the nominal one, X_BC_nominal = X_BC_true · X_err, where X_err's roll, pitch and yaw (about
// C's x, y, z) are each drawn uniformly in ±extrinsics_error.angle_deg and its translation's x, y, z
// each uniformly in ±extrinsics_error.offset_m, per view, from the view's sensor seed.
// Both keys are suite-level only; each field 0–0.5 (degrees or metres); 0 turns that error off.
//
// Gates. Every limit is optional; a scenario's gates add to (and override) the defaults'. min_recall
// compares the point estimate, min_recall_lower_bound the one-sided 95% Clopper–Pearson lower bound
// of recall. by_kind maps a handle fixture kind (a handle kind of scenes::fixture_kinds(): knob,
// lever, pull_bar, ...) and by_finish a material (matte, painted, brushed, chrome) to
// {min_recall, min_recall_lower_bound} over the handles of that kind or finish in the group's
// views; a named kind or finish with no handle in view fails its gate (recall is undefined). Any
// other key, kind or finish is an InputError.
#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "doorsim/perception/detector_params.h"
#include "doorsim/robot_model/base_pose.h"
#include "doorsim/scenes/scene_spec.h"
#include "doorsim/sim/frame_source.h"

namespace doorsim::scenarios {

/// Gates over the handles of one kind or finish (Gates::by_kind, Gates::by_finish).
struct HandleGates {
  std::optional<double> min_recall;              ///< found / in view, point estimate
  std::optional<double> min_recall_lower_bound;  ///< its one-sided 95% Clopper–Pearson lower bound
  bool any() const { return min_recall || min_recall_lower_bound; }
};

/// Gate limits; an unset one is not checked.
struct Gates {
  std::optional<double> max_fp_rate;          ///< views with a false positive / views (Clopper–Pearson upper bound)
  std::optional<double> min_recall;           ///< handles found / handles in view
  std::optional<double> max_grasp_median_m;   ///< grasp point error of found handles, median
  std::optional<double> max_grasp_p95_m;      ///< and 95th percentile
  std::optional<double> max_wrong_type_rate;  ///< wrong-type detections / accepted detections on a handle
  std::optional<double> min_side_accuracy;    ///< side correct / found handles
  std::optional<double> min_recall_lower_bound;  ///< 95% Clopper–Pearson lower bound of recall
  std::map<std::string, HandleGates> by_kind;    ///< handle fixture kind → its gates
  std::map<std::string, HandleGates> by_finish;  ///< material name → its gates
  bool any() const;
};

struct HeadSpec {
  enum class Mode {
    kDoorPrior,     ///< aimed at a noisy door prior (see the header comment); the default
    kLookAtHandle,  ///< at the first handle's true grasp point
    kLookAtDoor,    ///< at the door leaf's true face centre
    kJoints,        ///< fixed pan_deg, tilt_deg
  };
  Mode mode = Mode::kDoorPrior;
  double pan_deg = 0, tilt_deg = 0;  ///< with kJoints
  std::string text() const;          ///< "door_prior", "look_at_handle", "look_at_door", "[10, -5]"
};

/// `head_prior:` the error of the door prior the head is aimed from (uniform, ± these), m.
struct HeadPrior {
  double along_m = 0.10;   ///< along the door leaf's face
  double height_m = 0.05;  ///< in height
};

/// `extrinsics_error:` the camera calibration error (uniform per axis, ± these).
struct ExtrinsicsError {
  double angle_deg = 0.5;   ///< each of roll, pitch, yaw about C's axes
  double offset_m = 0.005;  ///< each of x, y, z in C
};

struct ScenarioSpec {
  std::string name;
  std::string scene_ref;  ///< what the suite said: catalog name, file, or "<inline>"
  scenes::SceneSpec scene;
  std::string scene_yaml;  ///< an inline spec's text (for triage), else empty
  /// Where the scene stands in the evaluation discipline: "train", "val", "test" or "unseen"
  /// (set by load_suite; reports are split by it).
  std::string provenance = "unseen";
  std::vector<robot_model::Approach> poses;  ///< distance, lateral (+ left), yaw (rad)
  std::vector<double> pose_yaw_deg;          ///< each pose's yaw as written (deg)
  bool is_sweep = false;
  std::vector<double> sweep_distances_m, sweep_yaws_deg;  ///< the sweep's axes, for heat maps
  HeadSpec head;
  int repeats = 1;
  Gates gates;
};

struct SuiteSpec {
  std::string name;
  std::string file;
  std::uint64_t seed = 1;
  std::string sensor = "xtion";
  std::string model = "default";
  /// `detector:` a detector parameters YAML, relative to the suite's folder (empty: the defaults).
  std::string detector_file;
  perception::DetectorParams detector;
  HeadPrior head_prior;
  ExtrinsicsError extrinsics_error;
  Gates gates;
  std::vector<ScenarioSpec> scenarios;
  std::string hash;  ///< of the file's text: shards of different suites never merge
  /// Seed ranges of `generated:` scenarios, [first, last] each, as the file gives them.
  std::vector<std::pair<std::uint64_t, std::uint64_t>> generated_seeds;
};

/// Reads and validates a suite; every problem is an InputError naming the file and key.
SuiteSpec load_suite(const std::filesystem::path& file);

struct ViewSpec {
  int index = 0;  ///< position in the suite's view order
  int scenario = 0;
  int pose = 0;
  int repeat = 0;
  std::uint64_t sensor_seed = 0;
};

/// Every view of the suite in order (scenario, pose, repeat), each with its sensor seed.
std::vector<ViewSpec> expand_views(const SuiteSpec& suite);

/// The shard's views: index % count == shard.
std::vector<ViewSpec> shard_views(const std::vector<ViewSpec>& views, int shard, int count);

/// Scenarios whose name matches a glob pattern (* and ?); empty pattern: all.
bool name_matches(const std::string& name, const std::string& pattern);

}  // namespace doorsim::scenarios
