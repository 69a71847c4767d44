// doorsim dataset: synthetic training data — shadow images labelled from scene truth.
#include <fmt/format.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <iostream>
#include <mutex>

#include "commands.h"
#include "doorsim/scenarios/dataset.h"

namespace doorsim::tools {

void add_dataset_command(CLI::App& app, Runner& run) {
  auto config = std::make_shared<std::string>(scenarios::default_dataset_config().string());
  auto out = std::make_shared<std::string>();
  auto jobs = std::make_shared<int>(2);
  CLI::App* cmd = app.add_subcommand(
      "dataset", "Render, detect and label: shadow images in OUT/{train,val,test}/{type0,type1,type2}/ and "
                 "OUT/manifest.csv (resumable: rerun to finish an interrupted run)");
  cmd->add_option("--config", *config, "Dataset config YAML")->capture_default_str();
  cmd->add_option("--out", *out, "Output folder")->required();
  cmd->add_option("--jobs", *jobs, "Worker threads (the output does not depend on it)")->capture_default_str()->check(CLI::Range(1, 64));
  cmd->callback([&run, config, out, jobs] {
    run = [config, out, jobs] {
      const scenarios::DatasetConfig c = scenarios::load_dataset_config(*config);
      const bool tty = isatty(fileno(stderr));
      std::mutex m;
      auto last = std::chrono::steady_clock::now();
      const auto progress = [&](int done, int total) {
        std::lock_guard<std::mutex> lock(m);
        const auto now = std::chrono::steady_clock::now();
        if (tty) {
          const int width = 40, filled = total ? width * done / total : width;
          std::fprintf(stderr, "\r[%s%s] %d/%d views", std::string(filled, '#').c_str(),
                       std::string(width - filled, '.').c_str(), done, total);
          if (done == total) std::fprintf(stderr, "\n");
        } else if (done == total || now - last > std::chrono::seconds(10)) {
          std::fprintf(stderr, "doorsim: dataset: %d/%d views\n", done, total);
          last = now;
        }
      };
      const scenarios::DatasetSummary s = scenarios::generate_dataset(c, *out, *jobs, progress);
      std::cout << fmt::format("dataset in {}/: {} images from {} views ({} done by an earlier run) in {:.1f} s\n", *out,
                               s.images, s.views, s.views_resumed, s.seconds);
      std::cout << fmt::format("  {:<6} {:>7} {:>7} {:>7}\n", "split", "type0", "type1", "type2");
      for (const char* split : {"train", "val", "test"}) {
        auto it = s.counts.find(split);
        auto count = [&](const char* label) {
          if (it == s.counts.end()) return 0;
          auto jt = it->second.find(label);
          return jt == it->second.end() ? 0 : jt->second;
        };
        std::cout << fmt::format("  {:<6} {:>7} {:>7} {:>7}\n", split, count("type0"), count("type1"), count("type2"));
      }
      std::cout << "  manifest: " << (std::filesystem::path(*out) / "manifest.csv").string() << "\n";
      return 0;
    };
  });
}

}  // namespace doorsim::tools
