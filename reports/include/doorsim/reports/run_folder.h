#pragma once
// A finished run's folder read back (what `doorsim run` or `doorsim merge` wrote): report.json,
// the view records of its shard-I-of-N.jsonl file(s) and views.csv's provenance column. Anything
// missing, truncated, of another format version or inconsistent is an InputError naming the file.
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "doorsim/scenarios/view_result.h"

namespace doorsim::reports {

/// The report.json format this module reads.
inline constexpr const char* kReportFormat = "doorsim.report/1";

struct RunFolder {
  std::filesystem::path dir;
  nlohmann::json report;  ///< report.json as written
  std::string suite, model, filter;
  std::string suite_hash;                          ///< from the shard header(s)
  std::filesystem::path views_file;                ///< the (first) shard file the views came from
  std::vector<scenarios::ViewResult> views;        ///< sorted by view index
  std::map<std::string, std::string> provenance;   ///< scenario → provenance tag (views.csv)
  std::vector<std::string> scenario_order;         ///< scenarios in report order (report.json)

  /// The provenance of a scenario ("unseen" when views.csv does not name it).
  std::string provenance_of(const std::string& scenario) const;
};

RunFolder load_run_folder(const std::filesystem::path& dir);

}  // namespace doorsim::reports
