doorsim_module(scenes
  SOURCES src/semantic_class.cpp src/scene_spec.cpp src/fixture_kinds.cpp src/fixtures/handles.cpp
          src/fixtures/look_alikes.cpp src/fixtures/clutter.cpp src/scene_builder.cpp
          src/mjcf_writer.cpp src/catalog.cpp src/generator.cpp src/generator_config.cpp src/generated_files.cpp
  DEPS doorsim::core Eigen3::Eigen
  PRIVATE_DEPS fmt::fmt)
