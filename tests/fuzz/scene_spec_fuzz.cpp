// Scene specs (scenes/catalog/*.yaml, a suite's scene files): scenes::load_scene_spec on the bytes
// as a file, then what every user of a spec does next: build_scene (placing every part, checking
// fits) and to_mjcf (the model MuJoCo compiles).
#include "doorsim/scenes/scene_builder.h"
#include "doorsim/scenes/scene_spec.h"
#include "fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto file = doorsim::fuzz::write_input(data, size, "scene.yaml");
  doorsim::fuzz::expect_only_input_errors([&] {
    const doorsim::scenes::SceneSpec spec = doorsim::scenes::load_scene_spec(file);
    const doorsim::scenes::SceneBuild build = doorsim::scenes::build_scene(spec);
    (void)doorsim::scenes::to_mjcf(build);
  });
  return 0;
}
