// Generated scenes as files: one spec per seed and an index, for `doorsim scenes generate`.
#include <fmt/format.h>

#include <map>
#include <sstream>

#include "doorsim/core/atomic_write.h"
#include "doorsim/scenes/fixture_kinds.h"
#include "doorsim/scenes/generator.h"

namespace doorsim::scenes {

GenerateSummary write_generated_scenes(const GeneratorConfig& config, std::uint64_t first_seed, int count,
                                       const std::filesystem::path& dir) {
  GenerateSummary summary;
  std::map<std::string, int> kinds;
  std::ostringstream index;
  index << "scene,family,seed,door,handle,handle_material,fixtures,redraws\n";
  for (int i = 0; i < count; ++i) {
    const GeneratedScene g = generate_scene(config, first_seed + static_cast<std::uint64_t>(i));
    write_text_atomically(dir / (g.spec.name + ".yaml"), g.yaml);
    // The handle is the one fixture of a handle kind: its truth is in scene_builder, but the
    // generator draws at most one, so the index reads it from the spec.
    std::string handle = "none", material = "";
    for (const auto& f : g.spec.fixtures)
      if (is_handle_kind(f.kind)) handle = f.kind, material = to_string(f.material);
    ++summary.scenes;
    summary.doors += g.spec.door.present;
    summary.with_handle += handle != "none";
    summary.redraws += g.redraws;
    if (handle != "none") ++kinds[handle];
    index << fmt::format("{},{},{},{},{},{},{},{}\n", g.spec.name, g.spec.family, g.seed, g.spec.door.present ? 1 : 0, handle,
                         material, fixtures_summary(g.spec), g.redraws);
  }
  write_text_atomically(dir / "index.csv", index.str());
  summary.handles_by_kind.assign(kinds.begin(), kinds.end());
  return summary;
}

}  // namespace doorsim::scenes
