#pragma once
// The self-contained HTML reports: report.html in every run folder (`doorsim run`, `doorsim
// merge`) and every comparison folder. One file: images inline as data: URIs, a few lines of
// inline JS to sort tables (click a column head; `report.html?sort=TABLE:COLUMN[:desc]` opens a
// table sorted), no network. Written atomically.
#include <filesystem>
#include <string>
#include <vector>

#include "doorsim/reports/compare.h"
#include "doorsim/scenarios/suite.h"
#include "doorsim/scenarios/suite_report.h"
#include "doorsim/scenarios/view_result.h"

namespace doorsim::reports {

/// Views shown at most in a gallery (the rest are listed by triage folder only).
inline constexpr int kGalleryLimit = 120;

/// The run report: summary tables (per scenario, provenance, kind, finish), heat maps (the
/// heatmap_*.png files in `out`), a gallery of every false positive and every miss with a triage
/// folder (overlay, shadow images, reproduce command), read from `out`.
std::string run_report_html(const scenarios::SuiteReport& report, const scenarios::SuiteSpec& suite,
                            const std::vector<scenarios::ViewResult>& views, const std::filesystem::path& out);
/// Writes out/report.html.
void write_run_html(const scenarios::SuiteReport& report, const scenarios::SuiteSpec& suite,
                    const std::vector<scenarios::ViewResult>& views, const std::filesystem::path& out);

/// The comparison report; images from out/triage/ (written by write_comparison).
std::string compare_report_html(const Comparison& c, const std::filesystem::path& out);

}  // namespace doorsim::reports
