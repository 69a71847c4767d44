// doorsim demo: the Quick start's main job — render the demo set of catalog scenes.
#include <fmt/format.h>

#include <iostream>
#include <opencv2/imgcodecs.hpp>

#include "commands.h"
#include "doorsim/core/atomic_write.h"
#include "doorsim/core/data_dir.h"
#include "doorsim/core/image_write.h"
#include "doorsim/core/yaml_node.h"
#include "doorsim/robot_model/base_pose.h"
#include "doorsim/scenes/catalog.h"
#include "doorsim/sim/frame_io.h"
#include "view_render.h"

namespace doorsim::tools {

void add_demo_command(CLI::App& app, Runner& run) {
  auto out = std::make_shared<std::string>("out/demo");
  auto set = std::make_shared<std::string>((data_dir() / "scenes" / "demo_set.yaml").string());
  CLI::App* cmd = app.add_subcommand(
      "demo", "Render the demo set of catalog scenes (scenes/demo_set.yaml), one frame folder per view, "
              "plus overview.png");
  cmd->add_option("--out", *out, "Output folder")->capture_default_str();
  cmd->add_option("--set", *set, "Demo set YAML (views: [{scene, approach: [d, l, yaw_deg]}])")->capture_default_str();
  cmd->callback([&run, out, set] {
    run = [out, set] {
      const YamlNode root = YamlNode::load_file(*set);
      const sim::SensorProfile sensor = sim::load_sensor_profile("xtion");
      root.allow_only({"views"});
      const YamlNode views = root["views"];
      std::vector<cv::Mat> rows;
      for (std::size_t i = 0; i < views.size(); ++i) {
        const YamlNode v = views.at(i);
        v.allow_only({"scene", "approach"});
        const std::vector<double> a = v.numbers_or("approach", {1.0, 0.0, 0.0}, -180.0, 180.0);
        const scenes::SceneSpec spec = scenes::resolve_scene(v.string("scene"));
        sim::ViewRequest view;
        view.X_WB = robot_model::base_pose({a[0], a[1], a[2] * M_PI / 180.0});
        view.aim = sim::HeadAim::kLookAtHandle;
        view.with_rgb = true;
        view.sensor_seed = i;
        const sim::Frame frame = render_view(spec, view, sensor);
        const std::filesystem::path dir = std::filesystem::path(*out) / fmt::format("{:02d}_{}", i, spec.name);
        sim::write_frame(dir, frame);
        std::cout << fmt::format("{}  (approach {:.2f} m, {:+.2f} m, {:+.0f} deg)\n", dir.string(), a[0], a[1], a[2]);
        print_frame_summary(std::cout, frame);
        rows.push_back(frame_overview(frame));
      }
      cv::Mat overview;
      cv::vconcat(rows, overview);
      const auto overview_path = std::filesystem::path(*out) / "overview.png";
      write_image_atomically(overview_path, overview);
      std::cout << fmt::format("\n{} views rendered into {}/ (each: cloud.pcd depth.png rgb.png labels.png dropout.png "
                               "truth.json); side-by-side overview: {}\n",
                               views.size(), *out, overview_path.string());
      return 0;
    };
  });
}

}  // namespace doorsim::tools
