#include "doorsim/scenarios/view_result.h"

#include "doorsim/scenarios/miss_cause.h"

#include "doorsim/perception/operating_envelope.h"
#include "doorsim/scenarios/truth_match.h"

#include <fmt/format.h>

#include <algorithm>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>

namespace doorsim::scenarios {
namespace {

// Checked reads of a record from disk (another machine's shard, an interrupted run's record):
// nlohmann's get<int>() of a float (1e300) or an out-of-range integer converts without a check,
// which is undefined behaviour; here such a value throws, as a missing key does.
[[noreturn]] void bad_value(const char* key, const nlohmann::json& v, const char* expected) {
  throw std::invalid_argument(std::string("view record: \"") + key + "\" = " + v.dump() + ": expected " + expected);
}

int int_of(const nlohmann::json& v, const char* key) {
  if (v.is_number_unsigned() ? v.get<std::uint64_t>() > static_cast<std::uint64_t>(std::numeric_limits<int>::max())
                             : !v.is_number_integer() || v.get<std::int64_t>() < std::numeric_limits<int>::min() ||
                                   v.get<std::int64_t>() > std::numeric_limits<int>::max()) {
    bad_value(key, v, "a whole number in the range of int");
  }
  return v.get<int>();
}

void read(const nlohmann::json& j, const char* key, int& out) { out = int_of(j.at(key), key); }

void read(const nlohmann::json& j, const char* key, std::uint64_t& out) {
  const nlohmann::json& v = j.at(key);
  if (!v.is_number_unsigned()) bad_value(key, v, "a whole number >= 0");
  out = v.get<std::uint64_t>();
}

void read(const nlohmann::json& j, const char* key, double& out) {
  const nlohmann::json& v = j.at(key);
  if (!v.is_number()) bad_value(key, v, "a number");
  out = v.get<double>();
}

void read(const nlohmann::json& j, const char* key, std::vector<int>& out) {
  const nlohmann::json& v = j.at(key);
  if (!v.is_array()) bad_value(key, v, "a list of whole numbers");
  out.clear();
  for (const auto& x : v) out.push_back(int_of(x, key));
}

void read(const nlohmann::json& j, const char* key, std::vector<double>& out) {
  const nlohmann::json& v = j.at(key);
  if (!v.is_array()) bad_value(key, v, "a list of numbers");
  out.clear();
  for (const auto& x : v) {
    if (!x.is_number()) bad_value(key, x, "a number");
    out.push_back(x.get<double>());
  }
}

// Strings, booleans and lists of strings: nlohmann checks their types itself (type_error).
template <class T>
void read(const nlohmann::json& j, const char* key, T& out) {
  j.at(key).get_to(out);
}

}  // namespace

nlohmann::json ViewResult::to_json() const {
  nlohmann::json hs = nlohmann::json::array();
  for (const auto& h : handles)
    hs.push_back({{"name", h.name}, {"kind", h.kind}, {"finish", h.finish}, {"found", h.found}, {"miss_cause", h.miss_cause},
                  {"miss_detail", h.miss_detail}});
  nlohmann::json j = {{"view", view},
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
  if (!door_opening.empty()) j["door_opening"] = door_opening;
  return j;
}

ViewResult ViewResult::from_json(const nlohmann::json& j) {
  if (!j.is_object()) throw std::invalid_argument("view record: not a JSON object");
  ViewResult r;
  read(j, "view", r.view);
  read(j, "scenario", r.scenario);
  read(j, "pose", r.pose);
  read(j, "repeat", r.repeat);
  read(j, "distance_m", r.distance_m);
  read(j, "lateral_m", r.lateral_m);
  read(j, "yaw_deg", r.yaw_deg);
  read(j, "pan_deg", r.pan_deg);
  read(j, "tilt_deg", r.tilt_deg);
  read(j, "sensor_seed", r.sensor_seed);
  if (j.contains("door_opening")) read(j, "door_opening", r.door_opening);
  read(j, "handles_in_view", r.handles_in_view);
  read(j, "candidates", r.candidates);
  read(j, "accepted", r.accepted);
  read(j, "tp", r.tp);
  read(j, "fp", r.fp);
  read(j, "wrong_type", r.wrong_type);
  read(j, "misses", r.misses);
  read(j, "unsure", r.unsure);
  // Records from before the operating envelope (issue 19) had none of either, truly: 0, so runs
  // made before it can still be compared with runs made after.
  r.out_of_envelope = 0;
  r.handles_beyond_envelope = 0;
  if (j.contains("out_of_envelope")) read(j, "out_of_envelope", r.out_of_envelope);
  if (j.contains("handles_beyond_envelope")) read(j, "handles_beyond_envelope", r.handles_beyond_envelope);
  read(j, "grasp_errors_m", r.grasp_errors_m);
  read(j, "side_checked", r.side_checked);
  read(j, "side_correct", r.side_correct);
  read(j, "fp_hits", r.fp_hits);
  read(j, "fp_candidates", r.fp_candidates);
  read(j, "miss_causes", r.miss_causes);
  // Strict: a record without a key (an older run's, or damaged) is an error; the runner redoes it.
  if (!j.at("handles").is_array()) throw std::invalid_argument("view record: \"handles\" is not a list");
  for (const auto& h : j.at("handles")) {
    if (!h.is_object()) throw std::invalid_argument("view record: a \"handles\" entry is not an object");
    HandleOutcome o;
    read(h, "name", o.name);
    read(h, "kind", o.kind);
    read(h, "finish", o.finish);
    read(h, "found", o.found);
    read(h, "miss_cause", o.miss_cause);
    if (h.contains("miss_detail")) read(h, "miss_detail", o.miss_detail);  // absent in records before session 15
    r.handles.push_back(std::move(o));
  }
  read(j, "triage", r.triage);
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

// Why a handle in view was not found (miss_cause.h), and what the candidate nearest to being
// accepted says about it.
std::pair<const char*, std::string> miss_cause(const std::vector<ensemble::Decision>& decisions, const TruthMatch& match,
                                               std::size_t h) {
  int nearest = 0;
  std::string detail;
  for (std::size_t c = 0; c < decisions.size() && c < match.candidates.size(); ++c) {
    if (match.candidates[c].handle != static_cast<int>(h)) continue;
    const ensemble::Decision& d = decisions[c];
    const int rank = miss_cause_rank(d);
    if (rank <= nearest) continue;
    nearest = rank;
    if (!d.out_of_envelope.empty()) {
      detail = d.out_of_envelope;
    } else if (!d.veto.empty()) {
      detail = d.veto;
    } else if (d.type != 0) {
      detail = fmt::format("type {} margin {:.3f}", d.type, d.margin);
    } else {
      detail.clear();
    }
  }
  return {miss_cause_name(nearest), detail};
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
      auto [cause, detail] = miss_cause(decisions, match, h);
      r.miss_causes.emplace_back(cause);
      outcome.miss_cause = cause;
      outcome.miss_detail = std::move(detail);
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
