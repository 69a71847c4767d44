doorsim_module(scenarios
  SOURCES src/dataset.cpp src/scene_variant.cpp src/truth_match.cpp src/suite.cpp src/view_result.cpp src/suite_report.cpp
    src/suite_runner.cpp src/classify_candidates.cpp src/provenance.cpp src/view_perturbation.cpp src/hand_labels.cpp src/dataset_label.cpp
    src/miss_cause.cpp src/candidate_sizes.cpp
  DEPS doorsim::ensemble doorsim::perception doorsim::sim doorsim::scenes doorsim::robot_model doorsim::core nlohmann_json::nlohmann_json
  PRIVATE_DEPS TBB::tbb fmt::fmt opencv_imgcodecs opencv_imgproc yaml-cpp)
