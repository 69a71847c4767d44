#include "doorsim/scenarios/classify_candidates.h"

#include "doorsim/perception/handle_geometry.h"

namespace doorsim::scenarios {

void apply_handle_geometry(const perception::Detection& detection, const perception::DetectorParams& params,
                           std::vector<ensemble::Decision>& decisions) {
  for (std::size_t i = 0; i < decisions.size() && i < detection.candidates.size(); ++i) {
    ensemble::Decision& d = decisions[i];
    if (!d.is_handle()) continue;
    std::string why = perception::implausible_handle_geometry(detection.candidates[i], d.type, params);
    if (why.empty()) continue;
    d.accepted = false;
    d.veto = std::move(why);
  }
}

void apply_operating_envelope(const perception::Detection& detection, std::vector<ensemble::Decision>& decisions) {
  for (std::size_t i = 0; i < decisions.size() && i < detection.candidates.size(); ++i) {
    const std::string& why = detection.candidates[i].out_of_envelope;
    if (why.empty()) continue;
    decisions[i].accepted = false;
    decisions[i].out_of_envelope = why;
  }
}

ensemble::HandleVeto handle_geometry_veto(const perception::DetectorParams& params) {
  return [params](const ensemble::CandidateGeometry& g, int type) {
    perception::Candidate c;
    c.kind = g.specular ? perception::CandidateKind::kSpecular : perception::CandidateKind::kSolid;
    c.extent_m = Eigen::Vector3d(g.extent_x_m, g.extent_y_m, g.extent_z_m);
    return !perception::implausible_handle_geometry(c, type, params).empty();
  };
}

std::vector<ensemble::Decision> classify_candidates(const ensemble::StackedEnsemble& model,
                                                    const perception::Detection& detection,
                                                    const perception::DetectorParams& params) {
  // Only candidates inside the operating envelope go to the ensemble: the others are never
  // accepted whatever it says, and a far view has dozens of them (a 3 m view of a door, 59).
  std::vector<cv::Mat> images;
  std::vector<std::size_t> inside;
  images.reserve(detection.candidates.size());
  for (std::size_t i = 0; i < detection.candidates.size(); ++i) {
    if (!detection.candidates[i].out_of_envelope.empty()) continue;
    images.push_back(detection.candidates[i].shadow_image);
    inside.push_back(i);
  }
  const std::vector<ensemble::Decision> answered = images.empty() ? std::vector<ensemble::Decision>{} : model.classify(images);
  std::vector<ensemble::Decision> decisions(detection.candidates.size());
  for (auto& d : decisions) d.type = 0;  // out of envelope: not classified (outputs 0, margin 0)
  for (std::size_t j = 0; j < inside.size(); ++j) decisions[inside[j]] = answered[j];
  apply_handle_geometry(detection, params, decisions);
  apply_operating_envelope(detection, decisions);
  return decisions;
}

}  // namespace doorsim::scenarios
