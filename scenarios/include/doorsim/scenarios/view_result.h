#pragma once
// Scoring one view of a scenario: the ensemble's accepted Type 1/2 detections matched to truth
// handles within 5 cm. A match of the right type is a true positive; of the wrong type, a
// wrong-type detection; an accepted detection matching no handle is a false positive — the
// critical error — recorded with what its pixels show (a distractor's kind, wall, frame, door,
// floor). A handle in view without a true positive is a miss; "unsure" answers are rejections.
//
// Frames. The detector reports grasp points in the robot base frame B, computed through the camera
// pose it was given: in a suite run that is the NOMINAL X_BC (the calibration, with its error),
// while the frame was rendered from the true one. A detection is scored where the robot would
// send its arm: p_WG = X_WB · p_BG with X_WB the true base pose (the base is localized by other
// means, not by this camera) and p_BG as the detector reported it, i.e. through the nominal X_BC.
// A calibration error therefore shows up as grasp-point error and as misses, as it would on the
// robot. Whether a handle is in view is decided with the true camera pose (truth, not belief).
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "doorsim/ensemble/stacked_ensemble.h"
#include "doorsim/perception/candidate.h"
#include "doorsim/perception/detector_params.h"
#include "doorsim/sim/frame.h"

namespace doorsim::scenarios {

/// One truth handle in view and what became of it.
struct HandleOutcome {
  std::string name;        ///< fixture name, e.g. "f0_lever"
  std::string kind;        ///< its fixture kind: "knob", "lever", "pull_bar", ...
  std::string finish;      ///< its material: "matte", "painted", "brushed", "chrome"
  bool found = false;      ///< a true positive sits on it
  std::string miss_cause;  ///< one of ViewResult::miss_causes' strings when not found, else ""
  /// Of a miss, what the candidate that came nearest says: the geometry or door-context check's
  /// reason ("knob: 7.9 cm wide > 7.5 cm"), the operating envelope's, or "type T margin M" of an
  /// answer below its margin; "" when not found by the detector or answered Type 0.
  std::string miss_detail;
};

struct ViewResult {
  int view = 0;  ///< index in the suite's view order
  std::string scenario;
  int pose = 0, repeat = 0;
  double distance_m = 0, lateral_m = 0, yaw_deg = 0;  ///< the approach
  double pan_deg = 0, tilt_deg = 0;                   ///< head joints used
  std::uint64_t sensor_seed = 0;
  /// The map's door opening the view was checked against, in B, "x_m y_m width_m across_yaw_deg"
  /// (perception/door_opening.h); "" without a door.
  std::string door_opening;
  int handles_in_view = 0;
  int candidates = 0;
  int accepted = 0;  ///< accepted Type 1/2 detections
  int tp = 0, fp = 0, wrong_type = 0, misses = 0, unsure = 0;
  /// Candidates outside the detector's operating envelope (too far, or outside the handle height
  /// band): never accepted, so neither answers nor false positives, but counted.
  int out_of_envelope = 0;
  /// Handles in the image whose true grasp point lies outside the operating envelope (seen from
  /// the true camera): not in handles_in_view, so recall is over the envelope the robot works in.
  int handles_beyond_envelope = 0;
  std::vector<double> grasp_errors_m;  ///< per true positive
  int side_checked = 0, side_correct = 0;
  std::vector<std::string> fp_hits;  ///< per false positive: what it hit
  std::vector<int> fp_candidates;    ///< per false positive: its candidate index
  /// Per miss, why the handle was not found: "not detected" (no candidate within 5 cm), "type 0"
  /// (the ensemble said not a handle), "below margin" (a handle answer under its reject margin),
  /// "geometry" (vetoed by the handle-geometry check), "door context" (vetoed by the door-context
  /// checks: no door edge near it, or another handle on its door), "out of envelope" (the candidate on it was
  /// judged outside the operating envelope, e.g. through a camera pose error) or "wrong type"
  /// (accepted as the other type).
  std::vector<std::string> miss_causes;
  /// Every handle in view (handles_in_view of them), in truth order: JSON "handles", a list of
  /// {"name", "kind", "finish", "found", "miss_cause"}.
  std::vector<HandleOutcome> handles;
  std::string triage;                ///< triage folder (relative to the output), empty when none

  nlohmann::json to_json() const;
  static ViewResult from_json(const nlohmann::json& j);
};

/// Whether a truth handle is in the camera's view: it projects into the image in front of the
/// camera and the labels show a handle within a few pixels of it (not hidden behind something).
bool handle_in_view(const sim::Frame& frame, std::size_t handle);

/// Scores a view from its detection, the ensemble's decision per candidate and the frame's truth.
/// `envelope`, when given, is the detector's operating envelope: handles in view outside it (seen
/// from the true camera) are counted in handles_beyond_envelope, not in handles_in_view.
ViewResult score_view(const perception::Detection& detection, const std::vector<ensemble::Decision>& decisions,
                      const sim::Frame& frame, const perception::DetectorParams* envelope = nullptr);

}  // namespace doorsim::scenarios
