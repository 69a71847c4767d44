#pragma once
// Hand labels for a user's recorded frames (`doorsim evaluate`), and scoring the chain's answers
// on one frame against them. A label is a handle's grasp point as a pixel (u, v) of the depth
// image (pixel centres at integers, u right, v down, as the image is stored) and its thesis
// type (1 knob, 2 lever or bar); a frame labelled "none" shows no handle. The file format is in
// docs/FORMATS.md ("Hand labels").
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "doorsim/ensemble/stacked_ensemble.h"
#include "doorsim/perception/candidate.h"
#include "doorsim/robot_model/camera_intrinsics.h"

namespace doorsim::scenarios {

struct HandLabel {
  double u_px = 0, v_px = 0;  ///< the grasp point in the depth image, px
  int type = 1;               ///< 1 knob, 2 lever or bar
  int line = 0;               ///< in the labels file, for messages
};

struct FrameLabels {
  bool no_handle = false;          ///< labelled "none": any accepted answer is a false positive
  std::vector<HandLabel> handles;  ///< empty when no_handle
};

/// frame name → labels. CSV with the header `frame,u_px,v_px,type`; `type` is 1, 2 or `none`
/// (then u_px and v_px are empty). A frame may not be both "none" and have handles. Anything
/// else is an InputError naming the file, the line and the value.
std::map<std::string, FrameLabels> load_hand_labels(const std::filesystem::path& csv);

/// Default radius within which an accepted answer's projected grasp point matches a label: 25 px
/// is 5 cm (the suites' truth match radius) seen at 1.15 m with a 577 px focal length, the
/// middle of the approach envelope; farther away it allows more than 5 cm, nearer less.
constexpr double kLabelMatchRadiusPx = 25.0;

/// One frame scored against its labels.
struct LabelScore {
  int accepted = 0;      ///< accepted Type 1/2 answers
  int correct = 0;       ///< of them, within the radius of a label (any type): precision's numerator
  int fp = 0;            ///< accepted answers within the radius of no label
  int wrong_type = 0;    ///< accepted answers on a label of the other type (not false positives)
  int found = 0;         ///< labels with an accepted answer of their type within the radius
  int out_of_envelope = 0;
  std::vector<int> fp_candidates;     ///< candidate index per false positive
  std::vector<int> missed_labels;     ///< label index per miss
  std::vector<std::string> miss_causes;  ///< per miss: "not detected", "out of envelope", "type 0",
                                         ///< "below margin", "geometry", "door context" or "wrong type"
  std::vector<std::optional<Eigen::Vector2d>> candidate_px;  ///< per candidate: grasp point in the image
};

/// Scores the candidates (grasp points in B, through X_BC into the image `k`) and their decisions
/// against the labels: each label takes the nearest accepted answer within `radius_px`.
LabelScore score_against_labels(const perception::Detection& detection,
                                 const std::vector<ensemble::Decision>& decisions, const Eigen::Isometry3d& X_BC,
                                 const robot_model::CameraIntrinsics& k, const FrameLabels& labels,
                                 double radius_px = kLabelMatchRadiusPx);

}  // namespace doorsim::scenarios
