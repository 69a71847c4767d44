doorsim_module(core
  SOURCES src/input_error.cpp src/atomic_write.cpp src/yaml_node.cpp src/data_dir.cpp
  DEPS yaml-cpp Eigen3::Eigen)
