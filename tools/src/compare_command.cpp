// doorsim compare: two runs of one suite, view by view.
#include <fmt/format.h>

#include <filesystem>
#include <iostream>

#include "commands.h"
#include "doorsim/reports/compare_writer.h"

namespace doorsim::tools {

void add_compare_command(CLI::App& app, Runner& run) {
  struct Args {
    std::string base, now, out;
    reports::CompareOptions options;
  };
  auto a = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand(
      "compare", "Compare two runs of one suite view by view (false positives gained and lost, handles newly missed "
                 "and found, McNemar's exact test); exit 1 when NEW got worse beyond the limits, 2 on bad input");
  cmd->add_option("base", a->base, "BASE run folder (what `doorsim run --out` or `doorsim merge --out` wrote)")->required();
  cmd->add_option("new", a->now, "NEW run folder, of the same suite and views")->required();
  cmd->add_option("--out", a->out, "Folder for compare.md, compare.json, report.html and triage/ (default: NEW/compare)");
  cmd->add_option("--grasp-threshold-m", a->options.grasp_threshold_m, "Report grasp error changes larger than this (m)")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 1.0));
  cmd->add_option("--max-new-fp-views", a->options.max_new_fp_views, "Fail when more views than this gained a false positive")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--alpha", a->options.alpha, "Fail when recall dropped with McNemar's p below this")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 1.0));
  cmd->callback([&run, a] {
    run = [a] {
      const reports::RunFolder base = reports::load_run_folder(a->base);
      const reports::RunFolder now = reports::load_run_folder(a->now);
      const reports::Comparison c = reports::compare_runs(base, now, a->options);
      const std::filesystem::path out = a->out.empty() ? std::filesystem::path(a->now) / "compare" : std::filesystem::path(a->out);
      reports::write_comparison(c, base, now, out);
      const auto& t = c.total;
      std::cout << fmt::format("compare {}: {} — {} views paired, {} worse, {} better\n", c.suite, c.pass() ? "PASS" : "FAIL",
                               t.views, t.worse_views, t.better_views);
      std::cout << fmt::format("  views with a false positive: {} → {} (gained {}, lost {}; McNemar p = {:.4g})\n",
                               t.base_fp_views, t.new_fp_views, t.gained_fp, t.lost_fp, t.fp_test.p);
      std::cout << fmt::format("  handles found: {} → {} of {} (newly missed {}, newly found {}; McNemar p = {:.4g})\n",
                               t.base_found, t.new_found, t.handles, t.newly_missed, t.newly_found, t.recall_test.p);
      for (const auto& r : c.reasons) std::cout << "  FAIL " << r << "\n";
      std::cout << fmt::format("  reports: {0}/compare.md, {0}/report.html, {0}/compare.json, {0}/triage/\n", out.string());
      return c.pass() ? 0 : 1;
    };
  });
}

}  // namespace doorsim::tools
