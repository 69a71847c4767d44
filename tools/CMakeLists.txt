add_executable(doorsim
  src/main.cpp src/cli_values.cpp src/view_render.cpp src/scenes_command.cpp src/render_command.cpp src/demo_command.cpp
  src/sensor_check_command.cpp src/sensor_compare_command.cpp src/detect_command.cpp src/dataset_command.cpp src/train_command.cpp
  src/default_ensemble.cpp src/classify_command.cpp src/ensemble_command.cpp src/run_command.cpp src/progress_bar.cpp
  src/compare_command.cpp src/history_command.cpp src/evaluate_command.cpp)
target_include_directories(doorsim PRIVATE src)
target_link_libraries(doorsim PRIVATE doorsim::reports doorsim::ensemble doorsim::scenarios doorsim::perception doorsim::sim doorsim::scenes doorsim::robot_model doorsim::core
  CLI11::CLI11 spdlog::spdlog nlohmann_json::nlohmann_json opencv_imgproc opencv_imgcodecs)
target_compile_definitions(doorsim PRIVATE DOORSIM_VERSION="${DOORSIM_VERSION}")
