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
//       head: look_at_handle      # look_at_door, or [pan_deg, tilt_deg]
//       repeats: 2
//       gates: {max_fp_rate: 0.05, min_recall: 0.9, max_grasp_error_m: {median: 0.02, p95: 0.05},
//               max_wrong_type_rate: 0.02, min_side_accuracy: 0.95}
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "doorsim/perception/detector_params.h"
#include "doorsim/robot_model/base_pose.h"
#include "doorsim/scenes/scene_spec.h"
#include "doorsim/sim/frame_source.h"

namespace doorsim::scenarios {

/// Gate limits; an unset one is not checked.
struct Gates {
  std::optional<double> max_fp_rate;          ///< views with a false positive / views (Clopper–Pearson upper bound)
  std::optional<double> min_recall;           ///< handles found / handles in view
  std::optional<double> max_grasp_median_m;   ///< grasp point error of found handles, median
  std::optional<double> max_grasp_p95_m;      ///< and 95th percentile
  std::optional<double> max_wrong_type_rate;  ///< wrong-type detections / accepted detections on a handle
  std::optional<double> min_side_accuracy;    ///< side correct / found handles
  bool any() const;
};

struct HeadSpec {
  sim::HeadAim aim = sim::HeadAim::kLookAtHandle;
  double pan_deg = 0, tilt_deg = 0;  ///< with kJoints
  std::string text() const;          ///< "look_at_handle", "look_at_door", "[10, -5]"
};

struct ScenarioSpec {
  std::string name;
  std::string scene_ref;  ///< what the suite said: catalog name, file, or "<inline>"
  scenes::SceneSpec scene;
  std::string scene_yaml;  ///< an inline spec's text (for triage), else empty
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
