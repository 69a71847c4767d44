doorsim_module(scenarios
  SOURCES src/dataset.cpp
  DEPS doorsim::perception doorsim::sim doorsim::scenes doorsim::robot_model doorsim::core
  PRIVATE_DEPS TBB::tbb fmt::fmt opencv_imgcodecs)
