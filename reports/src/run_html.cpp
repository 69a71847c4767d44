// report.html of a run folder: what summary.md says, plus the heat maps and a gallery of every
// false positive and miss with a triage folder, in one self-contained file.
#include <fmt/format.h>

#include <algorithm>
#include <fstream>
#include <sstream>

#include "doorsim/core/atomic_write.h"
#include "doorsim/reports/base64.h"
#include "doorsim/reports/html.h"
#include "html_parts.h"

namespace doorsim::reports {
namespace fs = std::filesystem;
using html::Cell;
using html::esc;

namespace {

// "–" where a figure is undefined: no handle in view, none found, no side judged (as summary.md).
Cell recall_cell(int found, int handles, double recall) {
  return handles ? Cell(fmt::format("{:.3f} ({}/{})", recall, found, handles), recall) : Cell("–");
}
Cell lower_cell(int handles, double lower) { return handles ? Cell(fmt::format("{:.3f}", lower), lower) : Cell("–"); }
Cell mm_cell(int found, double m) { return found ? Cell(fmt::format("{:.1f} mm", m * 1e3), m) : Cell("–"); }
Cell side_cell(const scenarios::GroupStats& g) {
  return g.side_checked ? Cell(fmt::format("{:.3f}", g.side_accuracy), g.side_accuracy) : Cell("–");
}

std::string gates_html(const scenarios::GroupStats& g) {
  if (g.gates.empty()) return "—";
  std::string failed;
  for (const auto& c : g.gates)
    if (!c.pass) failed += (failed.empty() ? "" : ", ") + esc(c.gate);
  return failed.empty() ? "<span class=\"pass\">pass</span>" : "<span class=\"fail\">FAIL</span> " + failed;
}

std::vector<Cell> group_row(const scenarios::GroupStats& g, const std::string& provenance) {
  std::vector<Cell> r = {Cell(g.name)};
  if (!provenance.empty()) r.emplace_back(provenance);
  r.emplace_back(std::to_string(g.views), g.views);
  r.emplace_back(std::to_string(g.fp_views), g.fp_views);
  r.emplace_back(fmt::format("{:.3f}", g.fp_rate), g.fp_rate);
  r.emplace_back(fmt::format("≤ {:.3f}", g.fp_rate_upper95), g.fp_rate_upper95);
  r.emplace_back(std::to_string(g.fp), g.fp);
  r.push_back(recall_cell(g.tp, g.handles, g.recall));
  r.push_back(lower_cell(g.handles, g.recall_lower95));
  r.emplace_back(std::to_string(g.wrong_type), g.wrong_type);
  r.emplace_back(std::to_string(g.unsure), g.unsure);
  r.push_back(mm_cell(g.tp, g.grasp_median_m));
  r.push_back(mm_cell(g.tp, g.grasp_p95_m));
  r.push_back(side_cell(g));
  return r;
}

std::string read_text(const fs::path& file) {
  std::ifstream in(file);
  std::stringstream s;
  s << in.rdbuf();
  std::string t = s.str();
  while (!t.empty() && (t.back() == '\n' || t.back() == '\r')) t.pop_back();
  return t;
}

}  // namespace

std::string run_report_html(const scenarios::SuiteReport& report, const scenarios::SuiteSpec& suite,
                            const std::vector<scenarios::ViewResult>& views, const fs::path& out) {
  const scenarios::GroupStats& t = report.total;
  std::ostringstream b;
  b << fmt::format("<h1>doorsim suite <code id=\"suite\">{}</code>: <span class=\"{}\">{}</span></h1>\n", esc(report.suite),
                   report.pass ? "pass" : "fail", report.pass ? "PASS" : "FAIL");
  b << fmt::format("<p class=\"meta\">Seed {}, sensor <code>{}</code>, model <code>{}</code>{}. {} views, {} handles in view.</p>\n",
                   report.seed, esc(report.sensor), esc(report.model),
                   report.filter.empty() ? "" : ", scenarios matching <code>" + esc(report.filter) + "</code>", t.views, t.handles);
  b << fmt::format("<p class=\"figure\">False positive views: <b id=\"fp-views\">{}</b> of {} (rate {:.4f}, 95% upper bound "
                   "{:.4f}); false positives: <b id=\"fp-count\">{}</b>. Recall: <b>{}</b>{}.</p>\n",
                   t.fp_views, t.views, t.fp_rate, t.fp_rate_upper95, t.fp, 
                   t.handles ? fmt::format("{:.4f}", t.recall) : "–",
                   t.handles ? fmt::format(" ({}/{}; 95% bounds {:.4f}–{:.4f})", t.tp, t.handles, t.recall_lower95, t.recall_upper95) : "");
  b << "<p class=\"meta\">A false positive is an accepted Type 1/2 detection that matches no handle: it sends the arm at "
       "something that is not one. FP views: views with at least one; bounds are one-sided 95% Clopper–Pearson. Click a "
       "column head to sort.</p>\n";

  // Failed gates first: they decide the exit status.
  std::string failed;
  for (const auto& g : report.scenarios)
    for (const auto& c : g.gates)
      if (!c.pass) failed += fmt::format("<li><code>{}</code> {}: {}</li>\n", esc(g.name), esc(c.gate), esc(c.reason));
  for (const auto& c : t.gates)
    if (!c.pass) failed += fmt::format("<li>suite {}: {}</li>\n", esc(c.gate), esc(c.reason));
  if (!failed.empty()) b << "<h2>Failed gates</h2>\n<ul class=\"fail-list\">\n" << failed << "</ul>\n";

  std::map<std::string, std::string> provenance;
  for (const auto& sc : suite.scenarios) provenance[sc.name] = sc.provenance;
  const std::vector<std::string> head = {"views", "FP views", "FP rate", "FP 95% bound", "false positives", "recall (found/in view)",
                                         "recall 95% lower", "wrong type", "unsure", "grasp median", "grasp p95", "side"};
  {
    std::vector<std::string> h = {"scenario", "provenance"};
    h.insert(h.end(), head.begin(), head.end());
    h.push_back("gates");
    std::vector<std::vector<Cell>> rows;
    for (const auto& g : report.scenarios) {
      rows.push_back(group_row(g, provenance.count(g.name) ? provenance[g.name] : "unseen"));
      rows.back().push_back(Cell::html(gates_html(g)));
    }
    auto total = group_row(t, "all");
    total.front() = Cell("total");
    total.push_back(Cell::html(gates_html(t)));
    b << "<h2>Scenarios</h2>\n" << html::table("scenarios", h, rows, {total});
  }
  {
    std::vector<std::string> h = {"provenance"};
    h.insert(h.end(), head.begin(), head.end());
    std::vector<std::vector<Cell>> rows;
    for (const auto& g : report.by_provenance) rows.push_back(group_row(g, ""));
    b << "<h2>By provenance</h2>\n" << html::table("provenance", h, rows);
  }
  for (auto [split, title, id] : {std::make_tuple(&t.by_kind, "By handle kind", "kind"),
                                  std::make_tuple(&t.by_finish, "By finish", "finish")}) {
    if (split->empty()) continue;
    std::vector<std::vector<Cell>> rows;
    for (const auto& [name, h] : *split) {
      std::string causes;
      for (const auto& [cause, k] : h.misses_by_cause) causes += fmt::format("{}{} {}", causes.empty() ? "" : ", ", cause, k);
      rows.push_back({Cell(name), Cell(std::to_string(h.views), h.views), Cell(std::to_string(h.handles), h.handles),
                      Cell(std::to_string(h.found), h.found), recall_cell(h.found, h.handles, h.recall),
                      lower_cell(h.handles, h.recall_lower95), Cell(std::to_string(h.handles - h.found), h.handles - h.found),
                      Cell(causes.empty() ? "–" : causes)});
    }
    b << "<h2>" << title << "</h2>\n"
      << html::table(id, {id, "views", "handles in view", "found", "recall (found/in view)", "recall 95% lower", "misses", "misses by cause"},
                     rows);
  }
  if (t.misses > 0) {
    std::vector<std::vector<Cell>> rows;
    for (const auto& [cause, k] : t.misses_by_cause) rows.push_back({Cell(cause), Cell(std::to_string(k), k)});
    b << "<h2>Misses by cause</h2>\n" << html::table("miss-causes", {"cause", "misses"}, rows);
  }
  if (t.fp > 0) {
    std::vector<std::vector<Cell>> rows;
    for (const auto& [hit, k] : t.fp_by_hit) rows.push_back({Cell(hit), Cell(std::to_string(k), k)});
    b << "<h2>False positives by what they hit</h2>\n" << html::table("fp-hits", {"hit", "false positives"}, rows);
  }

  // Heat maps (written by scenarios::write_reports beside this file).
  std::vector<fs::path> maps;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(out, ec)) {
    const std::string n = e.path().filename().string();
    if (n.rfind("heatmap_", 0) == 0 && e.path().extension() == ".png") maps.push_back(e.path());
  }
  std::sort(maps.begin(), maps.end());
  if (!maps.empty()) {
    b << "<h2>Heat maps</h2>\n<div class=\"maps\">\n";
    for (const auto& m : maps) b << html::img(image_file_data_uri(m), m.filename().string()) << "\n";
    b << "</div>\n";
  }

  // The gallery: every view with a false positive or a miss that has a triage folder.
  std::vector<const scenarios::ViewResult*> shown;
  for (const auto& v : views)
    if (!v.triage.empty() && (v.fp > 0 || v.misses > 0)) shown.push_back(&v);
  if (!shown.empty()) {
    b << fmt::format("<h2>Gallery: false positives and misses ({} views with a triage folder)</h2>\n<div class=\"gallery\">\n",
                     shown.size());
    int n = 0;
    for (const auto* v : shown) {
      if (n++ == kGalleryLimit) break;
      const fs::path dir = out / v->triage;
      b << "<div class=\"card\">\n";
      b << fmt::format("<h3><code>{}</code> view {} — approach {:.2f} m, {:.2f} m, {:.0f}°</h3>\n", esc(v->scenario), v->view,
                       v->distance_m, v->lateral_m, v->yaw_deg);
      b << "<p>";
      for (std::size_t k = 0; k < v->fp_hits.size(); ++k)
        b << fmt::format("<span class=\"tag fp\">false positive: {} (candidate {})</span>", esc(v->fp_hits[k]),
                         k < v->fp_candidates.size() ? v->fp_candidates[k] : -1);
      for (const auto& h : v->handles)
        if (!h.found) b << fmt::format("<span class=\"tag miss\">missed {} ({}/{}): {}</span>", esc(h.name), esc(h.kind), esc(h.finish), esc(h.miss_cause));
      b << "</p>\n" << html::img(image_file_data_uri(dir / "overlay.png", 560), "overlay: " + v->triage) << "\n";
      b << "<div class=\"shadows\">";
      for (int c : v->fp_candidates)
        b << html::img(image_file_data_uri(dir / fmt::format("shadow_{:02d}.png", c)), fmt::format("shadow image of candidate {}", c));
      b << "</div>\n";
      const auto sc = std::find_if(suite.scenarios.begin(), suite.scenarios.end(), [&](const auto& s) { return s.name == v->scenario; });
      std::string command = read_text(dir / "reproduce.txt");
      if (command.empty() && sc != suite.scenarios.end()) command = scenarios::reproduce_command(suite, *sc, *v, report.model, v->triage);
      b << fmt::format("<p>Triage folder <code>{}</code>; reproduce:</p><pre>{}</pre>\n</div>\n", esc(v->triage), esc(command));
    }
    b << "</div>\n";
    if (static_cast<int>(shown.size()) > kGalleryLimit) {
      b << fmt::format("<p class=\"meta\">{} more views with a triage folder are not shown here: see <code>triage/</code> and "
                       "report.json's <code>false_positives</code>.</p>\n",
                       shown.size() - kGalleryLimit);
    }
  }
  return html::page("doorsim " + report.suite + ": " + (report.pass ? "PASS" : "FAIL"), b.str());
}

void write_run_html(const scenarios::SuiteReport& report, const scenarios::SuiteSpec& suite,
                    const std::vector<scenarios::ViewResult>& views, const fs::path& out) {
  write_text_atomically(out / "report.html", run_report_html(report, suite, views, out));
}

}  // namespace doorsim::reports
