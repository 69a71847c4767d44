// doorsim scenes list | export: the scene catalog.
#include <fmt/format.h>

#include <iostream>

#include "commands.h"
#include "doorsim/core/atomic_write.h"
#include "doorsim/robot_model/camera_intrinsics.h"
#include "doorsim/scenes/catalog.h"
#include "doorsim/scenes/scene_builder.h"

namespace doorsim::tools {

void add_scenes_command(CLI::App& app, Runner& run) {
  CLI::App* scenes = app.add_subcommand("scenes", "The scene catalog: list scenes, export MJCF");
  scenes->require_subcommand(1);

  CLI::App* list = scenes->add_subcommand(
      "list", "Print every catalog scene: name, family, handles and distractors");
  list->callback([&run] {
    run = [] {
      const auto names = scenes::catalog_names();
      std::cout << fmt::format("{:<30} {:<15} {}\n", "SCENE", "FAMILY", "FIXTURES (kind/material@height_m)");
      for (const auto& name : names) {
        const scenes::SceneBuild b = scenes::build_scene(scenes::load_catalog_scene(name));
        std::string fixtures;
        for (std::size_t i = 0; i < b.spec.fixtures.size(); ++i) {
          const auto& f = b.spec.fixtures[i];
          fixtures += fmt::format("{}{}/{}@{:.2f}", fixtures.empty() ? "" : ", ", f.kind,
                                  scenes::to_string(f.material), f.height_m);
        }
        if (!b.truth.door.present) fixtures = "(no door) " + fixtures;
        std::cout << fmt::format("{:<30} {:<15} {}\n", name, b.spec.family, fixtures.empty() ? "-" : fixtures);
      }
      std::cout << names.size() << " scenes in " << scenes::catalog_dir().string() << "\n";
      return 0;
    };
  });

  CLI::App* exp = scenes->add_subcommand(
      "export", "Write a scene's MJCF, to open in MuJoCo's own viewer (`simulate FILE.xml`)");
  auto name = std::make_shared<std::string>();
  auto out = std::make_shared<std::string>();
  exp->add_option("scene", *name, "Catalog scene name or path to a scene spec YAML")->required();
  exp->add_option("--out", *out, "Output MJCF file")->required();
  exp->callback([&run, name, out] {
    run = [name, out] {
      const scenes::SceneBuild b = scenes::build_scene(scenes::resolve_scene(*name));
      const auto k = robot_model::CameraIntrinsics::xtion();
      write_text_atomically(*out, scenes::to_mjcf(b, {k.width, k.height}));
      std::cout << "wrote " << *out << " (" << b.geoms.size() << " geoms, " << b.truth.handles.size()
                << " handles)\n";
      return 0;
    };
  });
}

}  // namespace doorsim::tools
