#include <fmt/format.h>

#include "doorsim/core/xml_escape.h"
#include "html_parts.h"

namespace doorsim::reports::html {
namespace {

constexpr const char* kStyle = R"css(
body { font: 14px/1.45 system-ui, -apple-system, "Segoe UI", Helvetica, Arial, sans-serif; color: #222;
       margin: 24px auto; max-width: 1240px; padding: 0 16px; background: #fff; }
h1 { font-size: 22px; margin-bottom: 4px; } h2 { font-size: 17px; margin-top: 28px; border-bottom: 1px solid #ddd; }
.pass { color: #1a7f37; font-weight: 600; } .fail { color: #c62828; font-weight: 600; }
.meta { color: #555; } code, pre { font-family: ui-monospace, Menlo, Consolas, monospace; font-size: 12px; }
pre { background: #f6f8fa; padding: 6px 8px; white-space: pre-wrap; word-break: break-all; margin: 4px 0; }
table { border-collapse: collapse; margin: 8px 0 16px; }
th, td { border: 1px solid #d0d7de; padding: 3px 8px; text-align: right; }
th:first-child, td:first-child { text-align: left; }
th { background: #f0f3f6; cursor: pointer; user-select: none; max-width: 9em; vertical-align: bottom; }
td { white-space: nowrap; } .wide { overflow-x: auto; max-width: 100%; }
figure { display: inline-block; margin: 2px 6px 2px 0; } figcaption { font-size: 12px; color: #555; }
th[data-dir="asc"]::after { content: " ▲"; } th[data-dir="desc"]::after { content: " ▼"; }
tbody tr:nth-child(even) { background: #fafbfc; } tfoot td { font-weight: 600; background: #f0f3f6; }
.figure { font-size: 16px; margin: 10px 0; } .figure b { font-size: 20px; }
.gallery { display: flex; flex-wrap: wrap; gap: 14px; }
.card { border: 1px solid #d0d7de; border-radius: 4px; padding: 8px; width: 580px; }
.card h3 { font-size: 14px; margin: 0 0 4px; } .card img { max-width: 100%; display: inline-block; margin: 2px; }
.shadows img { width: 96px; image-rendering: pixelated; border: 1px solid #ccc; }
.tag { display: inline-block; padding: 0 6px; border-radius: 3px; font-size: 12px; margin-right: 4px; }
.tag.fp { background: #fde0e0; color: #a11; } .tag.miss { background: #fff1c2; color: #7a5a00; }
.tag.better { background: #dff5e3; color: #1a7f37; }
.maps img { margin: 4px 12px 4px 0; border: 1px solid #ddd; }
)css";

// Click a column head to sort by it (again: the other way); numbers sort as numbers, a cell's
// data-v overrides its text; ?sort=TABLE:COLUMN[:desc] sorts a table when the page opens.
constexpr const char* kScript = R"js(
function sortTable(t, col, desc) {
  const body = t.tBodies[0], rows = Array.from(body.rows);
  const key = r => { const c = r.cells[col]; if (!c) return ''; const v = c.dataset.v !== undefined ? c.dataset.v : c.textContent.trim();
                     const n = parseFloat(v); return isNaN(n) ? v.toLowerCase() : n; };
  rows.sort((a, b) => { const x = key(a), y = key(b);
    const r = typeof x === typeof y ? (x < y ? -1 : x > y ? 1 : 0) : (typeof x === 'number' ? -1 : 1); return desc ? -r : r; });
  rows.forEach(r => body.appendChild(r));
  Array.from(t.tHead.rows[0].cells).forEach((h, i) => h.dataset.dir = i === col ? (desc ? 'desc' : 'asc') : '');
}
document.querySelectorAll('table.sortable').forEach(t => Array.from(t.tHead.rows[0].cells).forEach((h, i) =>
  h.addEventListener('click', () => sortTable(t, i, h.dataset.dir === 'asc'))));
(function () { const q = new URLSearchParams(location.search).get('sort'); if (!q) return;
  const [id, col, dir] = q.split(':'); const t = document.getElementById(id); if (t) sortTable(t, parseInt(col, 10) || 0, dir === 'desc'); })();
)js";

std::string cell_html(const Cell& c, const char* tag) {
  const std::string key = c.sort_key.empty() ? "" : fmt::format(" data-v=\"{}\"", esc(c.sort_key));
  return fmt::format("<{}{}>{}</{}>", tag, key, c.raw ? c.text : esc(c.text), tag);
}

}  // namespace

std::string esc(const std::string& text) { return xml_escape(text); }

Cell::Cell(std::string t, double key) : text(std::move(t)), sort_key(fmt::format("{}", key)) {}

std::string page(const std::string& title, const std::string& body) {
  return fmt::format("<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>{}</title>\n<style>{}</style>\n"
                     "</head>\n<body>\n{}\n<script>{}</script>\n</body>\n</html>\n",
                     esc(title), kStyle, body, kScript);
}

std::string table(const std::string& id, const std::vector<std::string>& head, const std::vector<std::vector<Cell>>& rows,
                  const std::vector<std::vector<Cell>>& footer) {
  std::string out = fmt::format("<div class=\"wide\"><table class=\"sortable\" id=\"{}\">\n<thead><tr>", esc(id));
  for (const auto& h : head) out += "<th>" + esc(h) + "</th>";
  out += "</tr></thead>\n<tbody>\n";
  for (const auto& r : rows) {
    out += "<tr>";
    for (const auto& c : r) out += cell_html(c, "td");
    out += "</tr>\n";
  }
  out += "</tbody>\n";
  if (!footer.empty()) {
    out += "<tfoot>\n";
    for (const auto& r : footer) {
      out += "<tr>";
      for (const auto& c : r) out += cell_html(c, "td");
      out += "</tr>\n";
    }
    out += "</tfoot>\n";
  }
  return out + "</table></div>\n";
}

std::string img(const std::string& data_uri, const std::string& alt) {
  if (data_uri.empty()) return "";
  return fmt::format("<img src=\"{}\" alt=\"{}\" title=\"{}\">", data_uri, esc(alt), esc(alt));
}

}  // namespace doorsim::reports::html
