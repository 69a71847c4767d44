#include "doorsim/scenarios/truth_match.h"

#include <map>

namespace doorsim::scenarios {

TruthMatch match_to_truth(const perception::Detection& det, const sim::Frame& frame) {
  const auto& handles = frame.truth->handles;
  TruthMatch out;
  out.handles.resize(handles.size());
  std::vector<double> best_error(handles.size(), 1e9);
  for (std::size_t i = 0; i < det.candidates.size(); ++i) {
    const auto& c = det.candidates[i];
    const Eigen::Vector3d p_WG = frame.X_WB * c.p_BG;
    CandidateMatch m;
    for (std::size_t h = 0; h < handles.size(); ++h) {
      const double d = handles[h].distance_m(p_WG);
      if (m.nearest_m < 0 || d < m.nearest_m) {
        m.nearest_m = d;
        if (d < kMatchRadiusM) {
          m.handle = static_cast<int>(h);
          m.type = handles[h].type;
        }
      }
      if (d < kMatchRadiusM && d < best_error[h]) {
        best_error[h] = d;
        out.handles[h].candidate = static_cast<int>(i);
        out.handles[h].error_m = d;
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
      const bool fixture = cls >= 10, best_fixture = hit >= 10;
      if ((fixture && !best_fixture) || (fixture == best_fixture && n > hit_votes)) {
        hit = cls;
        hit_votes = n;
      }
    }
    m.hit = hit >= 0 ? scenes::to_string(static_cast<scenes::SemanticClass>(hit)) : "unknown";
    out.candidates.push_back(m);
  }
  for (std::size_t h = 0; h < handles.size(); ++h) {
    HandleMatch& hm = out.handles[h];
    if (hm.candidate < 0) continue;
    const auto side = det.candidates[hm.candidate].side;
    hm.side_correct = side != perception::HandleSide::kUnknown &&
                      ((side == perception::HandleSide::kLeft) == (handles[h].side == scenes::Side::kLeft));
  }
  return out;
}

nlohmann::json to_json(const TruthMatch& match, const perception::Detection& det, const sim::Frame& frame) {
  nlohmann::json out;
  out["candidates"] = nlohmann::json::array();
  for (std::size_t i = 0; i < match.candidates.size(); ++i) {
    const CandidateMatch& m = match.candidates[i];
    out["candidates"].push_back(
        {{"index", i},
         {"handle", m.handle >= 0 ? nlohmann::json(frame.truth->handles[m.handle].name) : nlohmann::json(nullptr)},
         {"type", m.type},
         {"distance_m", m.nearest_m},
         {"hit", m.hit}});
  }
  out["handles"] = nlohmann::json::array();
  for (std::size_t h = 0; h < match.handles.size(); ++h) {
    const HandleMatch& hm = match.handles[h];
    nlohmann::json jh = {{"name", frame.truth->handles[h].name}, {"found", hm.candidate >= 0}};
    if (hm.candidate >= 0) {
      jh["candidate"] = hm.candidate;
      jh["error_m"] = hm.error_m;
      jh["side"] = perception::to_string(det.candidates[hm.candidate].side);
      jh["side_correct"] = hm.side_correct;
    }
    out["handles"].push_back(jh);
  }
  return out;
}

}  // namespace doorsim::scenarios
