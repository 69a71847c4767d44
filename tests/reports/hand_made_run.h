#pragma once
// Run folders made by hand: a small suite (a sweep with heat maps, a door, a wall without
// handles), hand-made view records, and the real report writers, so the reports module can be
// tested without rendering anything.
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "doorsim/reports/html.h"
#include "doorsim/scenarios/suite_report.h"
#include "doorsim/scenarios/suite_runner.h"

namespace doorsim::testing {

/// A view of `scenario` with the handles named (found or missed) and `fp` false positives.
inline scenarios::ViewResult view(int index, const std::string& scenario, int fp,
                                  const std::vector<std::pair<std::string, bool>>& handles, double grasp_m = 0.005) {
  scenarios::ViewResult v;
  v.view = index;
  v.scenario = scenario;
  v.pose = index;
  v.sensor_seed = 1000 + static_cast<std::uint64_t>(index);
  v.distance_m = 0.9;
  v.fp = fp;
  for (int k = 0; k < fp; ++k) v.fp_hits.push_back("light_switch"), v.fp_candidates.push_back(k);
  v.accepted = fp;
  for (const auto& [name, found] : handles) {
    scenarios::HandleOutcome h{name, "lever", "chrome", found, found ? "" : "type 0"};
    v.handles.push_back(h);
    ++v.handles_in_view;
    if (found) {
      ++v.tp, ++v.accepted, ++v.side_checked, ++v.side_correct;
      v.grasp_errors_m.push_back(grasp_m);
    } else {
      ++v.misses;
      v.miss_causes.push_back(h.miss_cause);
    }
  }
  return v;
}

/// The suite the hand-made views belong to: `door` (test), `sweep` (a 2 × 3 sweep, val) and
/// `wall` (no handle, unseen).
inline scenarios::SuiteSpec hand_made_suite(const std::string& name = "handmade") {
  scenarios::SuiteSpec s;
  s.name = name;
  s.file = name + ".yaml";
  s.hash = "00000000000000aa";
  s.extrinsics_error = {0, 0};
  for (const char* n : {"door", "sweep", "wall"}) {
    scenarios::ScenarioSpec sc;
    sc.name = n;
    sc.scene_ref = std::string("oak_") + n;
    sc.provenance = std::string(n) == "door" ? "test" : std::string(n) == "sweep" ? "val" : "unseen";
    if (sc.name == "sweep") {
      sc.is_sweep = true;
      sc.sweep_distances_m = {0.8, 1.2};
      sc.sweep_yaws_deg = {-20, 0, 20};
    }
    s.scenarios.push_back(sc);
  }
  return s;
}

/// 4 door views, 6 sweep views (one per cell), 2 wall views. `fp_views`: view indices given a
/// false positive; `missed`: view indices whose handle is missed.
inline std::vector<scenarios::ViewResult> hand_made_views(const std::vector<int>& fp_views, const std::vector<int>& missed) {
  const auto has = [](const std::vector<int>& v, int i) { return std::find(v.begin(), v.end(), i) != v.end(); };
  std::vector<scenarios::ViewResult> out;
  for (int i = 0; i < 12; ++i) {
    const std::string sc = i < 4 ? "door" : i < 10 ? "sweep" : "wall";
    std::vector<std::pair<std::string, bool>> handles;
    if (sc != "wall") handles.push_back({sc + "_lever", !has(missed, i)});
    auto v = view(i, sc, has(fp_views, i) ? 1 : 0, handles);
    if (sc == "sweep") {
      v.distance_m = (i - 4) / 3 ? 1.2 : 0.8;
      v.yaw_deg = -20 + 20 * ((i - 4) % 3);
    }
    out.push_back(v);
  }
  return out;
}

/// A run folder as `doorsim run` leaves it: reports, the shard file, a triage folder (overlay and
/// shadow image, reproduce.txt) per view with a false positive or a miss, and report.html.
/// `colour` tints the overlays so BASE's and NEW's differ.
inline void write_hand_made_run(const std::filesystem::path& out, const scenarios::SuiteSpec& suite,
                                std::vector<scenarios::ViewResult> views, const cv::Scalar& colour = {200, 120, 40}) {
  std::filesystem::create_directories(out);
  for (auto& v : views) {
    if (v.fp == 0 && v.misses == 0) continue;
    v.triage = "triage/" + v.scenario + "_v" + std::to_string(v.view);
    const auto dir = out / v.triage;
    std::filesystem::create_directories(dir);
    cv::Mat overlay(240, 320, CV_8UC3, cv::Scalar(235, 235, 235));
    cv::rectangle(overlay, {40, 40, 240, 160}, colour, cv::FILLED);
    cv::circle(overlay, {160, 120}, 30, {40, 40, 255}, 4);
    cv::imwrite((dir / "overlay.png").string(), overlay);
    cv::Mat shadow(66, 66, CV_8UC1, cv::Scalar(0));
    cv::circle(shadow, {33, 33}, 20, 255, cv::FILLED);
    cv::imwrite((dir / "shadow_00.png").string(), shadow);
    std::ofstream(dir / "reproduce.txt") << "doorsim detect --scene oak_" << v.scenario << " --seed " << v.sensor_seed << "\n";
  }
  const auto report = scenarios::build_report(suite, views, "default", "");
  scenarios::write_reports(report, suite, views, out);
  scenarios::RunOptions o;
  o.model = "default";
  scenarios::write_shard_file(suite, o, views, out);
  reports::write_run_html(report, suite, views, out);
}

}  // namespace doorsim::testing
