#pragma once
// The doorsim subcommands. Each registers its options on the CLI11 app and returns the function
// that runs it (exit status: 0 ok, 1 a failed gate, 2 bad input).
#include <CLI/CLI.hpp>
#include <functional>

namespace doorsim::tools {

using Runner = std::function<int()>;

void add_scenes_command(CLI::App& app, Runner& run);
void add_render_command(CLI::App& app, Runner& run);
void add_demo_command(CLI::App& app, Runner& run);
void add_sensor_check_command(CLI::App& app, Runner& run);
void add_sensor_compare_command(CLI::App& app, Runner& run);
void add_detect_command(CLI::App& app, Runner& run);
/// `evaluate`: recorded frames scored against hand labels.
void add_evaluate_command(CLI::App& app, Runner& run);
void add_dataset_command(CLI::App& app, Runner& run);
void add_train_command(CLI::App& app, Runner& run);
void add_ensemble_command(CLI::App& app, Runner& run);
void add_classify_command(CLI::App& app, Runner& run);
/// `run` and `merge`.
void add_run_command(CLI::App& app, Runner& run);
/// `compare` (two runs view by view) and `history` (the results history's trend).
void add_compare_command(CLI::App& app, Runner& run);
void add_history_command(CLI::App& app, Runner& run);

}  // namespace doorsim::tools
