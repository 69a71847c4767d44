#pragma once
// Writing a comparison: OUT/compare.md (what a person reads), OUT/compare.json (everything),
// OUT/triage/<scenario>_v<view>/ for every view that got worse (NEW's triage folder copied when
// it has one, BASE's overlay.png beside it as base_overlay.png when BASE has one, and both view
// records as views.json), and OUT/report.html. All written atomically.
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "doorsim/reports/compare.h"

namespace doorsim::reports {

/// A worse view's folder name under OUT/triage/: "<scenario>_v<view, 6 digits>".
std::string triage_name(const ViewChange& v);

nlohmann::json comparison_json(const Comparison& c);
std::string comparison_markdown(const Comparison& c);

/// Writes every file above into `out`. `base`/`now` give the triage folders to copy.
void write_comparison(const Comparison& c, const RunFolder& base, const RunFolder& now, const std::filesystem::path& out);

}  // namespace doorsim::reports
