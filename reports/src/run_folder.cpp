#include "doorsim/reports/run_folder.h"
#include "doorsim/scenarios/suite_runner.h"

#include <fmt/format.h>

#include <algorithm>
#include <fstream>
#include <regex>
#include <set>
#include <tuple>
#include <sstream>

#include "doorsim/core/input_error.h"

namespace doorsim::reports {
namespace fs = std::filesystem;
namespace {

std::string read_file(const fs::path& file, const std::string& what) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(file.string(), "", "", "missing: not a doorsim " + what);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// Splits one CSV line (views.csv quotes nothing: names have no commas).
std::vector<std::string> split_csv(const std::string& line) {
  std::vector<std::string> out;
  std::string cell;
  std::istringstream in(line);
  while (std::getline(in, cell, ',')) out.push_back(cell);
  if (!line.empty() && line.back() == ',') out.emplace_back();
  return out;
}

struct ShardFile {
  fs::path path;
  int shard = 0, count = 0;
};

// The view records: shard-0-of-1.jsonl when there is one (a single run, or a merge's output),
// else a complete set shard-0..N-1-of-N.
std::vector<ShardFile> find_shards(const fs::path& dir) {
  static const std::regex name(R"(shard-(\d+)-of-(\d+)\.jsonl)");
  std::vector<ShardFile> all;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    std::smatch m;
    const std::string n = e.path().filename().string();
    if (std::regex_match(n, m, name)) all.push_back({e.path(), std::stoi(m[1]), std::stoi(m[2])});
  }
  if (all.empty()) {
    throw InputError((dir / "shard-0-of-1.jsonl").string(), "", "", "missing: the run folder has no view records");
  }
  std::sort(all.begin(), all.end(), [](const auto& a, const auto& b) { return std::tie(a.count, a.shard) < std::tie(b.count, b.shard); });
  for (const auto& s : all)
    if (s.count == 1) return {s};
  const int count = all.front().count;
  std::vector<ShardFile> set;
  for (const auto& s : all) {
    if (s.count != count) {
      throw InputError(s.path.string(), "shard_count", std::to_string(s.count),
                       fmt::format("the folder also holds shards of {}: which run is it?", count));
    }
    set.push_back(s);
  }
  for (int i = 0; i < count; ++i)
    if (static_cast<int>(set.size()) <= i || set[i].shard != i) {
      throw InputError((dir / fmt::format("shard-{}-of-{}.jsonl", i, count)).string(), "", "",
                       "missing: the run folder's view records are incomplete");
    }
  return set;
}

}  // namespace

std::string RunFolder::provenance_of(const std::string& scenario) const {
  const auto it = provenance.find(scenario);
  return it == provenance.end() ? "unseen" : it->second;
}

RunFolder load_run_folder(const fs::path& dir) {
  RunFolder r;
  r.dir = dir;
  if (!fs::is_directory(dir)) throw InputError(dir.string(), "", "", "not a folder (expected a doorsim run folder)");

  // report.json
  const fs::path report_file = dir / "report.json";
  const std::string text = read_file(report_file, "run folder (no report.json)");
  try {
    r.report = nlohmann::json::parse(text);
  } catch (const std::exception&) {
    throw InputError(report_file.string(), "", "", "truncated or not JSON");
  }
  if (!r.report.is_object()) throw InputError(report_file.string(), "", "", "not a doorsim report");
  const std::string format = r.report.value("format", "");
  if (format != kReportFormat) {
    throw InputError(report_file.string(), "format", "'" + format + "'", std::string("expected ") + kReportFormat);
  }
  try {
    r.suite = r.report.at("suite").get<std::string>();
    r.model = r.report.value("model", "");
    r.filter = r.report.value("filter", "");
    for (const auto& g : r.report.at("scenarios")) r.scenario_order.push_back(g.at("name").get<std::string>());
    r.report.at("total").at("views").get<int>();
  } catch (const std::exception& e) {
    throw InputError(report_file.string(), "", "", std::string("a damaged report: ") + e.what());
  }

  // The view records.
  std::set<int> seen;
  for (const auto& s : find_shards(dir)) {
    if (r.views_file.empty()) r.views_file = s.path;
    std::ifstream in(s.path);
    std::string line;
    const nlohmann::json h = scenarios::read_shard_header(in, s.path);
    if (h.value("suite", "") != r.suite) {
      throw InputError(s.path.string(), "suite", h.value("suite", ""), "report.json says " + r.suite);
    }
    const std::string hash = h.value("suite_hash", "");
    if (!r.suite_hash.empty() && hash != r.suite_hash) {
      throw InputError(s.path.string(), "suite_hash", hash, "the folder's other shards say " + r.suite_hash);
    }
    r.suite_hash = hash;
    std::size_t n = 0;
    while (std::getline(in, line)) {
      if (line.empty()) continue;
      try {
        r.views.push_back(scenarios::ViewResult::from_json(nlohmann::json::parse(line)));
      } catch (const std::exception&) {
        throw InputError(s.path.string(), fmt::format("line {}", n + 2), "", "a damaged view record");
      }
      if (!seen.insert(r.views.back().view).second) {
        throw InputError(s.path.string(), "view", std::to_string(r.views.back().view), "recorded twice");
      }
      ++n;
    }
    if (n != h.value("views", std::size_t{0})) {
      throw InputError(s.path.string(), "views", std::to_string(n),
                       fmt::format("the header says {}: truncated", h.value("views", std::size_t{0})));
    }
  }
  std::sort(r.views.begin(), r.views.end(), [](const auto& a, const auto& b) { return a.view < b.view; });
  const int reported = r.report["total"]["views"].get<int>();
  if (reported != static_cast<int>(r.views.size())) {
    throw InputError(report_file.string(), "total.views", std::to_string(reported),
                     fmt::format("the view records hold {} views: not the records of this report", r.views.size()));
  }

  // Provenance per scenario, from views.csv (report.json has only the totals per tag).
  const fs::path csv_file = dir / "views.csv";
  std::istringstream csv(read_file(csv_file, "run folder (no views.csv)"));
  std::string line;
  std::getline(csv, line);
  const auto head = split_csv(line);
  const auto col = [&](const std::string& name) {
    const auto it = std::find(head.begin(), head.end(), name);
    if (it == head.end()) throw InputError(csv_file.string(), "header", name, "column missing");
    return static_cast<std::size_t>(it - head.begin());
  };
  const std::size_t sc = col("scenario"), pv = col("provenance");
  while (std::getline(csv, line)) {
    if (line.empty()) continue;
    const auto cells = split_csv(line);
    if (cells.size() <= std::max(sc, pv)) throw InputError(csv_file.string(), "row", line.substr(0, 40), "too few columns: truncated");
    r.provenance[cells[sc]] = cells[pv];
  }
  return r;
}

}  // namespace doorsim::reports
