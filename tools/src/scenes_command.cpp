// doorsim scenes list | export | generate: the scene catalog and the scene generator.
#include <fmt/format.h>

#include <chrono>
#include <iostream>

#include "commands.h"
#include "doorsim/core/atomic_write.h"
#include "doorsim/robot_model/camera_intrinsics.h"
#include "doorsim/scenes/catalog.h"
#include "doorsim/scenes/generator.h"
#include "doorsim/scenes/scene_builder.h"

namespace doorsim::tools {

void add_scenes_command(CLI::App& app, Runner& run) {
  CLI::App* scenes = app.add_subcommand("scenes", "The scene catalog: list scenes, export MJCF");
  scenes->require_subcommand(1);
  scenes->description("The scene catalog and generator: list scenes, export MJCF, generate scene specs");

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

  CLI::App* gen = scenes->add_subcommand(
      "generate", "Draw scene specs from a generator config's design space (scenes/generators/), one per seed");
  auto config = std::make_shared<std::string>("default");
  auto seed = std::make_shared<std::uint64_t>(0);
  auto count = std::make_shared<int>(1);
  auto gen_out = std::make_shared<std::string>();
  gen->add_option("--config", *config, "Generator config: a name in scenes/generators/ or a YAML file")
      ->capture_default_str();
  gen->add_option("--seed", *seed, "First seed (scenes/generators/README.md: the reserved ranges)")->required();
  gen->add_option("--count", *count, "Scenes to draw: seeds SEED … SEED+COUNT-1")
      ->capture_default_str()
      ->check(CLI::Range(1, 1000000));
  gen->add_option("--out", *gen_out, "Output folder: gen_NNNNNNN.yaml per scene and index.csv")->required();
  gen->callback([&run, config, seed, count, gen_out] {
    run = [config, seed, count, gen_out] {
      const auto t0 = std::chrono::steady_clock::now();
      const scenes::GeneratorConfig c = scenes::resolve_generator_config(*config);
      const scenes::GenerateSummary s = scenes::write_generated_scenes(c, *seed, *count, *gen_out);
      const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      std::string kinds;
      for (const auto& [kind, n] : s.handles_by_kind) kinds += fmt::format("{}{} {}", kinds.empty() ? "" : ", ", n, kind);
      std::cout << fmt::format("wrote {} scenes (seeds {}–{}) to {} in {:.2f} s: {} doors, {} with a handle ({}), {} walls\n",
                               s.scenes, *seed, *seed + static_cast<std::uint64_t>(*count) - 1, *gen_out, seconds, s.doors,
                               s.with_handle, kinds.empty() ? "-" : kinds, s.scenes - s.doors);
      std::cout << fmt::format("redraws: {} (parts drawn again because they did not fit)\n", s.redraws);
      return 0;
    };
  });
}

}  // namespace doorsim::tools
