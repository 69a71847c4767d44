#include "doorsim/reports/compare_writer.h"

#include <fmt/format.h>

#include <fstream>
#include <sstream>

#include "doorsim/core/atomic_write.h"
#include "doorsim/core/input_error.h"
#include "doorsim/reports/html.h"

namespace doorsim::reports {
namespace fs = std::filesystem;
namespace {

nlohmann::json test_json(const McNemar& m) { return {{"b", m.b}, {"c", m.c}, {"p", m.p}}; }

nlohmann::json group_json(const GroupComparison& g) {
  return {{"name", g.name},
          {"views", g.views},
          {"fp_views", {{"base", g.base_fp_views}, {"new", g.new_fp_views}, {"gained", g.gained_fp}, {"lost", g.lost_fp}}},
          {"handles", g.handles},
          {"found", {{"base", g.base_found}, {"new", g.new_found}, {"newly_missed", g.newly_missed}, {"newly_found", g.newly_found}}},
          {"recall", {{"base", g.base_recall()}, {"new", g.new_recall()}}},
          {"wrong_type", {{"base", g.base_wrong_type}, {"new", g.new_wrong_type}}},
          {"grasp_changes", {{"worse", g.grasp_worse}, {"better", g.grasp_better}}},
          {"views_worse", g.worse_views},
          {"views_better", g.better_views},
          {"mcnemar_fp_views", test_json(g.fp_test)},
          {"mcnemar_recall", test_json(g.recall_test)}};
}

nlohmann::json handles_json(const std::vector<HandleChange>& hs) {
  nlohmann::json out = nlohmann::json::array();
  for (const auto& h : hs) out.push_back({{"name", h.name}, {"kind", h.kind}, {"finish", h.finish}, {"miss_cause", h.miss_cause}});
  return out;
}

std::string signed_count(int base, int now) { return base == now ? std::to_string(now) : fmt::format("{} → {}", base, now); }

std::string recall_text(int found, int handles) {
  return handles ? fmt::format("{:.3f} ({}/{})", static_cast<double>(found) / handles, found, handles) : "–";
}

std::string p_text(const McNemar& m) { return m.b + m.c ? fmt::format("{:.4g} (b {}, c {})", m.p, m.b, m.c) : "– (no change)"; }

}  // namespace

std::string triage_name(const ViewChange& v) { return fmt::format("{}_v{:06d}", v.scenario, v.view); }

nlohmann::json comparison_json(const Comparison& c) {
  nlohmann::json j = {{"format", "doorsim.compare/1"},
                      {"suite", c.suite},
                      {"base", {{"dir", c.base_dir}, {"suite_hash", c.base_suite_hash}, {"model", c.base_model}}},
                      {"new", {{"dir", c.new_dir}, {"suite_hash", c.new_suite_hash}, {"model", c.new_model}}},
                      {"options",
                       {{"grasp_threshold_m", c.options.grasp_threshold_m},
                        {"max_new_fp_views", c.options.max_new_fp_views},
                        {"alpha", c.options.alpha}}},
                      {"pass", c.pass()},
                      {"reasons", c.reasons},
                      {"total", group_json(c.total)}};
  j["by_scenario"] = nlohmann::json::array();
  for (const auto& g : c.by_scenario) j["by_scenario"].push_back(group_json(g));
  j["by_provenance"] = nlohmann::json::array();
  for (const auto& g : c.by_provenance) j["by_provenance"].push_back(group_json(g));
  j["changes"] = nlohmann::json::array();
  for (const auto& v : c.changes) {
    nlohmann::json grasp = nlohmann::json::array();
    for (const auto& g : v.grasp_changes) grasp.push_back({{"handle", g.handle}, {"base_m", g.base_m}, {"new_m", g.new_m}});
    j["changes"].push_back({{"view", v.view},
                            {"scenario", v.scenario},
                            {"provenance", v.provenance},
                            {"pose", v.pose},
                            {"repeat", v.repeat},
                            {"approach", {v.distance_m, v.lateral_m, v.yaw_deg}},
                            {"sensor_seed", v.sensor_seed},
                            {"worse", v.worse()},
                            {"better", v.better()},
                            {"fp", {{"base", v.base_fp}, {"new", v.new_fp}}},
                            {"fp_hits", {{"base", v.base_fp_hits}, {"new", v.new_fp_hits}}},
                            {"gained_fp", v.gained_fp()},
                            {"lost_fp", v.lost_fp()},
                            {"newly_missed", handles_json(v.newly_missed)},
                            {"newly_found", handles_json(v.newly_found)},
                            {"wrong_type", {{"base", v.base_wrong_type}, {"new", v.new_wrong_type}}},
                            {"grasp_changes", grasp},
                            {"triage", v.worse() ? "triage/" + triage_name(v) : ""}});
  }
  return j;
}

std::string comparison_markdown(const Comparison& c) {
  std::ostringstream md;
  const GroupComparison& t = c.total;
  md << fmt::format("# doorsim compare `{}`: {}\n\n", c.suite, c.pass() ? "PASS" : "**FAIL**");
  md << fmt::format("BASE `{}` (model `{}`, suite hash {}), NEW `{}` (model `{}`, suite hash {}). {} views paired, {} "
                    "handles paired; {} views changed: {} worse, {} better.\n\n",
                    c.base_dir, c.base_model, c.base_suite_hash, c.new_dir, c.new_model, c.new_suite_hash, t.views,
                    t.handles, c.changes.size(), t.worse_views, t.better_views);
  for (const auto& r : c.reasons) md << "- **FAIL**: " << r << "\n";
  if (!c.reasons.empty()) md << "\n";
  md << "McNemar's exact test (two-sided) on the paired views (a false positive or not) and the paired handles (found "
        "or not): b = discordant pairs with the outcome in BASE only, c = in NEW only.\n\n";
  const auto table = [&](const std::string& column, const std::vector<GroupComparison>& groups, bool with_total) {
    md << fmt::format("| {} | views | FP views BASE → NEW | gained FP | lost FP | FP McNemar p | recall BASE | recall "
                      "NEW | newly missed | newly found | recall McNemar p | wrong type | grasp worse / better |\n"
                      "|---|---|---|---|---|---|---|---|---|---|---|---|---|\n",
                      column);
    const auto row = [&](const GroupComparison& g, bool bold) {
      const std::string b = bold ? "**" : "";
      md << fmt::format("| {}{}{} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} / {} |\n", b, g.name, b, g.views,
                        signed_count(g.base_fp_views, g.new_fp_views), g.gained_fp, g.lost_fp, p_text(g.fp_test),
                        recall_text(g.base_found, g.handles), recall_text(g.new_found, g.handles), g.newly_missed,
                        g.newly_found, p_text(g.recall_test), signed_count(g.base_wrong_type, g.new_wrong_type),
                        g.grasp_worse, g.grasp_better);
    };
    for (const auto& g : groups) row(g, false);
    if (with_total) row(t, true);
    md << "\n";
  };
  md << "## By scenario\n\n";
  table("scenario", c.by_scenario, true);
  md << "## By provenance\n\n";
  table("provenance", c.by_provenance, false);
  const auto list = [&](const std::string& title, bool worse) {
    std::ostringstream items;
    for (const auto& v : c.changes) {
      if (worse ? !v.worse() : (v.worse() || !v.better())) continue;
      std::string what;
      const auto add = [&](const std::string& s) { what += (what.empty() ? "" : "; ") + s; };
      if (v.gained_fp()) add("gained a false positive");
      if (v.lost_fp()) add("lost its false positive");
      if (!v.gained_fp() && !v.lost_fp() && v.base_fp != v.new_fp) add(fmt::format("false positives {} → {}", v.base_fp, v.new_fp));
      for (const auto& h : v.newly_missed) add(fmt::format("missed `{}` ({}/{}: {})", h.name, h.kind, h.finish, h.miss_cause));
      for (const auto& h : v.newly_found) add(fmt::format("found `{}` ({}/{}; BASE: {})", h.name, h.kind, h.finish, h.miss_cause));
      if (v.base_wrong_type != v.new_wrong_type) add(fmt::format("wrong type {} → {}", v.base_wrong_type, v.new_wrong_type));
      for (const auto& g : v.grasp_changes)
        add(fmt::format("grasp error of `{}` {:.1f} → {:.1f} mm", g.handle, g.base_m * 1e3, g.new_m * 1e3));
      if (what.empty()) add("what the false positives hit changed");
      items << fmt::format("- `{}` view {} (approach {:.2f} m, {:.2f} m, {:.0f}°): {}{}\n", v.scenario, v.view, v.distance_m,
                           v.lateral_m, v.yaw_deg, what, worse ? fmt::format(" — `triage/{}`", triage_name(v)) : "");
    }
    if (items.str().empty()) return;
    md << "## " << title << "\n\n" << items.str() << "\n";
  };
  list("Views that got worse", true);
  list("Views that got better (and none worse)", false);
  return md.str();
}

void write_comparison(const Comparison& c, const RunFolder& base, const RunFolder& now, const fs::path& out) {
  for (const auto& v : c.changes) {
    if (!v.worse()) continue;
    const fs::path dir = out / "triage" / triage_name(v);
    std::error_code ec;
    fs::remove_all(dir, ec);
    fs::create_directories(dir);
    if (!v.new_triage.empty() && fs::is_directory(now.dir / v.new_triage)) {
      fs::copy(now.dir / v.new_triage, dir, fs::copy_options::recursive | fs::copy_options::overwrite_existing, ec);
      if (ec) throw InputError(dir.string(), "", "", "cannot copy NEW's triage folder: " + ec.message());
    }
    if (!v.base_triage.empty() && fs::is_regular_file(base.dir / v.base_triage / "overlay.png")) {
      fs::copy_file(base.dir / v.base_triage / "overlay.png", dir / "base_overlay.png", fs::copy_options::overwrite_existing, ec);
    }
    // Both runs' records of the view, so a folder says what changed even without images.
    const auto record = [](const std::vector<scenarios::ViewResult>& views, int view) {
      for (const auto& r : views)
        if (r.view == view) return r.to_json();
      return nlohmann::json();
    };
    write_text_atomically(dir / "views.json",
                          nlohmann::json{{"base", record(base.views, v.view)}, {"new", record(now.views, v.view)}}.dump(2) + "\n");
  }
  write_text_atomically(out / "compare.json", comparison_json(c).dump(2) + "\n");
  write_text_atomically(out / "compare.md", comparison_markdown(c));
  write_text_atomically(out / "report.html", compare_report_html(c, out));
}

}  // namespace doorsim::reports
