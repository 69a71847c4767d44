#include "doorsim/reports/compare.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <set>

#include "doorsim/core/input_error.h"

namespace doorsim::reports {
namespace {

using scenarios::ViewResult;

struct HandleState {
  const scenarios::HandleOutcome* outcome = nullptr;
  double grasp_m = -1;  ///< when found
};

// A view's handles by name, each with its grasp error: grasp_errors_m holds one error per true
// positive in truth order, and `handles` lists the handles in view in truth order.
std::map<std::string, HandleState> handles_of(const ViewResult& v) {
  std::map<std::string, HandleState> out;
  std::size_t k = 0;
  for (const auto& h : v.handles) {
    HandleState s{&h, -1};
    if (h.found && k < v.grasp_errors_m.size()) s.grasp_m = v.grasp_errors_m[k++];
    out[h.name] = s;
  }
  return out;
}

void check_same_view(const ViewResult& b, const ViewResult& n, const std::string& label) {
  const auto fail = [&](const std::string& key, const std::string& value, const std::string& base_value) {
    throw InputError(label, fmt::format("view {}.{}", n.view, key), value,
                     fmt::format("BASE has {}: the runs' views do not line up", base_value));
  };
  if (b.view != n.view) fail("view", std::to_string(n.view), std::to_string(b.view));
  if (b.scenario != n.scenario) fail("scenario", n.scenario, b.scenario);
  if (b.pose != n.pose) fail("pose", std::to_string(n.pose), std::to_string(b.pose));
  if (b.repeat != n.repeat) fail("repeat", std::to_string(n.repeat), std::to_string(b.repeat));
  if (b.sensor_seed != n.sensor_seed) fail("sensor_seed", std::to_string(n.sensor_seed), std::to_string(b.sensor_seed));
}

// Adds a view pair (and its change, when it changed) to a group's totals.
void add(GroupComparison& g, const ViewResult& b, const ViewResult& n, const ViewChange* change, int paired_handles,
         int base_found, int new_found) {
  ++g.views;
  g.base_fp_views += b.fp > 0;
  g.new_fp_views += n.fp > 0;
  g.base_wrong_type += b.wrong_type;
  g.new_wrong_type += n.wrong_type;
  g.handles += paired_handles;
  g.base_found += base_found;
  g.new_found += new_found;
  if (!change) return;
  g.gained_fp += change->gained_fp();
  g.lost_fp += change->lost_fp();
  g.newly_missed += static_cast<int>(change->newly_missed.size());
  g.newly_found += static_cast<int>(change->newly_found.size());
  for (const auto& gc : change->grasp_changes) (gc.new_m > gc.base_m ? g.grasp_worse : g.grasp_better)++;
  g.worse_views += change->worse();
  g.better_views += change->better();
}

void finish(GroupComparison& g) {
  g.fp_test = mcnemar(g.lost_fp, g.gained_fp);
  g.recall_test = mcnemar(g.newly_missed, g.newly_found);
}

}  // namespace

bool ViewChange::worse() const {
  if (gained_fp() || !newly_missed.empty() || new_wrong_type > base_wrong_type) return true;
  return std::any_of(grasp_changes.begin(), grasp_changes.end(), [](const auto& g) { return g.new_m > g.base_m; });
}

bool ViewChange::better() const {
  if (lost_fp() || !newly_found.empty() || new_wrong_type < base_wrong_type) return true;
  return std::any_of(grasp_changes.begin(), grasp_changes.end(), [](const auto& g) { return g.new_m < g.base_m; });
}

Comparison compare_views(const std::vector<ViewResult>& base, const std::vector<ViewResult>& now,
                         const std::map<std::string, std::string>& provenance, const CompareOptions& options,
                         const std::string& base_label, const std::string& new_label) {
  if (base.size() != now.size()) {
    throw InputError(new_label, "views", std::to_string(now.size()),
                     fmt::format("{} has {} views: the runs' views do not line up", base_label, base.size()));
  }
  Comparison c;
  c.options = options;
  c.total.name = "all";
  std::map<std::string, GroupComparison> scenario_groups, provenance_groups;
  std::vector<std::string> scenario_order;
  for (std::size_t i = 0; i < base.size(); ++i) {
    const ViewResult& b = base[i];
    const ViewResult& n = now[i];
    check_same_view(b, n, new_label);
    const auto it = provenance.find(b.scenario);
    const std::string tag = it == provenance.end() ? "unseen" : it->second;

    ViewChange ch;
    ch.view = b.view;
    ch.scenario = b.scenario;
    ch.provenance = tag;
    ch.pose = b.pose, ch.repeat = b.repeat;
    ch.distance_m = n.distance_m, ch.lateral_m = n.lateral_m, ch.yaw_deg = n.yaw_deg;
    ch.sensor_seed = n.sensor_seed;
    ch.base_fp = b.fp, ch.new_fp = n.fp;
    ch.base_fp_hits = b.fp_hits, ch.new_fp_hits = n.fp_hits;
    ch.base_wrong_type = b.wrong_type, ch.new_wrong_type = n.wrong_type;
    ch.base_triage = b.triage, ch.new_triage = n.triage;
    // Handles paired by name; a handle in view in one run only counts as not found in the other.
    const auto hb = handles_of(b), hn = handles_of(n);
    std::set<std::string> names;
    for (const auto& [name, s] : hb) names.insert(name);
    for (const auto& [name, s] : hn) names.insert(name);
    int base_found = 0, new_found = 0;
    for (const auto& name : names) {
      const auto ib = hb.find(name), in = hn.find(name);
      const bool fb = ib != hb.end() && ib->second.outcome->found;
      const bool fn = in != hn.end() && in->second.outcome->found;
      base_found += fb;
      new_found += fn;
      const scenarios::HandleOutcome& o = *(in != hn.end() ? in->second.outcome : ib->second.outcome);
      if (fb && !fn) ch.newly_missed.push_back({name, o.kind, o.finish, in != hn.end() ? o.miss_cause : "not in view"});
      if (!fb && fn) {
        const std::string cause = ib != hb.end() ? ib->second.outcome->miss_cause : "not in view";
        ch.newly_found.push_back({name, o.kind, o.finish, cause});
      }
      if (fb && fn && std::abs(in->second.grasp_m - ib->second.grasp_m) > options.grasp_threshold_m) {
        ch.grasp_changes.push_back({name, ib->second.grasp_m, in->second.grasp_m});
      }
    }
    const bool changed = b.fp != n.fp || !ch.newly_missed.empty() || !ch.newly_found.empty() ||
                         b.wrong_type != n.wrong_type || !ch.grasp_changes.empty() || b.fp_hits != n.fp_hits;
    const int paired = static_cast<int>(names.size());
    if (!scenario_groups.count(b.scenario)) scenario_order.push_back(b.scenario);
    GroupComparison& sg = scenario_groups[b.scenario];
    GroupComparison& pg = provenance_groups[tag];
    sg.name = b.scenario, pg.name = tag;
    for (GroupComparison* g : {&c.total, &sg, &pg}) add(*g, b, n, changed ? &ch : nullptr, paired, base_found, new_found);
    if (changed) c.changes.push_back(std::move(ch));
  }
  finish(c.total);
  for (const auto& name : scenario_order) {
    finish(scenario_groups[name]);
    c.by_scenario.push_back(scenario_groups[name]);
  }
  // Provenance tags in the evaluation discipline's order, then any other alphabetically.
  static const std::vector<std::string> order = {"train", "val", "test", "unseen"};
  std::vector<std::string> tags;
  for (const auto& [tag, g] : provenance_groups) tags.push_back(tag);
  std::stable_sort(tags.begin(), tags.end(), [](const auto& a, const auto& b) {
    return std::find(order.begin(), order.end(), a) - order.begin() < std::find(order.begin(), order.end(), b) - order.begin();
  });
  for (const auto& tag : tags) {
    finish(provenance_groups[tag]);
    c.by_provenance.push_back(provenance_groups[tag]);
  }

  const GroupComparison& t = c.total;
  if (t.gained_fp > options.max_new_fp_views) {
    c.fp_fail = true;
    c.reasons.push_back(fmt::format("views that gained a false positive: {} (at most {} allowed; {} lost one; McNemar p = {:.4g})",
                                    t.gained_fp, options.max_new_fp_views, t.lost_fp, t.fp_test.p));
  }
  if (t.newly_missed > t.newly_found && t.recall_test.p < options.alpha) {
    c.recall_fail = true;
    c.reasons.push_back(fmt::format("recall dropped {:.4f} → {:.4f}: {} handles newly missed, {} newly found; McNemar p = "
                                    "{:.4g} < {}",
                                    t.base_recall(), t.new_recall(), t.newly_missed, t.newly_found, t.recall_test.p,
                                    options.alpha));
  }
  return c;
}

Comparison compare_runs(const RunFolder& base, const RunFolder& now, const CompareOptions& options) {
  if (base.suite != now.suite) {
    throw InputError((now.dir / "report.json").string(), "suite", now.suite,
                     fmt::format("BASE ({}) ran suite {}: compare runs of one suite", base.dir.string(), base.suite));
  }
  // Scenario → provenance: NEW's views.csv, BASE's for any scenario NEW does not name.
  std::map<std::string, std::string> provenance = base.provenance;
  for (const auto& [k, v] : now.provenance) provenance[k] = v;
  Comparison c = compare_views(base.views, now.views, provenance, options, base.views_file.string(), now.views_file.string());
  c.suite = now.suite;
  c.base_dir = base.dir.string();
  c.new_dir = now.dir.string();
  c.base_suite_hash = base.suite_hash;
  c.new_suite_hash = now.suite_hash;
  c.base_model = base.model;
  c.new_model = now.model;
  return c;
}

}  // namespace doorsim::reports
