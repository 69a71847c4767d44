#pragma once
// One CSV field (RFC 4180) from free text: views.csv, detect's summary.csv.
#include <string>

namespace doorsim {

/// The text as is, or in double quotes with its quotes doubled when it holds a comma, a quote or
/// a line break.
std::string csv_field(const std::string& text);

}  // namespace doorsim
