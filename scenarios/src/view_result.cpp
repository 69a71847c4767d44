#include "doorsim/scenarios/view_result.h"

#include "doorsim/perception/operating_envelope.h"
#include "doorsim/scenarios/truth_match.h"

#include <algorithm>
#include <stdexcept>

namespace doorsim::scenarios {

nlohmann::json ViewResult::to_json() const {
  nlohmann::json hs = nlohmann::json::array();
  for (const auto& h : handles)
    hs.push_back({{"name", h.name}, {"kind", h.kind}, {"finish", h.finish}, {"found", h.found}, {"miss_cause", h.miss_cause}});
  return {{"view", view},
          {"scenario", scenario},
          {"pose", pose},
          {"repeat", repeat},
          {"distance_m", distance_m},
          {"lateral_m", lateral_m},
          {"yaw_deg", yaw_deg},
          {"pan_deg", pan_deg},
          {"tilt_deg", tilt_deg},
          {"sensor_seed", sensor_seed},
          {"handles_in_view", handles_in_view},
          {"candidates", candidates},
          {"accepted", accepted},
          {"tp", tp},
          {"fp", fp},
          {"wrong_type", wrong_type},
          {"misses", misses},
          {"unsure", unsure},
          {"out_of_envelope", out_of_envelope},
          {"handles_beyond_envelope", handles_beyond_envelope},
          {"grasp_errors_m", grasp_errors_m},
          {"side_checked", side_checked},
          {"side_correct", side_correct},
          {"fp_hits", fp_hits},
          {"fp_candidates", fp_candidates},
          {"miss_causes", miss_causes},
          {"handles", hs},
          {"triage", triage}};
}

ViewResult ViewResult::from_json(const nlohmann::json& j) {
  ViewResult r;
  j.at("view").get_to(r.view);
  j.at("scenario").get_to(r.scenario);
  j.at("pose").get_to(r.pose);
  j.at("repeat").get_to(r.repeat);
  j.at("distance_m").get_to(r.distance_m);
  j.at("lateral_m").get_to(r.lateral_m);
  j.at("yaw_deg").get_to(r.yaw_deg);
  j.at("pan_deg").get_to(r.pan_deg);
  j.at("tilt_deg").get_to(r.tilt_deg);
  j.at("sensor_seed").get_to(r.sensor_seed);
  j.at("handles_in_view").get_to(r.handles_in_view);
  j.at("candidates").get_to(r.candidates);
  j.at("accepted").get_to(r.accepted);
  j.at("tp").get_to(r.tp);
  j.at("fp").get_to(r.fp);
  j.at("wrong_type").get_to(r.wrong_type);
  j.at("misses").get_to(r.misses);
  j.at("unsure").get_to(r.unsure);
  // Records from before the operating envelope (issue 19) had none of either, truly: 0, so runs
  // made before it can still be compared with runs made after.
  r.out_of_envelope = j.value("out_of_envelope", 0);
  r.handles_beyond_envelope = j.value("handles_beyond_envelope", 0);
  j.at("grasp_errors_m").get_to(r.grasp_errors_m);
  j.at("side_checked").get_to(r.side_checked);
  j.at("side_correct").get_to(r.side_correct);
  j.at("fp_hits").get_to(r.fp_hits);
  j.at("fp_candidates").get_to(r.fp_candidates);
  j.at("miss_causes").get_to(r.miss_causes);
  // Strict: a record without a key (an older run's, or damaged) is an error; the runner redoes it.
  if (!j.at("handles").is_array()) throw std::invalid_argument("view record: \"handles\" is not a list");
  for (const auto& h : j.at("handles")) {
    HandleOutcome o;
    h.at("name").get_to(o.name);
    h.at("kind").get_to(o.kind);
    h.at("finish").get_to(o.finish);
    h.at("found").get_to(o.found);
    h.at("miss_cause").get_to(o.miss_cause);
    r.handles.push_back(std::move(o));
  }
  j.at("triage").get_to(r.triage);
  return r;
}

bool handle_in_view(const sim::Frame& frame, std::size_t h) {
  const Eigen::Vector3d p_C = frame.X_WC.inverse() * frame.truth->handles[h].p_WG;
  if (p_C.z() <= 0.05) return false;
  const auto uv = frame.intrinsics.project(p_C);
  if (!uv || !frame.intrinsics.contains(uv->x(), uv->y())) return false;
  const int u = static_cast<int>(std::lround(uv->x())), v = static_cast<int>(std::lround(uv->y()));
  for (int dv = -4; dv <= 4; ++dv)
    for (int du = -4; du <= 4; ++du) {
      const int x = u + du, y = v + dv;
      if (x < 0 || y < 0 || x >= frame.labels.cols || y >= frame.labels.rows) continue;
      const int cls = frame.labels.at<unsigned char>(y, x);
      if (cls >= 10 && cls < 20) return true;  // a handle's pixels (knob, lever, pull bar)
    }
  return false;
}

namespace {

// Why a handle in view was not found. The cause nearest to a find wins when several candidates
// sit on the handle (an accepted one there has the wrong type, or the handle would be found).
const char* miss_cause(const std::vector<ensemble::Decision>& decisions, const TruthMatch& match, std::size_t h) {
  static constexpr const char* kCauses[] = {"not detected", "out of envelope", "type 0", "below margin", "geometry",
                                            "wrong type"};
  int nearest = 0;
  for (std::size_t c = 0; c < decisions.size() && c < match.candidates.size(); ++c) {
    if (match.candidates[c].handle != static_cast<int>(h)) continue;
    const ensemble::Decision& d = decisions[c];
    const int cause = d.is_handle() ? 5 : !d.out_of_envelope.empty() ? 1 : !d.veto.empty() ? 4 : d.type != 0 ? 3 : 2;
    nearest = std::max(nearest, cause);
  }
  return kCauses[nearest];
}

}  // namespace

ViewResult score_view(const perception::Detection& det, const std::vector<ensemble::Decision>& decisions,
                      const sim::Frame& frame, const perception::DetectorParams* envelope) {
  ViewResult r;
  const TruthMatch match = match_to_truth(det, frame);
  const auto& handles = frame.truth->handles;
  r.candidates = static_cast<int>(det.candidates.size());
  std::vector<int> best_tp(handles.size(), -1);
  std::vector<double> best_error(handles.size(), 1e9);
  for (std::size_t c = 0; c < det.candidates.size() && c < decisions.size(); ++c) {
    const ensemble::Decision& d = decisions[c];
    if (!d.out_of_envelope.empty()) {
      ++r.out_of_envelope;
      continue;
    }
    if (!d.accepted) ++r.unsure;
    if (!d.is_handle()) continue;
    ++r.accepted;
    const CandidateMatch& m = match.candidates[c];
    if (m.handle < 0) {
      ++r.fp;
      r.fp_hits.push_back(m.hit);
      r.fp_candidates.push_back(static_cast<int>(c));
      continue;
    }
    if (d.type != handles[m.handle].type) {
      ++r.wrong_type;
      continue;
    }
    const double e = handles[m.handle].distance_m(frame.X_WB * det.candidates[c].p_BG);
    if (e < best_error[m.handle]) best_error[m.handle] = e, best_tp[m.handle] = static_cast<int>(c);
  }
  for (std::size_t h = 0; h < handles.size(); ++h) {
    // A handle found is in view whatever the label test says (recall never exceeds 1).
    const bool in_view = best_tp[h] >= 0 || handle_in_view(frame, h);
    if (!in_view) continue;
    const Eigen::Vector3d p_BG_true = frame.X_WB.inverse() * handles[h].p_WG;
    if (envelope && best_tp[h] < 0 &&
        !perception::outside_operating_envelope(p_BG_true, frame.X_BC.translation(), *envelope).empty()) {
      ++r.handles_beyond_envelope;
      continue;
    }
    ++r.handles_in_view;
    HandleOutcome outcome{handles[h].name, handles[h].kind, scenes::to_string(handles[h].material), best_tp[h] >= 0, ""};
    if (best_tp[h] < 0) {
      ++r.misses;
      r.miss_causes.emplace_back(miss_cause(decisions, match, h));
      outcome.miss_cause = r.miss_causes.back();
      r.handles.push_back(std::move(outcome));
      continue;
    }
    r.handles.push_back(std::move(outcome));
    // A handle found counts once, however many accepted detections sit on it; further ones are
    // neither errors nor finds.
    ++r.tp;
    r.grasp_errors_m.push_back(best_error[h]);
    const auto side = det.candidates[best_tp[h]].side;
    ++r.side_checked;
    r.side_correct += side != perception::HandleSide::kUnknown &&
                      ((side == perception::HandleSide::kLeft) == (handles[h].side == scenes::Side::kLeft));
  }
  return r;
}

}  // namespace doorsim::scenarios
