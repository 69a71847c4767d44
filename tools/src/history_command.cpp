// doorsim history: the trend of a suite's figures over the runs recorded with `run --history`.
#include <fmt/format.h>

#include <iostream>

#include "commands.h"
#include "doorsim/reports/history.h"

namespace doorsim::tools {

void add_history_command(CLI::App& app, Runner& run) {
  auto file = std::make_shared<std::string>();
  auto suite = std::make_shared<std::string>();
  CLI::App* cmd = app.add_subcommand(
      "history", "Print the trend of each figure over the runs recorded in a results history (`run --history FILE`)");
  cmd->add_option("file", *file, "The results history (SQLite)")->required();
  cmd->add_option("--suite", *suite, "Only the runs of this suite");
  cmd->callback([&run, file, suite] {
    run = [file, suite] {
      const auto rows = reports::read_history(*file, *suite);
      if (rows.empty()) {
        std::cout << fmt::format("{}: no run recorded{}\n", *file, suite->empty() ? "" : " for suite " + *suite);
        return 0;
      }
      std::cout << reports::history_table(rows);
      return 0;
    };
  });
}

}  // namespace doorsim::tools
