#pragma once
// Pieces shared by the HTML reports: the page frame (style, sort script), escaping, and a table
// builder. Plain string building; every text that comes from data goes through esc().
#include <string>
#include <vector>

namespace doorsim::reports::html {

/// Text for element content and attribute values (core's xml_escape: & < > " ').
std::string esc(const std::string& text);

/// A whole page: <head> with the inline style and the sort script, then `body`.
std::string page(const std::string& title, const std::string& body);

/// A cell: its text (escaped) and, for sorting, an optional numeric key.
struct Cell {
  std::string text;
  std::string sort_key;  ///< empty: sort by the text
  bool raw = false;      ///< `text` is HTML already
  Cell(std::string t) : text(std::move(t)) {}
  Cell(const char* t) : text(t) {}
  Cell(std::string t, double key);
  static Cell html(std::string h) {
    Cell c(std::move(h));
    c.raw = true;
    return c;
  }
};

/// A sortable table (click a column head; `?sort=ID:COLUMN[:desc]` in the page's address sorts
/// it on load). `footer` rows (totals) stay below the sorted rows.
std::string table(const std::string& id, const std::vector<std::string>& head, const std::vector<std::vector<Cell>>& rows,
                  const std::vector<std::vector<Cell>>& footer = {});

/// <img> of a data: URI (nothing when the URI is empty).
std::string img(const std::string& data_uri, const std::string& alt);

}  // namespace doorsim::reports::html
