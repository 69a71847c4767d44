// Generator configs (scenes/generators/*.yaml): scenes::load_generator_config on the bytes as a
// file, then one scene drawn from it (as `scenes generate` and a suite's `generated:` do).
#include "doorsim/scenes/generator.h"
#include "fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto file = doorsim::fuzz::write_input(data, size, "generator.yaml");
  doorsim::fuzz::expect_only_input_errors([&] {
    const doorsim::scenes::GeneratorConfig config = doorsim::scenes::load_generator_config(file);
    (void)doorsim::scenes::generate_scene(config, 1000);
  });
  return 0;
}
