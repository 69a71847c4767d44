doorsim_module(core
  SOURCES src/input_error.cpp src/atomic_write.cpp src/yaml_node.cpp src/data_dir.cpp src/image_write.cpp src/xml_escape.cpp src/csv_field.cpp src/hash.cpp src/fingerprint.cpp src/rate_stats.cpp
  DEPS yaml-cpp Eigen3::Eigen opencv_core
  PRIVATE_DEPS opencv_imgcodecs)
