#include "doorsim/scenarios/suite_report.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <optional>
#include <set>
#include <tuple>
#include <nlohmann/json.hpp>
#include <opencv2/imgproc.hpp>
#include <sstream>

#include "doorsim/core/atomic_write.h"
#include "doorsim/core/csv_field.h"
#include "doorsim/core/image_write.h"
#include "doorsim/core/xml_escape.h"
#include "doorsim/core/rate_stats.h"
#include "doorsim/scenarios/view_perturbation.h"

namespace doorsim::scenarios {
namespace fs = std::filesystem;
using core::clopper_pearson_lower;
using core::clopper_pearson_upper;
using core::views_needed_for_zero;
namespace {

double percentile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const double pos = q * (static_cast<double>(v.size()) - 1.0);
  const std::size_t i = static_cast<std::size_t>(std::floor(pos));
  const double f = pos - static_cast<double>(i);
  return i + 1 < v.size() ? v[i] * (1.0 - f) + v[i + 1] * f : v[i];
}

void add(GroupStats& g, const ViewResult& v, std::vector<double>& errors) {
  ++g.views;
  g.handles += v.handles_in_view;
  g.tp += v.tp;
  g.fp += v.fp;
  g.fp_views += v.fp > 0;
  g.wrong_type += v.wrong_type;
  g.misses += v.misses;
  g.unsure += v.unsure;
  g.out_of_envelope += v.out_of_envelope;
  g.out_of_envelope_views += v.out_of_envelope > 0;
  g.handles_beyond_envelope += v.handles_beyond_envelope;
  g.accepted += v.accepted;
  for (const auto& h : v.fp_hits) g.fp_by_hit[h]++;
  for (const auto& c : v.miss_causes) g.misses_by_cause[c]++;
  errors.insert(errors.end(), v.grasp_errors_m.begin(), v.grasp_errors_m.end());
  g.side_checked += v.side_checked;
  g.side_correct += v.side_correct;
  std::set<std::string> kinds, finishes;  // a view counts once per kind and finish it shows
  for (const auto& h : v.handles) {
    for (auto [split, key, seen] : {std::make_tuple(&g.by_kind, &h.kind, &kinds), std::make_tuple(&g.by_finish, &h.finish, &finishes)}) {
      HandleGroupStats& s = (*split)[*key];
      s.name = *key;
      ++s.handles;
      s.found += h.found;
      if (!h.found) s.misses_by_cause[h.miss_cause]++;
      if (seen->insert(*key).second) ++s.views;
    }
  }
}

void finish(HandleGroupStats& s) {
  s.recall = s.handles ? static_cast<double>(s.found) / s.handles : 0.0;
  s.recall_lower95 = clopper_pearson_lower(s.found, s.handles);
  s.recall_upper95 = clopper_pearson_upper(s.found, s.handles);
}

// min_recall and min_recall_lower_bound over `handles` handles of which `found` were found.
void check_recall(const std::string& prefix, const std::string& what, int found, int handles, double lower95,
                  double upper95, std::optional<double> min_recall, std::optional<double> min_lower,
                  const std::function<void(const std::string&, double, double, bool, std::string)>& check) {
  const double recall = handles ? static_cast<double>(found) / handles : 0.0;
  const std::string figures = fmt::format("{} of {} {} in view found: recall {:.4f} (95% CI {:.4f}–{:.4f})", found,
                                          handles, what, recall, lower95, upper95);
  const std::string none = "no " + what + " in view: recall is undefined";
  if (min_recall) {
    const bool pass = handles > 0 && recall >= *min_recall;
    check(prefix + "min_recall", *min_recall, recall, pass,
          handles ? fmt::format("{} {} {:.4f}", figures, pass ? ">=" : "<", *min_recall) : none);
  }
  if (min_lower) {
    const bool pass = handles > 0 && lower95 >= *min_lower;
    check(prefix + "min_recall_lower_bound", *min_lower, lower95, pass,
          handles ? fmt::format("{}: lower bound {:.4f} {} {:.4f}", figures, lower95, pass ? ">=" : "<", *min_lower) : none);
  }
}

void finish(GroupStats& g, const std::vector<double>& errors, const Gates& gates) {
  g.fp_rate = g.views ? static_cast<double>(g.fp_views) / g.views : 0.0;
  g.fp_rate_upper95 = clopper_pearson_upper(g.fp_views, g.views);
  g.recall = g.handles ? static_cast<double>(g.tp) / g.handles : 0.0;
  g.recall_lower95 = clopper_pearson_lower(g.tp, g.handles);
  g.recall_upper95 = clopper_pearson_upper(g.tp, g.handles);
  g.wrong_type_rate = g.tp + g.wrong_type ? static_cast<double>(g.wrong_type) / (g.tp + g.wrong_type) : 0.0;
  g.grasp_median_m = percentile(errors, 0.5);
  g.grasp_p95_m = percentile(errors, 0.95);
  g.side_accuracy = g.side_checked ? static_cast<double>(g.side_correct) / g.side_checked : 0.0;
  for (auto& [name, s] : g.by_kind) finish(s);
  for (auto& [name, s] : g.by_finish) finish(s);
  const auto check = [&](const std::string& name, double limit, double value, bool pass, std::string reason) {
    g.gates.push_back({name, limit, value, pass, std::move(reason)});
    g.pass = g.pass && pass;
  };
  if (gates.max_fp_rate) {
    const double lim = *gates.max_fp_rate;
    const bool pass = g.fp_rate_upper95 <= lim;
    std::string why = fmt::format("{} of {} views with a false positive: rate {:.4f}, 95% upper bound {:.4f} {} {:.4f}",
                                  g.fp_views, g.views, g.fp_rate, g.fp_rate_upper95, pass ? "<=" : ">", lim);
    if (!pass && g.fp_views == 0) {
      why += fmt::format(" (too few views to show it: {} without a false positive would)", views_needed_for_zero(lim));
    }
    check("max_fp_rate", lim, g.fp_rate_upper95, pass, why);
  }
  if (gates.min_recall) {
    const bool pass = g.handles > 0 && g.recall >= *gates.min_recall;
    check("min_recall", *gates.min_recall, g.recall, pass,
          g.handles ? fmt::format("{} of {} handles in view found: recall {:.4f} (95% CI {:.4f}–{:.4f}) {} {:.4f}", g.tp,
                                  g.handles, g.recall, g.recall_lower95, g.recall_upper95, pass ? ">=" : "<",
                                  *gates.min_recall)
                    : "no handle was in view: recall is undefined");
  }
  if (gates.min_recall_lower_bound) {
    check_recall("", "handles", g.tp, g.handles, g.recall_lower95, g.recall_upper95, std::nullopt,
                 gates.min_recall_lower_bound, check);
  }
  for (auto [split, limits, label] : {std::make_tuple(&g.by_kind, &gates.by_kind, "by_kind"),
                                      std::make_tuple(&g.by_finish, &gates.by_finish, "by_finish")}) {
    for (const auto& [name, hg] : *limits) {
      const auto it = split->find(name);
      const HandleGroupStats none;
      const HandleGroupStats& s = it == split->end() ? none : it->second;
      check_recall(fmt::format("{}.{}.", label, name), name + " handles", s.found, s.handles, s.recall_lower95, s.recall_upper95,
                   hg.min_recall, hg.min_recall_lower_bound, check);
    }
  }
  if (gates.max_grasp_median_m) {
    const bool pass = !errors.empty() && g.grasp_median_m <= *gates.max_grasp_median_m;
    check("max_grasp_error_m.median", *gates.max_grasp_median_m, g.grasp_median_m, pass,
          errors.empty() ? "no handle found: no grasp error to measure"
                         : fmt::format("median grasp point error {:.1f} mm {} {:.1f} mm", g.grasp_median_m * 1e3,
                                       pass ? "<=" : ">", *gates.max_grasp_median_m * 1e3));
  }
  if (gates.max_grasp_p95_m) {
    const bool pass = !errors.empty() && g.grasp_p95_m <= *gates.max_grasp_p95_m;
    check("max_grasp_error_m.p95", *gates.max_grasp_p95_m, g.grasp_p95_m, pass,
          errors.empty() ? "no handle found: no grasp error to measure"
                         : fmt::format("95th percentile grasp point error {:.1f} mm {} {:.1f} mm", g.grasp_p95_m * 1e3,
                                       pass ? "<=" : ">", *gates.max_grasp_p95_m * 1e3));
  }
  if (gates.max_wrong_type_rate) {
    const bool pass = g.wrong_type_rate <= *gates.max_wrong_type_rate;
    check("max_wrong_type_rate", *gates.max_wrong_type_rate, g.wrong_type_rate, pass,
          fmt::format("{} of {} detections on a handle had the wrong type: {:.4f} {} {:.4f}", g.wrong_type,
                      g.tp + g.wrong_type, g.wrong_type_rate, pass ? "<=" : ">", *gates.max_wrong_type_rate));
  }
  if (gates.min_side_accuracy) {
    const bool pass = g.side_checked > 0 && g.side_accuracy >= *gates.min_side_accuracy;
    check("min_side_accuracy", *gates.min_side_accuracy, g.side_accuracy, pass,
          g.side_checked ? fmt::format("side right for {} of {} found handles: {:.4f} {} {:.4f}", g.side_correct,
                                       g.side_checked, g.side_accuracy, pass ? ">=" : "<", *gates.min_side_accuracy)
                         : "no handle found: side accuracy is undefined");
  }
}

nlohmann::json handle_split_json(const std::map<std::string, HandleGroupStats>& split) {
  nlohmann::json out = nlohmann::json::object();
  for (const auto& [name, s] : split) {
    out[name] = {{"views", s.views},
                 {"handles_in_view", s.handles},
                 {"found", s.found},
                 {"misses_by_cause", s.misses_by_cause},
                 {"recall", s.recall},
                 {"recall_ci95", {s.recall_lower95, s.recall_upper95}}};
  }
  return out;
}

nlohmann::json group_json(const GroupStats& g) {
  nlohmann::json gates = nlohmann::json::array();
  for (const auto& c : g.gates)
    gates.push_back({{"gate", c.gate}, {"limit", c.limit}, {"value", c.value}, {"pass", c.pass}, {"reason", c.reason}});
  return {{"name", g.name},
          {"views", g.views},
          {"handles_in_view", g.handles},
          {"true_positives", g.tp},
          {"false_positives", g.fp},
          {"views_with_false_positive", g.fp_views},
          {"false_positives_by_hit", g.fp_by_hit},
          {"misses_by_cause", g.misses_by_cause},
          {"fp_rate", g.fp_rate},
          {"fp_rate_upper95", g.fp_rate_upper95},
          {"wrong_type", g.wrong_type},
          {"wrong_type_rate", g.wrong_type_rate},
          {"misses", g.misses},
          {"unsure", g.unsure},
          {"out_of_envelope", g.out_of_envelope},
          {"views_with_out_of_envelope", g.out_of_envelope_views},
          {"handles_beyond_envelope", g.handles_beyond_envelope},
          {"accepted", g.accepted},
          {"recall", g.recall},
          {"recall_ci95", {g.recall_lower95, g.recall_upper95}},
          {"grasp_error_m", {{"median", g.grasp_median_m}, {"p95", g.grasp_p95_m}}},
          {"side_checked", g.side_checked},
          {"side_correct", g.side_correct},
          {"side_accuracy", g.side_accuracy},
          {"by_kind", handle_split_json(g.by_kind)},
          {"by_finish", handle_split_json(g.by_finish)},
          {"gates", gates},
          {"pass", g.pass}};
}

std::string shell_quote(const std::string& s) {
  if (s.find_first_of(" \t'\"$\\") == std::string::npos && !s.empty()) return s;
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

std::string gates_text(const GroupStats& g) {
  if (g.gates.empty()) return "—";
  std::string out;
  for (const auto& c : g.gates)
    if (!c.pass) out += (out.empty() ? "" : "; ") + c.gate;
  return out.empty() ? "pass" : "**FAIL**: " + out;
}

// A heat map of `value(cell)` over distance (rows) × yaw (columns), with the values written in.
cv::Mat heat_map(const std::string& title, const std::vector<double>& distances, const std::vector<double>& yaws,
                 const std::vector<std::vector<double>>& value, const std::vector<std::vector<int>>& count, bool high_is_good) {
  const int cw = 64, ch = 36, left = 80, top = 56;
  cv::Mat img(top + ch * static_cast<int>(distances.size()) + 30, left + cw * static_cast<int>(yaws.size()) + 10, CV_8UC3,
              cv::Scalar(255, 255, 255));
  cv::putText(img, title, {8, 20}, cv::FONT_HERSHEY_SIMPLEX, 0.5, cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
  cv::putText(img, "yaw (deg)", {left, 40}, cv::FONT_HERSHEY_SIMPLEX, 0.4, cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
  for (std::size_t c = 0; c < yaws.size(); ++c) {
    cv::putText(img, fmt::format("{:.0f}", yaws[c]), {left + static_cast<int>(c) * cw + 20, top - 4},
                cv::FONT_HERSHEY_SIMPLEX, 0.4, cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
  }
  for (std::size_t r = 0; r < distances.size(); ++r) {
    cv::putText(img, fmt::format("{:.2f} m", distances[r]), {6, top + static_cast<int>(r) * ch + 23},
                cv::FONT_HERSHEY_SIMPLEX, 0.4, cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
    for (std::size_t c = 0; c < yaws.size(); ++c) {
      const cv::Rect cell(left + static_cast<int>(c) * cw, top + static_cast<int>(r) * ch, cw - 2, ch - 2);
      if (count[r][c] == 0) {
        cv::rectangle(img, cell, cv::Scalar(220, 220, 220), cv::FILLED);
        continue;
      }
      const double v = std::clamp(value[r][c], 0.0, 1.0);
      // Green for good, red for bad, through yellow.
      const double good = high_is_good ? v : 1.0 - v;
      const cv::Scalar colour(60, 60 + 170 * good, 230 - 170 * good);
      cv::rectangle(img, cell, colour, cv::FILLED);
      cv::putText(img, fmt::format("{:.2f}", value[r][c]), cell.tl() + cv::Point(14, 23), cv::FONT_HERSHEY_SIMPLEX, 0.45,
                  cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
    }
  }
  cv::putText(img, "rows: distance; grey: no view", {8, img.rows - 10}, cv::FONT_HERSHEY_SIMPLEX, 0.4, cv::Scalar(90, 90, 90),
              1, cv::LINE_AA);
  return img;
}

// A group's figures in one paragraph (junit system-out of the provenance cases).
std::string figures_text(const GroupStats& g) {
  std::string t = fmt::format("{} views, {} with a false positive: rate {:.4f}, 95% upper bound {:.4f}\n", g.views,
                              g.fp_views, g.fp_rate, g.fp_rate_upper95);
  t += g.handles ? fmt::format("{} of {} handles in view found: recall {:.4f} (95% bounds {:.4f}–{:.4f})\n", g.tp,
                               g.handles, g.recall, g.recall_lower95, g.recall_upper95)
                 : "no handle in view: recall is undefined\n";
  for (auto [split, label] : {std::make_pair(&g.by_kind, "kind"), std::make_pair(&g.by_finish, "finish")})
    for (const auto& [name, h] : *split)
      t += fmt::format("{} {}: {} of {} found in {} views: recall {:.4f} (95% bounds {:.4f}–{:.4f})\n", label, name,
                       h.found, h.handles, h.views, h.recall, h.recall_lower95, h.recall_upper95);
  return t;
}

std::size_t nearest_index(const std::vector<double>& axis, double v) {
  std::size_t best = 0;
  for (std::size_t i = 1; i < axis.size(); ++i)
    if (std::abs(axis[i] - v) < std::abs(axis[best] - v)) best = i;
  return best;
}

}  // namespace

SuiteReport build_report(const SuiteSpec& suite, const std::vector<ViewResult>& views, const std::string& model,
                         const std::string& filter) {
  SuiteReport r;
  r.suite = suite.name;
  r.sensor = suite.sensor;
  r.model = model;
  r.seed = suite.seed;
  r.filter = filter;
  r.total.name = suite.name;
  std::vector<double> all_errors;
  for (const auto& sc : suite.scenarios) {
    GroupStats g;
    g.name = sc.name;
    std::vector<double> errors;
    for (const auto& v : views)
      if (v.scenario == sc.name) add(g, v, errors), add(r.total, v, all_errors);
    if (g.views == 0) continue;
    finish(g, errors, sc.gates);
    r.pass = r.pass && g.pass;
    r.scenarios.push_back(std::move(g));
  }
  finish(r.total, all_errors, suite.gates);
  r.pass = r.pass && r.total.pass;
  // Per provenance: the known tags in the order of the evaluation discipline, then any other.
  std::map<std::string, std::string> provenance_of_scenario;
  for (const auto& sc : suite.scenarios) provenance_of_scenario[sc.name] = sc.provenance;
  std::map<std::string, std::pair<GroupStats, std::vector<double>>> groups;
  for (const auto& v : views) {
    const auto it = provenance_of_scenario.find(v.scenario);
    const std::string tag = it == provenance_of_scenario.end() ? "unseen" : it->second;
    auto& [g, errors] = groups[tag];
    g.name = tag;
    add(g, v, errors);
  }
  const auto rank = [](const std::string& tag) {
    static const std::vector<std::string> order = {"train", "val", "test", "unseen"};
    return static_cast<int>(std::find(order.begin(), order.end(), tag) - order.begin());
  };
  std::vector<std::string> tags;
  for (const auto& [tag, g] : groups) tags.push_back(tag);
  std::stable_sort(tags.begin(), tags.end(), [&](const auto& a, const auto& b) { return rank(a) < rank(b); });
  for (const auto& tag : tags) {
    auto& [g, errors] = groups[tag];
    finish(g, errors, {});
    r.by_provenance.push_back(std::move(g));
  }
  return r;
}

std::string reproduce_command(const SuiteSpec& suite, const ScenarioSpec& sc, const ViewResult& v, const std::string& model,
                              const std::string& out_dir) {
  std::string cmd = "doorsim detect --scene " + shell_quote(sc.scene_yaml.empty() ? sc.scene_ref : out_dir + "/scene.yaml");
  cmd += " --approach " + shell_quote(fmt::format("{} {} {}", v.distance_m, v.lateral_m, v.yaw_deg));
  switch (sc.head.mode) {
    case HeadSpec::Mode::kJoints: cmd += " --head " + shell_quote(fmt::format("{} {}", sc.head.pan_deg, sc.head.tilt_deg)); break;
    // The joints the door prior gave this view (recorded exactly; detect has no door prior).
    case HeadSpec::Mode::kDoorPrior: cmd += " --head " + shell_quote(fmt::format("{} {}", v.pan_deg, v.tilt_deg)); break;
    case HeadSpec::Mode::kLookAtDoor: cmd += " --look-at-door"; break;
    case HeadSpec::Mode::kLookAtHandle: break;  // detect's default
  }
  const CalibrationError calibration = draw_calibration_error(suite.extrinsics_error, v.sensor_seed);
  if (!calibration.is_zero()) cmd += " --extrinsics-error " + shell_quote(calibration.text());
  if (!suite.detector_file.empty()) cmd += " --params " + shell_quote(suite.detector_file);
  if (!v.door_opening.empty()) cmd += " --door-opening " + shell_quote(v.door_opening);
  cmd += fmt::format(" --sensor {} --seed {} --model {} --out {}", shell_quote(suite.sensor), v.sensor_seed,
                     shell_quote(model), shell_quote(out_dir + "/reproduced"));
  return cmd;
}

std::string write_reports(const SuiteReport& report, const SuiteSpec& suite, const std::vector<ViewResult>& views,
                          const fs::path& out) {
  // report.json
  nlohmann::json j = {{"format", "doorsim.report/1"},
                      {"suite", report.suite},
                      {"seed", report.seed},
                      {"sensor", report.sensor},
                      {"model", report.model},
                      {"filter", report.filter},
                      {"pass", report.pass},
                      {"total", group_json(report.total)}};
  j["scenarios"] = nlohmann::json::array();
  for (const auto& g : report.scenarios) j["scenarios"].push_back(group_json(g));
  j["by_provenance"] = nlohmann::json::array();
  for (const auto& g : report.by_provenance) j["by_provenance"].push_back(group_json(g));
  j["false_positives"] = nlohmann::json::array();
  const auto scenario_of = [&](const std::string& name) -> const ScenarioSpec& {
    for (const auto& s : suite.scenarios)
      if (s.name == name) return s;
    return suite.scenarios.front();
  };
  for (const auto& v : views) {
    for (std::size_t k = 0; k < v.fp_hits.size(); ++k) {
      j["false_positives"].push_back({{"scenario", v.scenario},
                                      {"view", v.view},
                                      {"candidate", v.fp_candidates[k]},
                                      {"hit", v.fp_hits[k]},
                                      {"triage", v.triage},
                                      {"reproduce", reproduce_command(suite, scenario_of(v.scenario), v, report.model,
                                                                      v.triage.empty() ? "triage" : v.triage)}});
    }
  }
  write_text_atomically(out / "report.json", j.dump(2) + "\n");

  // junit.xml: one test case per scenario, and one for the suite's own gates.
  int failures = report.total.pass ? 0 : 1;
  for (const auto& g : report.scenarios) failures += !g.pass;
  std::ostringstream x;
  const std::size_t cases = report.scenarios.size() + 1 + report.by_provenance.size();
  x << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  x << fmt::format("<testsuites name=\"doorsim\" tests=\"{}\" failures=\"{}\">\n", cases, failures);
  x << fmt::format("  <testsuite name=\"{}\" tests=\"{}\" failures=\"{}\">\n", xml_escape(report.suite), cases, failures);
  const auto testcase = [&](const std::string& name, const GroupStats& g) {
    x << fmt::format("    <testcase classname=\"doorsim.{}\" name=\"{}\">\n", xml_escape(report.suite), xml_escape(name));
    std::string text;
    for (const auto& c : g.gates) text += (c.pass ? "pass: " : "FAIL: ") + c.gate + ": " + c.reason + "\n";
    if (!g.pass) {
      std::string first;
      for (const auto& c : g.gates)
        if (!c.pass && first.empty()) first = c.gate + ": " + c.reason;
      x << fmt::format("      <failure message=\"{}\">{}</failure>\n", xml_escape(first), xml_escape(text));
    } else {
      x << fmt::format("      <system-out>{}</system-out>\n",
                       xml_escape(text.empty() ? fmt::format("{} views, no gates\n", g.views) : text));
    }
    x << "    </testcase>\n";
  };
  for (const auto& g : report.scenarios) testcase(g.name, g);
  testcase("(suite gates)", report.total);
  // One case per provenance: its figures (it has no gates of its own, so it passes).
  for (const auto& g : report.by_provenance) {
    x << fmt::format("    <testcase classname=\"doorsim.{}\" name=\"(provenance {})\">\n", xml_escape(report.suite),
                     xml_escape(g.name));
    x << fmt::format("      <system-out>{}</system-out>\n", xml_escape(figures_text(g)));
    x << "    </testcase>\n";
  }
  x << "  </testsuite>\n</testsuites>\n";
  write_text_atomically(out / "junit.xml", x.str());

  // views.csv
  std::ostringstream csv;
  csv << "view,scenario,provenance,pose,repeat,distance_m,lateral_m,yaw_deg,pan_deg,tilt_deg,sensor_seed,handles_in_view,"
         "candidates,accepted,tp,fp,wrong_type,misses,unsure,out_of_envelope,handles_beyond_envelope,grasp_error_max_m,side_checked,side_correct,fp_hits,handles,miss_details\n";
  for (const auto& v : views) {
    double emax = 0;
    for (double e : v.grasp_errors_m) emax = std::max(emax, e);
    std::string hits, handles;
    for (const auto& h : v.fp_hits) hits += (hits.empty() ? "" : ";") + h;
    // kind/finish:found or kind/finish:<miss cause>, per handle in view
    for (const auto& h : v.handles)
      handles += fmt::format("{}{}/{}:{}", handles.empty() ? "" : ";", h.kind, h.finish, h.found ? "found" : h.miss_cause);
    // What the nearest candidate said of each miss, in the order of `handles` ("" where nothing
    // did), " | " between them; empty when nothing said anything.
    std::vector<std::string> details;
    for (const auto& h : v.handles)
      if (!h.found) details.push_back(h.miss_detail);
    const bool any_detail = std::any_of(details.begin(), details.end(), [](const std::string& d) { return !d.empty(); });
    csv << fmt::format("{},{},{},{},{},{:.4f},{:.4f},{:.3f},{:.3f},{:.3f},{},{},{},{},{},{},{},{},{},{},{},{:.4f},{},{},{},{},{}\n",
                       v.view, v.scenario, scenario_of(v.scenario).provenance, v.pose, v.repeat, v.distance_m, v.lateral_m,
                       v.yaw_deg, v.pan_deg, v.tilt_deg, v.sensor_seed, v.handles_in_view, v.candidates, v.accepted, v.tp,
                       v.fp, v.wrong_type, v.misses, v.unsure, v.out_of_envelope, v.handles_beyond_envelope, emax, v.side_checked, v.side_correct, hits, handles,
                       any_detail ? csv_field(fmt::format("{}", fmt::join(details, " | "))) : std::string());
  }
  write_text_atomically(out / "views.csv", csv.str());

  // Heat maps for sweeps.
  std::vector<std::string> maps;
  for (const auto& sc : suite.scenarios) {
    if (!sc.is_sweep || (sc.sweep_distances_m.size() < 2 && sc.sweep_yaws_deg.size() < 2)) continue;
    const std::size_t R = sc.sweep_distances_m.size(), C = sc.sweep_yaws_deg.size();
    std::vector<std::vector<double>> found(R, std::vector<double>(C, 0)), handles = found, fpv = found;
    std::vector<std::vector<int>> n(R, std::vector<int>(C, 0));
    for (const auto& v : views) {
      if (v.scenario != sc.name) continue;
      const std::size_t r = nearest_index(sc.sweep_distances_m, v.distance_m), c = nearest_index(sc.sweep_yaws_deg, v.yaw_deg);
      found[r][c] += v.tp;
      handles[r][c] += v.handles_in_view;
      fpv[r][c] += v.fp > 0;
      n[r][c]++;
    }
    if (std::all_of(n.begin(), n.end(), [](const auto& row) { return std::all_of(row.begin(), row.end(), [](int k) { return k == 0; }); })) continue;
    std::vector<std::vector<double>> recall = found, fp_rate = found;
    std::vector<std::vector<int>> with_handles = n;
    for (std::size_t r = 0; r < R; ++r)
      for (std::size_t c = 0; c < C; ++c) {
        recall[r][c] = handles[r][c] > 0 ? found[r][c] / handles[r][c] : 0.0;
        with_handles[r][c] = handles[r][c] > 0 ? n[r][c] : 0;
        fp_rate[r][c] = n[r][c] ? fpv[r][c] / n[r][c] : 0.0;
      }
    const std::string rname = "heatmap_" + sc.name + "_recall.png", fname = "heatmap_" + sc.name + "_fp.png";
    write_image_atomically(out / rname, heat_map(sc.name + ": recall (handles found / in view)", sc.sweep_distances_m,
                                                 sc.sweep_yaws_deg, recall, with_handles, true));
    write_image_atomically(out / fname, heat_map(sc.name + ": views with a false positive", sc.sweep_distances_m,
                                                 sc.sweep_yaws_deg, fp_rate, n, false));
    maps.push_back(rname);
    maps.push_back(fname);
  }

  // summary.md
  std::ostringstream md;
  md << fmt::format("# doorsim suite `{}`: {}\n\n", report.suite, report.pass ? "PASS" : "**FAIL**");
  md << fmt::format("Seed {}, sensor `{}`, model `{}`{}. {} views, {} handles in view.\n\n", report.seed, report.sensor,
                    report.model, report.filter.empty() ? "" : ", scenarios matching `" + report.filter + "`",
                    report.total.views, report.total.handles);
  md << "False positives come first: an accepted Type 1/2 detection that matches no handle sends the arm at something "
        "that is not one. FP views: views with at least one; the bound is the one-sided 95% Clopper–Pearson upper bound "
        "of their rate.\n\n";
  md << "| scenario | views | FP views (rate, 95% bound) | recall (found/in view) | wrong type | unsure | grasp error "
        "median / p95 | side | gates |\n|---|---|---|---|---|---|---|---|---|\n";
  const auto row = [&](const GroupStats& g, bool bold) {
    const std::string b = bold ? "**" : "";
    // "–" where a figure is undefined: no handle in view, none found, no side judged.
    const std::string recall = g.handles ? fmt::format("{:.3f} ({}/{})", g.recall, g.tp, g.handles) : "–";
    const std::string grasp = g.tp ? fmt::format("{:.1f} / {:.1f} mm", g.grasp_median_m * 1e3, g.grasp_p95_m * 1e3) : "–";
    const std::string side = g.side_checked ? fmt::format("{:.3f}", g.side_accuracy) : "–";
    md << fmt::format("| {}{}{} | {} | {} ({:.3f}, ≤ {:.3f}) | {} | {} | {} | {} | {} | {} |\n", b, g.name, b, g.views,
                      g.fp_views, g.fp_rate, g.fp_rate_upper95, recall, g.wrong_type, g.unsure, grasp, side, gates_text(g));
  };
  for (const auto& g : report.scenarios) row(g, false);
  row(report.total, true);
  md << "\n";
  md << fmt::format("Out of envelope (farther than the detector's max_range_m, or outside the handle height band after "
                    "the camera pose's uncertainty): {} candidate(s) in {} view(s), never accepted, neither answers nor "
                    "false positives; {} handle(s) in the image beyond the envelope, not counted in recall.\n\n",
                    report.total.out_of_envelope, report.total.out_of_envelope_views,
                    report.total.handles_beyond_envelope);
  // The same totals split by provenance, by handle kind and by finish.
  const auto recall_cell = [](int found, int handles, double recall, double lo, double hi) {
    return handles ? fmt::format("{:.3f} ({}/{}; {:.3f}–{:.3f})", recall, found, handles, lo, hi) : std::string("–");
  };
  md << "## By provenance\n\nRecall with its one-sided 95% Clopper–Pearson lower and upper bounds; FP views with the "
        "95% upper bound of their rate.\n\n| provenance | views | handles in view | found | recall (found/in view; 95% "
        "bounds) | FP views (rate, 95% bound) |\n|---|---|---|---|---|---|\n";
  for (const auto& g : report.by_provenance) {
    md << fmt::format("| {} | {} | {} | {} | {} | {} ({:.3f}, ≤ {:.3f}) |\n", g.name, g.views, g.handles, g.tp,
                      recall_cell(g.tp, g.handles, g.recall, g.recall_lower95, g.recall_upper95), g.fp_views, g.fp_rate,
                      g.fp_rate_upper95);
  }
  md << "\n";
  for (auto [split, title, column] : {std::make_tuple(&report.total.by_kind, "By handle kind", "kind"),
                                      std::make_tuple(&report.total.by_finish, "By finish", "finish")}) {
    if (split->empty()) continue;
    md << fmt::format("## {}\n\n| {} | views | handles in view | found | recall (found/in view; 95% bounds) | misses |\n"
                      "|---|---|---|---|---|---|\n", title, column);
    for (const auto& [name, h] : *split) {
      md << fmt::format("| {} | {} | {} | {} | {} | {} |\n", name, h.views, h.handles, h.found,
                        recall_cell(h.found, h.handles, h.recall, h.recall_lower95, h.recall_upper95), h.handles - h.found);
    }
    md << "\n";
  }
  std::vector<const GateCheck*> failed;
  for (const auto& g : report.scenarios)
    for (const auto& c : g.gates)
      if (!c.pass) failed.push_back(&c);
  for (const auto& c : report.total.gates)
    if (!c.pass) failed.push_back(&c);
  if (!failed.empty()) {
    md << "## Failed gates\n\n";
    for (const auto& g : report.scenarios)
      for (const auto& c : g.gates)
        if (!c.pass) md << fmt::format("- `{}` {}: {}\n", g.name, c.gate, c.reason);
    for (const auto& c : report.total.gates)
      if (!c.pass) md << fmt::format("- suite {}: {}\n", c.gate, c.reason);
    md << "\n";
  }
  if (report.total.misses > 0) {
    md << "## Misses by cause\n\n| cause | misses |\n|---|---|\n";
    for (const auto& [cause, k] : report.total.misses_by_cause) md << fmt::format("| {} | {} |\n", cause, k);
    md << "\n";
  }
  if (report.total.fp > 0) {
    md << "## False positives by what they hit\n\n| hit | false positives |\n|---|---|\n";
    for (const auto& [hit, k] : report.total.fp_by_hit) md << fmt::format("| {} | {} |\n", hit, k);
    md << "\n## Triage (cloud, overlay and shadow image in each folder)\n\n";
    for (const auto& f : j["false_positives"]) {
      md << fmt::format("- `{}` view {} candidate {} ({}): `{}`\n  `{}`\n", f["scenario"].get<std::string>(),
                        f["view"].get<int>(), f["candidate"].get<int>(), f["hit"].get<std::string>(),
                        f["triage"].get<std::string>(), f["reproduce"].get<std::string>());
    }
    md << "\n";
  }
  if (!maps.empty()) {
    md << "## Heat maps\n\n";
    for (const auto& m : maps) md << fmt::format("![{}]({})\n", m, m);
    md << "\n";
  }
  write_text_atomically(out / "summary.md", md.str());
  return md.str();
}

}  // namespace doorsim::scenarios
