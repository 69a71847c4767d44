// report.html of a comparison folder: the paired totals, the changed views, and a gallery of the
// views that got worse with NEW's overlay beside BASE's.
#include <fmt/format.h>

#include <fstream>
#include <sstream>

#include "doorsim/reports/base64.h"
#include "doorsim/reports/compare_writer.h"
#include "doorsim/reports/html.h"
#include "html_parts.h"

namespace doorsim::reports {
namespace fs = std::filesystem;
using html::Cell;
using html::esc;

namespace {

Cell recall_cell(int found, int handles) {
  const double r = handles ? static_cast<double>(found) / handles : 0.0;
  return handles ? Cell(fmt::format("{:.3f} ({}/{})", r, found, handles), r) : Cell("–");
}
Cell p_cell(const McNemar& m) { return m.b + m.c ? Cell(fmt::format("{:.4g}", m.p), m.p) : Cell("–"); }
Cell n(int v) { return Cell(std::to_string(v), v); }
Cell change(int a, int b) { return a == b ? n(b) : Cell(fmt::format("{} → {}", a, b), b - a); }

std::vector<Cell> group_row(const GroupComparison& g) {
  return {Cell(g.name), n(g.views), change(g.base_fp_views, g.new_fp_views), n(g.gained_fp), n(g.lost_fp), p_cell(g.fp_test),
          recall_cell(g.base_found, g.handles), recall_cell(g.new_found, g.handles), n(g.newly_missed), n(g.newly_found),
          p_cell(g.recall_test), change(g.base_wrong_type, g.new_wrong_type), n(g.worse_views), n(g.better_views)};
}

const std::vector<std::string> kGroupHead = {"views", "FP views BASE → NEW", "gained FP", "lost FP", "FP McNemar p",
                                             "recall BASE", "recall NEW", "newly missed", "newly found", "recall McNemar p",
                                             "wrong type", "views worse", "views better"};

std::string join(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : ", ") + x;
  return s.empty() ? "–" : s;
}

}  // namespace

std::string compare_report_html(const Comparison& c, const fs::path& out) {
  std::ostringstream b;
  const GroupComparison& t = c.total;
  b << fmt::format("<h1>doorsim compare <code id=\"suite\">{}</code>: <span class=\"{}\">{}</span></h1>\n", esc(c.suite),
                   c.pass() ? "pass" : "fail", c.pass() ? "PASS" : "FAIL");
  b << fmt::format("<p class=\"meta\">BASE <code>{}</code> (model <code>{}</code>, suite hash {}); NEW <code>{}</code> (model "
                   "<code>{}</code>, suite hash {}).</p>\n",
                   esc(c.base_dir), esc(c.base_model), esc(c.base_suite_hash), esc(c.new_dir), esc(c.new_model),
                   esc(c.new_suite_hash));
  b << fmt::format("<p class=\"figure\">{} views paired: <b id=\"worse-views\">{}</b> worse, {} better. False positive views "
                   "{} → <b id=\"fp-views\">{}</b> (gained <b id=\"gained-fp\">{}</b>, lost {}; McNemar p {:.4g}). Recall {} → "
                   "{} ({} newly missed, {} newly found; McNemar p {:.4g}).</p>\n",
                   t.views, t.worse_views, t.better_views, t.base_fp_views, t.new_fp_views, t.gained_fp, t.lost_fp, t.fp_test.p,
                   recall_cell(t.base_found, t.handles).text, recall_cell(t.new_found, t.handles).text, t.newly_missed,
                   t.newly_found, t.recall_test.p);
  if (!c.reasons.empty()) {
    b << "<ul>\n";
    for (const auto& r : c.reasons) b << "<li class=\"fail\">" << esc(r) << "</li>\n";
    b << "</ul>\n";
  }
  b << "<p class=\"meta\">McNemar's exact test, two-sided, on the paired views (a false positive or not) and the paired "
       "handles (found or not). Click a column head to sort.</p>\n";
  {
    std::vector<std::string> h = {"scenario"};
    h.insert(h.end(), kGroupHead.begin(), kGroupHead.end());
    std::vector<std::vector<Cell>> rows;
    for (const auto& g : c.by_scenario) rows.push_back(group_row(g));
    auto total = group_row(t);
    total.front() = Cell("total");
    b << "<h2>By scenario</h2>\n" << html::table("scenarios", h, rows, {total});
  }
  {
    std::vector<std::string> h = {"provenance"};
    h.insert(h.end(), kGroupHead.begin(), kGroupHead.end());
    std::vector<std::vector<Cell>> rows;
    for (const auto& g : c.by_provenance) rows.push_back(group_row(g));
    b << "<h2>By provenance</h2>\n" << html::table("provenance", h, rows);
  }
  if (!c.changes.empty()) {
    std::vector<std::vector<Cell>> rows;
    for (const auto& v : c.changes) {
      std::vector<std::string> missed, found, grasp;
      for (const auto& h : v.newly_missed) missed.push_back(h.name + " (" + h.miss_cause + ")");
      for (const auto& h : v.newly_found) found.push_back(h.name);
      for (const auto& g : v.grasp_changes) grasp.push_back(fmt::format("{} {:.1f} → {:.1f} mm", g.handle, g.base_m * 1e3, g.new_m * 1e3));
      const std::string verdict = v.worse() && v.better() ? "mixed" : v.worse() ? "worse" : "better";
      rows.push_back({n(v.view), Cell(v.scenario), Cell(v.provenance),
                      Cell(fmt::format("{:.2f} {:.2f} {:.0f}", v.distance_m, v.lateral_m, v.yaw_deg)), Cell(verdict),
                      change(v.base_fp, v.new_fp), Cell(join(v.new_fp_hits)), Cell(join(missed)), Cell(join(found)),
                      change(v.base_wrong_type, v.new_wrong_type), Cell(join(grasp))});
    }
    b << "<h2>Views that changed</h2>\n"
      << html::table("changes", {"view", "scenario", "provenance", "approach", "verdict", "FP BASE → NEW", "NEW's FP hit",
                                 "newly missed", "newly found", "wrong type", "grasp error change"},
                     rows);
  }
  int shown = 0, worse = 0;
  std::ostringstream g;
  for (const auto& v : c.changes) {
    if (!v.worse()) continue;
    ++worse;
    if (shown >= kGalleryLimit) continue;
    ++shown;
    const std::string name = triage_name(v);
    const fs::path dir = out / "triage" / name;
    g << "<div class=\"card\">\n"
      << fmt::format("<h3><code>{}</code> view {} — approach {:.2f} m, {:.2f} m, {:.0f}°</h3>\n<p>", esc(v.scenario), v.view,
                     v.distance_m, v.lateral_m, v.yaw_deg);
    if (v.gained_fp()) g << "<span class=\"tag fp\">gained a false positive: " << esc(join(v.new_fp_hits)) << "</span>";
    for (const auto& h : v.newly_missed) g << "<span class=\"tag miss\">newly missed " << esc(h.name) << ": " << esc(h.miss_cause) << "</span>";
    g << "</p>\n";
    const std::string base_img = image_file_data_uri(dir / "base_overlay.png", 280);
    const std::string new_img = image_file_data_uri(dir / "overlay.png", 280);
    for (const auto& [uri, caption] : {std::make_pair(&base_img, "BASE overlay"), std::make_pair(&new_img, "NEW overlay")})
      if (!uri->empty()) g << "<figure>" << html::img(*uri, caption) << "<figcaption>" << caption << "</figcaption></figure>";
    if (base_img.empty() && new_img.empty()) g << "<p class=\"meta\">No triage images (neither run kept any for this view).</p>";
    g << "\n";
    std::ifstream in(dir / "reproduce.txt");
    std::stringstream cmd;
    cmd << in.rdbuf();
    g << fmt::format("<p>Folder <code>triage/{}</code></p>", esc(name));
    if (!cmd.str().empty()) g << "<pre>" << esc(cmd.str()) << "</pre>";
    g << "\n</div>\n";
  }
  if (worse > 0) {
    b << fmt::format("<h2>Views that got worse ({})</h2>\n<div class=\"gallery\">\n", worse) << g.str() << "</div>\n";
    if (worse > shown) b << fmt::format("<p class=\"meta\">{} more in <code>triage/</code>.</p>\n", worse - shown);
  }
  return html::page("doorsim compare " + c.suite + ": " + (c.pass() ? "PASS" : "FAIL"), b.str());
}

}  // namespace doorsim::reports
