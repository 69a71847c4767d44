#include "truth_match.h"

#include <map>

namespace doorsim::tools {

nlohmann::json match_to_truth(const perception::Detection& det, const sim::Frame& frame) {
  const auto& handles = frame.truth->handles;
  nlohmann::json out;
  out["candidates"] = nlohmann::json::array();
  std::vector<double> best_error(handles.size(), 1e9);
  std::vector<int> best_candidate(handles.size(), -1);
  for (std::size_t i = 0; i < det.candidates.size(); ++i) {
    const auto& c = det.candidates[i];
    const Eigen::Vector3d p_WG = frame.X_WB * c.p_BG;
    int nearest = -1;
    double dist = 1e9;
    for (std::size_t h = 0; h < handles.size(); ++h) {
      const double d = (handles[h].p_WG - p_WG).norm();
      if (d < dist) {
        dist = d;
        nearest = static_cast<int>(h);
      }
      if (d < kMatchRadiusM && d < best_error[h]) {
        best_error[h] = d;
        best_candidate[h] = static_cast<int>(i);
      }
    }
    // What the candidate's pixels show: any fixture wins over structure.
    std::map<int, int> votes;
    if (!c.pixel_box.empty()) {
      const cv::Rect box = c.pixel_box & cv::Rect(0, 0, frame.labels.cols, frame.labels.rows);
      for (int v = box.y; v < box.y + box.height; ++v)
        for (int u = box.x; u < box.x + box.width; ++u) votes[frame.labels.at<unsigned char>(v, u)]++;
    }
    int hit = -1, hit_votes = 0;
    for (const auto& [cls, n] : votes) {
      const bool fixture = cls >= 10;
      const bool best_fixture = hit >= 10;
      if ((fixture && !best_fixture) || (fixture == best_fixture && n > hit_votes)) {
        hit = cls;
        hit_votes = n;
      }
    }
    const bool match = nearest >= 0 && dist < kMatchRadiusM;
    out["candidates"].push_back(
        {{"index", i},
         {"handle", match ? nlohmann::json(handles[nearest].name) : nlohmann::json(nullptr)},
         {"type", match ? handles[nearest].type : 0},
         {"distance_m", nearest >= 0 ? dist : -1.0},
         {"hit", hit >= 0 ? scenes::to_string(static_cast<scenes::SemanticClass>(hit)) : std::string("unknown")}});
  }
  out["handles"] = nlohmann::json::array();
  for (std::size_t h = 0; h < handles.size(); ++h) {
    nlohmann::json jh = {{"name", handles[h].name}, {"found", best_candidate[h] >= 0}};
    if (best_candidate[h] >= 0) {
      const auto& c = det.candidates[best_candidate[h]];
      jh["candidate"] = best_candidate[h];
      jh["error_m"] = best_error[h];
      const bool truth_left = handles[h].side == scenes::Side::kLeft;
      jh["side"] = perception::to_string(c.side);
      jh["side_correct"] = c.side != perception::HandleSide::kUnknown &&
                           ((c.side == perception::HandleSide::kLeft) == truth_left);
    }
    out["handles"].push_back(jh);
  }
  return out;
}

}  // namespace doorsim::tools
