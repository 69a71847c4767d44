// doorsim dataset: synthetic training data — shadow images labelled from scene truth.
#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <chrono>
#include <cstdio>
#include <iostream>

#include "commands.h"
#include "progress_bar.h"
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
      ProgressBar bar("dataset", "views");
      const scenarios::DatasetSummary s =
          scenarios::generate_dataset(c, *out, *jobs, [&](int done, int total) { bar(done, total); }, DOORSIM_VERSION);
      if (s.views_redone > 0) {
        spdlog::warn("dataset: {} view record(s) in {}/.views were made from other inputs (config, scene file, sensor "
                     "profile or program): those views ran again",
                     s.views_redone, *out);
      }
      std::cout << fmt::format("dataset in {}/: {} images from {} views ({} done by an earlier run, {} redone: their "
                               "records were of other inputs; {} scene-variant redraws) in {:.1f} s\n",
                               *out, s.images, s.views, s.views_resumed, s.views_redone, s.variant_redraws, s.seconds);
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
