// doorsim render: one view of a scene from REEM's head camera, written as a frame folder.
#include <iostream>

#include "cli_values.h"
#include "commands.h"
#include "doorsim/scenes/catalog.h"
#include "doorsim/sim/frame_io.h"
#include "view_render.h"

namespace doorsim::tools {

namespace {
struct RenderArgs {
  std::string scene, approach, base, head, out, sensor = "xtion";
  std::uint64_t seed = 0;
  bool look_at_handle = false, look_at_door = false, no_rgb = false;
};
}  // namespace

void add_render_command(CLI::App& app, Runner& run) {
  auto a = std::make_shared<RenderArgs>();
  CLI::App* cmd = app.add_subcommand(
      "render",
      "Render one view of a scene from REEM's head camera through the depth sensor model: cloud.pcd, "
      "depth.png, rgb.png, labels.png, dropout.png, truth.json");
  cmd->add_option("--scene", a->scene, "Catalog scene name or path to a scene spec YAML")->required();
  auto* approach = cmd->add_option("--approach", a->approach,
                                   "Robot pose relative to the door: \"distance_m lateral_m yaw_deg\" "
                                   "(lateral + to the robot's left, yaw + turns left)");
  auto* base = cmd->add_option("--base", a->base, "Robot base pose in W: \"x_m y_m yaw_deg\"");
  approach->excludes(base);
  base->excludes(approach);
  auto* head = cmd->add_option("--head", a->head, "Head joints \"pan_deg tilt_deg\" (default: --look-at-handle)");
  auto* lah = cmd->add_flag("--look-at-handle", a->look_at_handle, "Aim the head at the first handle's grasp point");
  auto* lad = cmd->add_flag("--look-at-door", a->look_at_door, "Aim the head at the centre of the door leaf");
  head->excludes(lah)->excludes(lad);
  lah->excludes(lad);
  cmd->add_flag("--no-rgb", a->no_rgb, "Skip the lit colour pass (depth and labels only)");
  cmd->add_option("--sensor", a->sensor, "Sensor profile: xtion, kinect_v1, ideal, or a profile YAML")
      ->capture_default_str();
  cmd->add_option("--seed", a->seed, "Sensor noise seed")->capture_default_str();
  cmd->add_option("--out", a->out, "Output folder")->required();
  cmd->callback([&run, a] {
    run = [a] {
      const scenes::SceneSpec spec = scenes::resolve_scene(a->scene);
      const sim::SensorProfile sensor = sim::load_sensor_profile(a->sensor);
      sim::ViewRequest view;
      if (!a->base.empty()) {
        view.X_WB = parse_base("--base", a->base);
      } else {
        view.X_WB = robot_model::base_pose(parse_approach("--approach", a->approach.empty() ? "1.0 0 0" : a->approach));
      }
      if (!a->head.empty()) {
        view.aim = sim::HeadAim::kJoints;
        parse_head("--head", a->head, view.joints);
      } else {
        view.aim = a->look_at_door ? sim::HeadAim::kLookAtDoorCentre : sim::HeadAim::kLookAtHandle;
      }
      view.with_rgb = !a->no_rgb;
      view.sensor_seed = a->seed;
      const sim::Frame frame = render_view(spec, view, sensor);
      sim::write_frame(a->out, frame);
      std::cout << "rendered " << spec.name << " into " << a->out << "/\n";
      print_frame_summary(std::cout, frame);
      return 0;
    };
  });
}

}  // namespace doorsim::tools
