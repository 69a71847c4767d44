// doorsim classify: the stacked ensemble on candidate (shadow) images.
#include <fmt/format.h>

#include <filesystem>
#include <iostream>
#include <opencv2/imgcodecs.hpp>

#include "commands.h"
#include "default_ensemble.h"
#include "doorsim/core/input_error.h"
#include "doorsim/ensemble/training_run.h"
#include "doorsim/scenarios/candidate_sizes.h"

namespace doorsim::tools {
namespace {
namespace fs = std::filesystem;

// A shadow image's height image, for an ensemble whose members read it: beside it in a `detect`
// folder (shadow_NN.png, height_NN.png), or under height/ in a `dataset` folder (the manifest up
// to three folders above the image).
fs::path height_image_for(const fs::path& shadow) {
  const std::string name = shadow.filename().string();
  if (name.rfind("shadow_", 0) == 0) return shadow.parent_path() / ("height_" + name.substr(7));
  fs::path dir = fs::absolute(shadow).parent_path();
  for (int up = 0; up < 3 && !dir.empty(); ++up, dir = dir.parent_path()) {
    if (fs::exists(dir / "manifest.csv")) return dir / ensemble::height_image_path(fs::relative(fs::absolute(shadow), dir).generic_string());
  }
  return {};
}

}  // namespace

void add_classify_command(CLI::App& app, Runner& run) {
  auto model = std::make_shared<std::string>();
  auto images = std::make_shared<std::vector<std::string>>();
  CLI::App* cmd = app.add_subcommand(
      "classify", "Classify candidate shadow images with a stacked ensemble: type, MLP outputs, margin and "
                  "whether the answer is accepted or \"unsure\"");
  cmd->add_option("--model", *model, "Ensemble file (default: the default ensemble, see `doorsim ensemble`)");
  cmd->add_option("images", *images, "Shadow images (PNG, as `doorsim detect` and `doorsim dataset` write them)")
      ->required();
  cmd->callback([&run, model, images] {
    run = [model, images] {
      const ensemble::StackedEnsemble e = load_model_or_default(*model, false, 2);
      std::vector<cv::Mat> mats;
      for (const auto& f : *images) {
        cv::Mat m = cv::imread(f, cv::IMREAD_GRAYSCALE);
        if (m.empty()) throw InputError(f, "", "", "not a readable image");
        if (e.needs_height()) {
          const fs::path h = height_image_for(f);
          const cv::Mat height = h.empty() ? cv::Mat() : cv::imread(h.string(), cv::IMREAD_GRAYSCALE);
          if (height.empty() || height.size() != m.size()) {
            throw InputError(f, "height image", h.string(),
                             "this ensemble's members read the height image: classify images of a `doorsim detect` folder "
                             "(height_NN.png beside shadow_NN.png) or of a dataset made with `height_images: true`");
          }
          m = ensemble::candidate_channels(m, height);
        }
        mats.push_back(m);
      }
      const auto decisions = e.classify(mats, e.needs_sizes() ? scenarios::candidate_sizes(*images) : cv::Mat());
      if (e.kind_rule() == ensemble::KindMargins::kNone) {
        std::cout << fmt::format("{} image(s); margins for acceptance: Type 1 {:.3f}, Type 2 {:.3f}\n", mats.size(),
                                 e.margins()[1], e.margins()[2]);
      } else {
        const auto& k = e.kind_margins();
        std::cout << fmt::format("{} image(s); margins for acceptance (solid / reflective hole): Type 1 {:.3f} / {:.3f}, "
                                 "Type 2 {:.3f} / {:.3f}\n",
                                 mats.size(), k[0][1], k[1][1], k[0][2], k[1][2]);
      }
      for (std::size_t i = 0; i < decisions.size(); ++i) {
        const auto& d = decisions[i];
        std::cout << fmt::format("{}: {} ({}) outputs [{:+.3f} {:+.3f} {:+.3f}] margin {:.3f}\n", (*images)[i],
                                 d.label(), d.type == 0 ? "no handle" : (d.accepted ? "accepted" : "rejected"),
                                 d.outputs[0], d.outputs[1], d.outputs[2], d.margin);
      }
      return 0;
    };
  });
}

}  // namespace doorsim::tools
