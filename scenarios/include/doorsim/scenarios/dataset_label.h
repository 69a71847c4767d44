#pragma once
// How a detector candidate is labelled in a dataset split, from its match to the truth
// (truth_match.h): the thesis type of the handle whose grasp point is within 5 cm, or 0.
#include <optional>
#include <string>

#include "doorsim/scenarios/truth_match.h"

namespace doorsim::scenarios {

struct DatasetLabel {
  int type = 0;            ///< 0, 1 or 2
  bool off_grasp = false;  ///< Type 0 whose pixels show a handle (the handle, badly located)
};

/// The candidate's label in `split` ("train", "val" or "test"), or nothing when the split leaves
/// it out. Two kinds of candidate are ambiguous and stay out of train and val:
/// - pixels that show a handle, but a grasp point more than 5 cm from it (`off_grasp`): in a run
///   it is a false positive if accepted, so test keeps it as Type 0;
/// - a grasp point within 5 cm of a handle, but pixels that show no handle (a dropout hole in
///   the leaf beside the handle, a piece of the door): labelled as the handle's type it would
///   teach the classifiers that bare door is a handle; test keeps it with the handle's type,
///   as a run would score it.
std::optional<DatasetLabel> dataset_label(const CandidateMatch& match, const std::string& split);

/// True when the class name a candidate's pixels mostly show (CandidateMatch::hit) is a handle.
bool hit_is_handle(const std::string& hit);

}  // namespace doorsim::scenarios
