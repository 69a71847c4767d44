#include "doorsim/scenarios/hand_labels.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include "doorsim/core/input_error.h"
#include "doorsim/scenarios/miss_cause.h"

namespace doorsim::scenarios {
namespace {

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> cells;
  std::string cell;
  std::istringstream in(line);
  while (std::getline(in, cell, ',')) cells.push_back(cell);
  if (!line.empty() && line.back() == ',') cells.emplace_back();
  for (auto& c : cells) {
    const auto b = c.find_first_not_of(" \t\r"), e = c.find_last_not_of(" \t\r");
    c = b == std::string::npos ? std::string() : c.substr(b, e - b + 1);
  }
  return cells;
}

}  // namespace

std::map<std::string, FrameLabels> load_hand_labels(const std::filesystem::path& csv) {
  std::ifstream in(csv);
  if (!in) throw InputError(csv.string(), "", "", "cannot read the labels file");
  const std::string file = csv.string();
  std::string line;
  int n = 0;
  bool header = false;
  // The header, skipping blank lines and # comments.
  while (!header && std::getline(in, line)) {
    ++n;
    const auto cells = split(line);
    if (cells.empty() || cells[0].empty() || cells[0][0] == '#') continue;
    if (cells != std::vector<std::string>{"frame", "u_px", "v_px", "type"}) {
      throw InputError(file + ":" + std::to_string(n), "header", "'" + line + "'", "expected frame,u_px,v_px,type");
    }
    header = true;
  }
  if (!header) throw InputError(file, "header", "", "empty labels file (expected the header frame,u_px,v_px,type)");
  std::map<std::string, FrameLabels> labels;
  while (std::getline(in, line)) {
    ++n;
    const auto cells = split(line);
    if (cells.empty() || (cells.size() == 1 && cells[0].empty()) || (!cells[0].empty() && cells[0][0] == '#')) continue;
    const std::string where = file + ":" + std::to_string(n);
    if (cells.size() != 4) {
      throw InputError(where, "row", "'" + line + "'", fmt::format("{} fields, expected 4 (frame,u_px,v_px,type)", cells.size()));
    }
    if (cells[0].empty()) throw InputError(where, "frame", "''", "empty frame name");
    FrameLabels& f = labels[cells[0]];
    if (cells[3] == "none") {
      if (!cells[1].empty() || !cells[2].empty()) throw InputError(where, "u_px/v_px", "'" + cells[1] + "," + cells[2] + "'", "a \"none\" frame has no pixel: leave them empty");
      if (!f.handles.empty()) throw InputError(where, "type", "none", "frame '" + cells[0] + "' also has handle labels");
      f.no_handle = true;
      continue;
    }
    if (f.no_handle) throw InputError(where, "frame", "'" + cells[0] + "'", "labelled \"none\" on an earlier line and here with a handle");
    HandLabel h;
    h.line = n;
    const auto number = [&](const std::string& key, const std::string& text) {
      std::size_t used = 0;
      double x = 0;
      try {
        x = std::stod(text, &used);
      } catch (const std::exception&) {
        used = 0;
      }
      if (text.empty() || used != text.size() || !std::isfinite(x) || x < -0.5 || x > 100000) {
        throw InputError(where, key, "'" + text + "'", "expected a pixel coordinate (a number >= -0.5)");
      }
      return x;
    };
    h.u_px = number("u_px", cells[1]);
    h.v_px = number("v_px", cells[2]);
    if (cells[3] == "1" || cells[3] == "2") {
      h.type = cells[3][0] - '0';
    } else {
      throw InputError(where, "type", "'" + cells[3] + "'", "expected 1 (knob), 2 (lever or bar) or none");
    }
    f.handles.push_back(h);
  }
  if (labels.empty()) throw InputError(file, "", "", "no labelled frame");
  return labels;
}

LabelScore score_against_labels(const perception::Detection& det, const std::vector<ensemble::Decision>& decisions,
                                const Eigen::Isometry3d& X_BC, const robot_model::CameraIntrinsics& k,
                                const FrameLabels& labels, double radius_px) {
  LabelScore s;
  const Eigen::Isometry3d X_CB = X_BC.inverse();
  const std::size_t n = std::min(det.candidates.size(), decisions.size());
  for (std::size_t c = 0; c < n; ++c) {
    const Eigen::Vector3d p_C = X_CB * det.candidates[c].p_BG;
    s.candidate_px.push_back(p_C.z() > 0 ? k.project(p_C) : std::nullopt);
  }
  const auto distance_px = [&](std::size_t c, const HandLabel& h) {
    if (!s.candidate_px[c]) return 1e9;
    return (*s.candidate_px[c] - Eigen::Vector2d(h.u_px, h.v_px)).norm();
  };
  // Each accepted answer: nearest label within the radius, if any.
  for (std::size_t c = 0; c < n; ++c) {
    const ensemble::Decision& d = decisions[c];
    if (!d.out_of_envelope.empty()) ++s.out_of_envelope;
    if (!d.is_handle()) continue;
    ++s.accepted;
    int nearest = -1;
    double best = radius_px;
    for (std::size_t h = 0; h < labels.handles.size(); ++h) {
      const double e = distance_px(c, labels.handles[h]);
      if (e <= best) best = e, nearest = static_cast<int>(h);
    }
    if (nearest < 0) {
      ++s.fp;
      s.fp_candidates.push_back(static_cast<int>(c));
      continue;
    }
    ++s.correct;
    if (d.type != labels.handles[nearest].type) ++s.wrong_type;
  }
  // Each label: found when an accepted answer of its type is within the radius; else why not
  // (the cause nearest to a find among the candidates within the radius).
  for (std::size_t h = 0; h < labels.handles.size(); ++h) {
    const HandLabel& l = labels.handles[h];
    bool found = false;
    int cause = 0;
    for (std::size_t c = 0; c < n; ++c) {
      if (distance_px(c, l) > radius_px) continue;
      const ensemble::Decision& d = decisions[c];
      if (d.is_handle() && d.type == l.type) found = true;
      cause = std::max(cause, miss_cause_rank(d));
    }
    if (found) {
      ++s.found;
    } else {
      s.missed_labels.push_back(static_cast<int>(h));
      s.miss_causes.emplace_back(miss_cause_name(cause));
    }
  }
  return s;
}

}  // namespace doorsim::scenarios
