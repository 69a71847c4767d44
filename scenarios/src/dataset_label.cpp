#include "doorsim/scenarios/dataset_label.h"

#include "doorsim/scenes/semantic_class.h"

namespace doorsim::scenarios {

bool hit_is_handle(const std::string& hit) {
  const auto cls = scenes::semantic_class_from_string(hit);
  return cls && scenes::is_handle(*cls);
}

std::optional<DatasetLabel> dataset_label(const CandidateMatch& match, const std::string& split) {
  const bool on_handle_pixels = hit_is_handle(match.hit);
  DatasetLabel label;
  label.type = match.type;
  label.off_grasp = match.type == 0 && on_handle_pixels;
  const bool beside_handle = match.type != 0 && !on_handle_pixels;
  if ((label.off_grasp || beside_handle) && split != "test") return std::nullopt;
  return label;
}

}  // namespace doorsim::scenarios
