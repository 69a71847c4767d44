#include "doorsim/scenarios/classify_candidates.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <stdexcept>

#include "doorsim/perception/door_opening.h"
#include "doorsim/perception/handle_geometry.h"
#include "doorsim/scenarios/dataset.h"

namespace doorsim::scenarios {
namespace {

// A door-context check turns a handle answer "unsure", with its reason (miss cause "door context").
void door_context_veto(ensemble::Decision& d, std::string why) {
  d.accepted = false;
  d.door_context = true;
  d.veto = std::move(why);
}

// The door-context check's limit for an answer of type t: door_edge_max_distance_m, and for a
// knob (Type 1) knob_max_edge_distance_m where that is set and nearer.
double door_edge_limit_m(int type, const perception::DetectorParams& params) {
  const double knob = params.knob_max_edge_distance_m;
  return type == 1 && knob > 0.0 ? std::min(knob, params.door_edge_max_distance_m) : params.door_edge_max_distance_m;
}

// The door-context check's test: a door edge found within that limit (NaN: none).
bool door_edge_within(double edge_m, double limit_m) { return std::isfinite(edge_m) && edge_m <= limit_m; }

// The door-opening check's test: the grasp point no farther than the tolerance beyond the opening
// (NaN, no opening known: passes).
bool inside_opening(double beyond_m, const perception::DetectorParams& params) {
  return !params.door_opening_gate || !(beyond_m > params.door_opening_tolerance_m);
}

}  // namespace

void apply_door_opening(const perception::Detection& detection, const perception::DetectorParams& params,
                        const perception::DoorOpening& opening, std::vector<ensemble::Decision>& decisions) {
  for (std::size_t i = 0; i < decisions.size() && i < detection.candidates.size(); ++i) {
    ensemble::Decision& d = decisions[i];
    if (!d.is_handle()) continue;
    const double beyond_m = perception::beyond_opening_m(opening, detection.candidates[i].p_BG);
    if (inside_opening(beyond_m, params)) continue;
    door_context_veto(d, fmt::format("{:.0f} cm beyond the map's door opening > door_opening_tolerance_m {:.0f} cm",
                                     beyond_m * 100.0, params.door_opening_tolerance_m * 100.0));
  }
}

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

void apply_door_edge(const perception::Detection& detection, const perception::DetectorParams& params,
                     std::vector<ensemble::Decision>& decisions) {
  if (!params.require_door_edge) return;
  for (std::size_t i = 0; i < decisions.size() && i < detection.candidates.size(); ++i) {
    ensemble::Decision& d = decisions[i];
    const double edge_m = detection.candidates[i].edge_distance_m;
    if (!d.is_handle()) continue;
    const double limit_m = door_edge_limit_m(d.type, params);
    if (door_edge_within(edge_m, limit_m)) continue;
    const char* key = limit_m < params.door_edge_max_distance_m ? "knob_max_edge_distance_m" : "door_edge_max_distance_m";
    door_context_veto(d, std::isfinite(edge_m) ? fmt::format("the door edge {:.0f} cm away > {} {:.0f} cm", edge_m * 100.0,
                                                             key, limit_m * 100.0)
                                               : fmt::format("no door edge within {:.0f} cm (side_max_edge_distance_m)",
                                                             params.side_max_edge_distance_m * 100.0));
  }
}

void apply_one_handle_per_door(const perception::Detection& detection, const perception::DetectorParams& params,
                               std::vector<ensemble::Decision>& decisions) {
  if (!params.one_handle_per_door) return;
  const std::size_t n = std::min(decisions.size(), detection.candidates.size());
  const auto edge = [&](std::size_t i) {
    const double e = detection.candidates[i].edge_distance_m;
    return std::isfinite(e) ? e : std::numeric_limits<double>::infinity();
  };
  // Where a candidate ends towards the edge: its grasp point less half its width along the door.
  const auto near_end = [&](std::size_t i) { return edge(i) - 0.5 * detection.candidates[i].extent_m.x(); };
  // What competes for a door: its handle answers and, with one_handle_counts_unsure, the Type 1/2
  // answers only their margin held back: a missed handle nearer the edge. The run's checks are
  // asked only of answers above the margin, so a fragment of no handle's size claims the door too
  // (a knob measured 2.5 cm across is still a handle there). Asking the geometry and door-edge
  // checks of these as well let 2 more false-positive views through over dev, dev2 and dev3 and
  // two seeds (session 22: 120 of 16,800 against 118, 5,527 handles against 5,526).
  const auto competes = [&](std::size_t i) {
    const ensemble::Decision& d = decisions[i];
    if (d.is_handle()) return true;
    return params.one_handle_counts_unsure && d.type != 0 && !d.accepted && d.veto.empty() && d.out_of_envelope.empty();
  };
  // Per plane, the competitor nearest its door edge (ties: the larger margin, then the lower index).
  std::map<int, std::size_t> kept;
  for (std::size_t i = 0; i < n; ++i) {
    if (!competes(i)) continue;
    const int plane = detection.candidates[i].plane_index;
    const auto it = kept.find(plane);
    if (it == kept.end()) {
      kept.emplace(plane, i);
      continue;
    }
    const std::size_t j = it->second;
    if (edge(i) < edge(j) || (edge(i) == edge(j) && decisions[i].margin > decisions[j].margin)) it->second = i;
  }
  // With one_handle_type0_lead_m, per plane the candidate that ends nearest the edge of those the
  // ensemble answered Type 0 though they are of a handle's size (classified: no veto, in the
  // envelope) and stand off the edge as a handle's grasp point does. The side estimator starts
  // its 1 cm steps 3 cm past a candidate's half width, so a narrow fragment touching the edge (the
  // leaf's seam, a bar's post) measures 4 cm; a knob's or lever's grasp point is 5.5 cm or more
  // from it (its backset; 99% of the default dataset's knob candidates, all splits, measure 5 cm
  // or more).
  constexpr double kClaimantMinEdge_m = 0.045;
  std::map<int, std::size_t> nearest_type0;
  if (params.one_handle_type0_lead_m > 0) {
    for (std::size_t i = 0; i < n; ++i) {
      const ensemble::Decision& d = decisions[i];
      if (d.type != 0 || !d.veto.empty() || !d.out_of_envelope.empty() || !std::isfinite(edge(i))) continue;
      if (edge(i) < kClaimantMinEdge_m) continue;
      const auto [it, fresh] = nearest_type0.emplace(detection.candidates[i].plane_index, i);
      if (!fresh && near_end(i) < near_end(it->second)) it->second = i;
    }
  }
  for (std::size_t i = 0; i < n; ++i) {
    ensemble::Decision& d = decisions[i];
    if (!d.is_handle()) continue;
    const int plane = detection.candidates[i].plane_index;
    const std::size_t j = kept.at(plane);
    if (j != i) {
      door_context_veto(d, fmt::format("another {} on this door is nearer its edge (candidate {}, {:.0f} cm against {:.0f} cm)",
                                       decisions[j].is_handle() ? "handle" : "unsure handle answer", j, edge(j) * 100.0,
                                       edge(i) * 100.0));
      continue;
    }
    // Only against an answer wider than tall (a towel bar; not a vertical pull bar, which stands
    // as far from the edge as a deadbolt's thumbturn is near it), near end against near end: a
    // horizontal pull reaches towards the edge, past the fittings there, and a lever reaches from
    // its rose away from it (session 24 measured from the claimant's grasp point: dev3's
    // gen_0300813 lever, 18.9 cm wide at 12.8 cm, then stood farther off than the towel bar's
    // near end, 10.2 cm, and the bar was taken).
    const perception::Candidate& c = detection.candidates[i];
    if (c.extent_m.x() <= c.extent_m.y()) continue;
    const auto t0 = nearest_type0.find(plane);
    if (t0 == nearest_type0.end()) continue;
    const double claimant_near_m = near_end(t0->second), near_end_m = near_end(i);
    if (claimant_near_m + params.one_handle_type0_lead_m <= near_end_m) {
      door_context_veto(d, fmt::format("a candidate of a handle's size answered Type 0 ends {:.0f} cm or more nearer this "
                                       "door's edge than this answer (candidate {}, near ends {:.0f} cm against {:.0f} cm)",
                                       params.one_handle_type0_lead_m * 100.0, t0->second, claimant_near_m * 100.0,
                                       near_end_m * 100.0));
    }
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
    if (std::isfinite(g.top_width_m)) c.top_extent_m = Eigen::Vector2d::Constant(g.top_width_m);
    c.glint_px = g.glint_px;
    if (!perception::implausible_handle_geometry(c, type, params).empty()) return true;
    // The door-context check, where the manifest records the edge distance (since session 10).
    if (params.require_door_edge && g.edge_recorded && !door_edge_within(g.edge_distance_m, door_edge_limit_m(type, params))) return true;
    // The door-opening check, where the manifest records the opening (since session 17).
    return !inside_opening(g.beyond_opening_m, params);
  };
}

ensemble::HandleVeto dataset_geometry_veto(const std::filesystem::path& dataset) {
  return handle_geometry_veto(dataset_detector_params(dataset));
}

perception::DetectorParams detector_params_for(const ensemble::StackedEnsemble& model, perception::DetectorParams params) {
  params.height_image = params.height_image || model.needs_height();
  return params;
}

std::vector<ensemble::Decision> classify_candidates(const ensemble::StackedEnsemble& model,
                                                    const perception::Detection& detection,
                                                    const perception::DetectorParams& params,
                                                    const perception::DoorOpening* opening) {
  // Only candidates inside the operating envelope and of a handle's size go to the ensemble (the
  // detector made no images for the others): an answer for them could never be accepted. Out of
  // the envelope: never accepted (a far view has dozens; a 3 m view of a door, 59). Of no
  // handle's size: answered Type 0 with the reason, as the geometry check would turn any handle
  // answer "unsure".
  std::vector<cv::Mat> images;
  std::vector<std::size_t> classified;
  const bool height = model.needs_height();
  for (std::size_t i = 0; i < detection.candidates.size(); ++i) {
    const auto& c = detection.candidates[i];
    if (!c.out_of_envelope.empty() || !c.implausible.empty() || c.shadow_image.empty()) continue;
    if (height && c.height_image.empty()) {
      throw std::invalid_argument("this ensemble's members read the height image: detect with detector_params_for(model, …)");
    }
    images.push_back(height ? ensemble::candidate_channels(c.shadow_image, c.height_image) : c.shadow_image);
    classified.push_back(i);
  }
  std::vector<ensemble::Decision> decisions(detection.candidates.size());
  // Not classified: Type 0, outputs 0, margin 0 (Decision's defaults), with the reason.
  for (std::size_t i = 0; i < decisions.size(); ++i) {
    const auto& c = detection.candidates[i];
    if (c.out_of_envelope.empty()) decisions[i].veto = !c.implausible.empty() ? c.implausible : "no shadow image";
  }
  cv::Mat sizes;  // only for an ensemble that takes them, or whose margins depend on the kind
  if (model.needs_sizes()) sizes.create(static_cast<int>(classified.size()), ensemble::kSizeInputs, CV_32F);
  for (std::size_t k = 0; k < static_cast<std::size_t>(sizes.rows); ++k) {
    const auto& c = detection.candidates[classified[k]];
    ensemble::size_inputs_row(c.kind == perception::CandidateKind::kSpecular, c.extent_m.x(), c.extent_m.y(), c.extent_m.z(),
                              c.edge_distance_m, sizes.ptr<float>(static_cast<int>(k)));
  }
  std::vector<ensemble::Decision> answered = images.empty() ? std::vector<ensemble::Decision>{} : model.classify(images, sizes);
  for (std::size_t k = 0; k < classified.size(); ++k) decisions[classified[k]] = std::move(answered[k]);
  apply_handle_geometry(detection, params, decisions);
  apply_door_edge(detection, params, decisions);
  if (opening) apply_door_opening(detection, params, *opening, decisions);
  apply_operating_envelope(detection, decisions);
  // Last: only answers that survive every other check compete for their door.
  apply_one_handle_per_door(detection, params, decisions);
  return decisions;
}

}  // namespace doorsim::scenarios
