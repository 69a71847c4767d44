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
  std::vector<cv::Mat> images;
  images.reserve(detection.candidates.size());
  for (const auto& c : detection.candidates) images.push_back(c.shadow_image);
  std::vector<ensemble::Decision> decisions = model.classify(images);
  apply_handle_geometry(detection, params, decisions);
  apply_operating_envelope(detection, decisions);
  return decisions;
}

}  // namespace doorsim::scenarios
