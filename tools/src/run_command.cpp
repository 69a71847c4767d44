// doorsim run / doorsim merge: scenario suites through the whole chain, scored, with gates.
#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <cstdio>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <iostream>

#include "commands.h"
#include "progress_bar.h"
#include "default_ensemble.h"
#include "doorsim/core/hash.h"
#include "doorsim/core/input_error.h"
#include "doorsim/ensemble/ensemble_protocol.h"
#include "doorsim/reports/history.h"
#include "doorsim/reports/html.h"
#include "doorsim/scenarios/suite_runner.h"

namespace doorsim::tools {
namespace fs = std::filesystem;

namespace {

// "I/N", or the GoogleTest-style GTEST_SHARD_INDEX / GTEST_TOTAL_SHARDS variables.
void parse_shard(const std::string& text, int& shard, int& count) {
  if (text.empty()) {
    const char* index = std::getenv("GTEST_SHARD_INDEX");
    const char* total = std::getenv("GTEST_TOTAL_SHARDS");
    if (!index || !total) return;
    try {
      shard = std::stoi(index);
      count = std::stoi(total);
    } catch (const std::exception&) {
      throw InputError("environment", "GTEST_SHARD_INDEX/GTEST_TOTAL_SHARDS", std::string(index) + "/" + total,
                       "expected whole numbers");
    }
  } else {
    const auto slash = text.find('/');
    try {
      if (slash == std::string::npos) throw std::invalid_argument("no slash");
      std::size_t a = 0, b = 0;
      shard = std::stoi(text.substr(0, slash), &a);
      count = std::stoi(text.substr(slash + 1), &b);
      if (a != slash || b != text.size() - slash - 1) throw std::invalid_argument("trailing text");
    } catch (const std::exception&) {
      throw InputError("command line", "--shard", "'" + text + "'", "expected I/N, e.g. 0/4");
    }
  }
  if (count < 1 || shard < 0 || shard >= count) {
    throw InputError("command line", "--shard", fmt::format("{}/{}", shard, count), "need 0 <= I < N");
  }
}

// The ensemble file a run's model string names.
fs::path model_file_of(const std::string& model) {
  return model.empty() || model == "default" ? ensemble::default_ensemble_path() : fs::path(model);
}

// The hash of the ensemble file a model string names (16 hex digits): what a shard records and
// `merge` checks.
std::string model_hash_of(const std::string& model) { return fmt::format("{:016x}", file_fingerprint(model_file_of(model))); }

// Adds the run to the results history (`--history FILE`).
void record_history(const std::string& db, const scenarios::SuiteReport& report, const scenarios::SuiteSpec& suite) {
  reports::RunIdentity id;
  id.date = reports::utc_now_iso8601();
  id.suite_hash = suite.hash;
  id.model_hash = model_hash_of(report.model);
  id.detector_hash = suite.detector_file.empty() ? "defaults" : fmt::format("{:016x}", file_fingerprint(suite.detector_file));
  id.version = DOORSIM_VERSION;
  const auto run_id = reports::record_run(db, id, report);
  std::cout << fmt::format("  history: run {} recorded in {}\n", run_id, db);
}

int finish(const scenarios::SuiteSpec& suite, const std::vector<scenarios::ViewResult>& views, const std::string& model,
           const std::string& filter, const std::string& out, const std::string& history) {
  const auto report = scenarios::build_report(suite, views, model, filter);
  scenarios::write_reports(report, suite, views, out);
  reports::write_run_html(report, suite, views, out);
  const auto& t = report.total;
  std::cout << fmt::format("suite {}: {} — {} views, {} handles in view\n", report.suite, report.pass ? "PASS" : "FAIL",
                           t.views, t.handles);
  std::cout << fmt::format("  views with a false positive: {} of {} (rate {:.4f}, 95% upper bound {:.4f}); false positives {}\n",
                           t.fp_views, t.views, t.fp_rate, t.fp_rate_upper95, t.fp);
  std::cout << fmt::format("  recall {:.4f} ({}/{}), wrong type {}, unsure {}, grasp error median {:.1f} mm p95 {:.1f} mm, "
                           "side {:.3f}\n",
                           t.recall, t.tp, t.handles, t.wrong_type, t.unsure, t.grasp_median_m * 1e3, t.grasp_p95_m * 1e3,
                           t.side_accuracy);
  if (t.misses > 0) {
    std::string causes;
    for (const auto& [cause, k] : t.misses_by_cause) causes += fmt::format("{}{} {}", causes.empty() ? "" : ", ", cause, k);
    std::cout << fmt::format("  misses {}: {}\n", t.misses, causes);
  }
  for (const auto& g : report.by_provenance) {
    std::cout << fmt::format("  {}: {} views, FP views {} (95% upper bound {:.4f}), recall {} ({}/{})\n", g.name, g.views,
                             g.fp_views, g.fp_rate_upper95, g.handles ? fmt::format("{:.4f}", g.recall) : "–", g.tp,
                             g.handles);
  }
  for (auto [split, label] : {std::make_pair(&t.by_kind, "kind"), std::make_pair(&t.by_finish, "finish")}) {
    std::string line;
    for (const auto& [name, h] : *split) line += fmt::format("{}{} {}/{}", line.empty() ? "" : ", ", name, h.found, h.handles);
    if (!line.empty()) std::cout << fmt::format("  found by {}: {}\n", label, line);
  }
  for (const auto& g : report.scenarios)
    for (const auto& c : g.gates)
      if (!c.pass) std::cout << fmt::format("  FAIL {} {}: {}\n", g.name, c.gate, c.reason);
  for (const auto& c : t.gates)
    if (!c.pass) std::cout << fmt::format("  FAIL suite {}: {}\n", c.gate, c.reason);
  std::cout << fmt::format("  reports: {0}/summary.md, {0}/report.html, {0}/report.json, {0}/junit.xml, {0}/views.csv\n", out);
  if (!history.empty()) record_history(history, report, suite);
  return report.pass ? 0 : 1;
}

}  // namespace

void add_run_command(CLI::App& app, Runner& run) {
  struct Args {
    std::string suite, out, shard, filter, model, history;
    int jobs = 2;
    bool no_triage = false;
  };
  auto a = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand(
      "run", "Run a scenario suite: render, sensor, detect, classify and score every view; gates decide the exit "
             "status (0 all hold, 1 a gate failed, 2 bad input)");
  cmd->add_option("suite", a->suite, "Suite YAML (scenarios/suites/smoke.yaml, safety.yaml, sweep.yaml)")->required();
  cmd->add_option("--out", a->out, "Output folder (default: out/runs/<suite>)");
  cmd->add_option("--jobs", a->jobs, "Worker threads (the results do not depend on it)")->capture_default_str()->check(CLI::Range(1, 64));
  cmd->add_option("--shard", a->shard,
                  "Run shard I of N (\"I/N\"; default from GTEST_SHARD_INDEX/GTEST_TOTAL_SHARDS); `doorsim merge` "
                  "combines the shards' outputs");
  cmd->add_option("--filter", a->filter, "Only scenarios whose name matches this glob (* and ?)");
  cmd->add_option("--model", a->model, "Ensemble file (default: the suite's model; \"default\": the default ensemble)");
  cmd->add_flag("--no-triage", a->no_triage, "Do not write triage folders for false positives");
  cmd->add_option("--history", a->history,
                  "Record the run in this results history (SQLite; created when missing; `doorsim history FILE` shows "
                  "the trend)");
  cmd->callback([&run, a] {
    run = [a] {
      const scenarios::SuiteSpec suite = scenarios::load_suite(a->suite);
      if (!a->history.empty()) reports::check_history(a->history);
      scenarios::RunOptions o;
      parse_shard(a->shard, o.shard, o.shard_count);
      o.jobs = a->jobs;
      o.filter = a->filter;
      o.triage = !a->no_triage;
      o.model = a->model.empty() ? suite.model : a->model;
      const std::string out = a->out.empty() ? "out/runs/" + suite.name : a->out;
      const ensemble::StackedEnsemble model = load_model_or_default(o.model == "default" ? "" : o.model, true, o.jobs);
      const fs::path model_file = model_file_of(o.model);
      o.fingerprint = fmt::format("{:016x}", hash_of(file_fingerprint("/proc/self/exe"), file_fingerprint(model_file)));
      o.program_version = DOORSIM_VERSION;
      o.model_hash = model_hash_of(o.model);
      ProgressBar bar("run", "views");
      const auto shard = scenarios::run_suite(suite, model, o, out, [&](int done, int total) { bar(done, total); });
      const int ran = static_cast<int>(shard.views.size()) - shard.resumed;
      std::cout << fmt::format("{} views in {:.1f} s ({:.1f} views/s{}{})\n", shard.views.size(), shard.seconds,
                               shard.seconds > 0 ? ran / shard.seconds : 0.0,
                               shard.resumed ? fmt::format(", {} finished by an earlier run", shard.resumed) : "",
                               shard.redone ? fmt::format(", {} redone: their records were of other inputs", shard.redone) : "");
      if (shard.redone > 0) {
        spdlog::warn("run: {} view record(s) in {}/.views were made from other inputs (suite, scene file, sensor "
                     "profile, detector parameters, model or program) or damaged: those views ran again",
                     shard.redone, out);
      }
      if (o.shard_count > 1) {
        std::cout << fmt::format("shard {} of {} written to {}; combine the shards with `doorsim merge {} DIR... --out DIR`\n",
                                 o.shard, o.shard_count, shard.shard_file.string(), a->suite);
        if (!a->history.empty()) std::cout << "a shard is not recorded in the history: `doorsim merge --history` records the run\n";
        return 0;
      }
      return finish(suite, shard.views, o.model, o.filter, out, a->history);
    };
  });

  auto suite_file = std::make_shared<std::string>();
  auto dirs = std::make_shared<std::vector<std::string>>();
  auto merged_out = std::make_shared<std::string>();
  auto merged_history = std::make_shared<std::string>();
  CLI::App* merge = app.add_subcommand(
      "merge", "Combine the shard outputs of `doorsim run --shard I/N` into the report one run would give");
  merge->add_option("suite", *suite_file, "The suite YAML the shards ran")->required();
  merge->add_option("dirs", *dirs, "Output folders holding shard-I-of-N.jsonl files")->required();
  merge->add_option("--out", *merged_out, "Folder for the merged report")->required();
  merge->add_option("--history", *merged_history, "Record the merged run in this results history (SQLite)");
  merge->callback([&run, suite_file, dirs, merged_out, merged_history] {
    run = [suite_file, dirs, merged_out, merged_history] {
      const scenarios::SuiteSpec suite = scenarios::load_suite(*suite_file);
      if (!merged_history->empty()) reports::check_history(*merged_history);
      std::vector<std::filesystem::path> paths(dirs->begin(), dirs->end());
      std::string filter, model;
      scenarios::ShardExpectation expect;
      expect.program_version = DOORSIM_VERSION;
      expect.model_hash = [](const std::string& m) { return fs::exists(model_file_of(m)) ? model_hash_of(m) : std::string(); };
      std::string model_hash;
      const auto views = scenarios::merge_shards(suite, paths, *merged_out, expect, &filter, &model, &model_hash);
      // The merged view records, as a single run leaves them (what `doorsim compare` reads),
      // unless the output folder holds shard files of its own.
      bool has_shards = false;
      std::error_code ec;
      for (const auto& e : fs::directory_iterator(*merged_out, ec))
        has_shards |= e.path().filename().string().rfind("shard-", 0) == 0 && e.path().extension() == ".jsonl";
      if (!has_shards) {
        scenarios::RunOptions o;
        o.filter = filter;
        o.model = model;
        o.program_version = DOORSIM_VERSION;
        o.model_hash = model_hash;
        scenarios::write_shard_file(suite, o, views, *merged_out);
      }
      return finish(suite, views, model, filter, *merged_out, *merged_history);
    };
  });
}

}  // namespace doorsim::tools
