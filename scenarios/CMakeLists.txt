doorsim_module(scenarios
  SOURCES src/dataset.cpp src/truth_match.cpp
  DEPS doorsim::perception doorsim::sim doorsim::scenes doorsim::robot_model doorsim::core nlohmann_json::nlohmann_json
  PRIVATE_DEPS TBB::tbb fmt::fmt opencv_imgcodecs)
