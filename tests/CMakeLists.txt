find_package(GTest REQUIRED)
find_package(benchmark REQUIRED)

# doorsim_test(NAME SOURCES ... LIBS ... LABELS ...): one GoogleTest executable, one ctest test.
# Label the fast ones `quick` so `ctest --preset quick` is the inner loop.
function(doorsim_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE DOORSIM_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
    DOORSIM_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared")
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/common)
  add_test(NAME ${name} COMMAND ${name})
  set_tests_properties(${name} PROPERTIES LABELS "${ARG_LABELS}")
  if("quick" IN_LIST ARG_LABELS)
    set_property(GLOBAL APPEND PROPERTY DOORSIM_QUICK_TESTS ${name})
  endif()
endfunction()

doorsim_test(core_test SOURCES core/yaml_node_test.cpp core/atomic_write_test.cpp core/hash_test.cpp core/rate_stats_test.cpp
  LIBS doorsim::core LABELS quick)
doorsim_test(robot_model_test SOURCES robot_model/reem_model_test.cpp robot_model/look_at_test.cpp
  robot_model/camera_intrinsics_test.cpp LIBS doorsim::robot_model LABELS quick)
doorsim_test(scenes_test SOURCES scenes/scene_spec_test.cpp scenes/fixture_kinds_test.cpp scenes/generator_test.cpp LIBS doorsim::scenes LABELS quick)
doorsim_test(sim_test SOURCES sim/render_test.cpp sim/sensor_test.cpp sim/sensor_stages_test.cpp LIBS doorsim::sim mujoco::mujoco opencv_imgproc LABELS quick)
# sensor_stages_test checks two internal stages of the sensor model against their definitions.
target_include_directories(sim_test PRIVATE ${PROJECT_SOURCE_DIR}/sim/src)
target_include_directories(sim_test SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
doorsim_test(cli_test SOURCES tools/cli_test.cpp
  LIBS mujoco::mujoco ${PCL_LIBRARIES} opencv_imgcodecs nlohmann_json::nlohmann_json fmt::fmt LABELS cli)
target_include_directories(cli_test SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
target_compile_definitions(cli_test PRIVATE DOORSIM_EXE="$<TARGET_FILE:doorsim>" DOORSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(cli_test doorsim)
add_subdirectory(bench)
# Fifty generated scenes compiled and rendered, a new rendering context each (~1 min: not `quick`).
doorsim_test(generated_render_test SOURCES sim/generated_render_test.cpp LIBS doorsim::sim LABELS integration)
target_include_directories(generated_render_test SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
# The sensor model against the published figures (renders ~100 calibration views: not `quick`).
doorsim_test(sensor_check_test SOURCES sim/sensor_check_test.cpp LIBS doorsim::sim LABELS sensor)
# The detector over the approach envelope on rendered catalog scenes (~250 views: not `quick`).
doorsim_test(detector_accuracy_test SOURCES integration/detector_accuracy_test.cpp
  LIBS doorsim::scenarios LABELS integration)
doorsim_test(perception_test SOURCES perception/detector_stages_test.cpp perception/cloud_io_test.cpp perception/depth_image_io_test.cpp perception/handle_geometry_test.cpp perception/operating_envelope_test.cpp
  LIBS doorsim::perception LABELS quick)
doorsim_test(ensemble_test SOURCES ensemble/features_test.cpp ensemble/classifier_test.cpp ensemble/model_file_test.cpp
  ensemble/selection_stats_test.cpp ensemble/stacked_ensemble_test.cpp ensemble/kind_margins_test.cpp ensemble/svm_search_test.cpp
  ensemble/grouped_cv_test.cpp ensemble/grid_results_test.cpp ensemble/leading_components_test.cpp ensemble/symmetric_eigen_test.cpp LIBS doorsim::ensemble opencv_imgproc LABELS quick)
doorsim_test(suite_test SOURCES scenarios/suite_test.cpp scenarios/classify_candidates_test.cpp scenarios/scene_variant_test.cpp scenarios/generated_suite_test.cpp scenarios/hand_labels_test.cpp scenarios/dataset_label_test.cpp LIBS doorsim::scenarios opencv_imgproc LABELS quick)
doorsim_test(suite_run_test SOURCES scenarios/suite_run_test.cpp LIBS doorsim::scenarios LABELS integration)
# Every input of a suite run and of a dataset edited between two runs: stale records redone (~30 s).
doorsim_test(resume_fingerprint_test SOURCES scenarios/resume_fingerprint_test.cpp LIBS doorsim::scenarios LABELS integration)
doorsim_test(dataset_test SOURCES scenarios/dataset_test.cpp scenarios/train_end_to_end_test.cpp scenarios/ensemble_end_to_end_test.cpp
  LIBS doorsim::scenarios doorsim::ensemble LABELS integration)

# doorsim run and doorsim dataset killed with SIGKILL at several points, restarted, and compared
# byte for byte with uninterrupted runs (~1 min; a synthetic ensemble, no default one needed).
doorsim_test(kill_resume_test SOURCES integration/kill_resume_test.cpp LIBS doorsim::ensemble opencv_imgproc LABELS integration)
target_compile_definitions(kill_resume_test PRIVATE DOORSIM_EXE="$<TARGET_FILE:doorsim>")
add_dependencies(kill_resume_test doorsim)

# The default ensemble, built once (from the default dataset) for the tests that use it, and the
# smoke suite as a gate: CI fails when false positives appear or recall drops.
add_test(NAME default_ensemble COMMAND doorsim ensemble --if-missing)
set_tests_properties(default_ensemble PROPERTIES FIXTURES_SETUP default_ensemble LABELS integration TIMEOUT 1800)
add_test(NAME smoke_suite COMMAND doorsim run ${PROJECT_SOURCE_DIR}/scenarios/suites/smoke.yaml
  --out ${CMAKE_BINARY_DIR}/smoke_suite)
set_tests_properties(smoke_suite PROPERTIES FIXTURES_REQUIRED default_ensemble LABELS integration)
set_tests_properties(cli_test PROPERTIES FIXTURES_REQUIRED default_ensemble)
# reports/: comparisons and the results history on hand-made view records and a real SQLite file.
doorsim_test(reports_test SOURCES reports/compare_test.cpp reports/history_test.cpp
  LIBS doorsim::reports SQLite::SQLite3 fmt::fmt opencv_imgcodecs opencv_imgproc LABELS quick)
target_include_directories(reports_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/reports)
# report.html opened in headless Chromium (~10 s; needs Debian's chromium: not `quick`, CI runs it).
doorsim_test(report_html_browser_test SOURCES reports/report_html_browser_test.cpp
  LIBS doorsim::reports opencv_imgcodecs opencv_imgproc LABELS browser)
target_include_directories(report_html_browser_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/reports)
set_tests_properties(report_html_browser_test PROPERTIES TIMEOUT 300)

# The fuzz targets' corpora replayed through the same entry points (label `quick`): tests/fuzz/.
if(NOT DOORSIM_FUZZ)
  add_subdirectory(fuzz)
endif()

# `quick_tests`: every executable the `quick` tests run, and nothing else (the asan preset builds
# only this).
get_property(_doorsim_quick GLOBAL PROPERTY DOORSIM_QUICK_TESTS)
add_custom_target(quick_tests DEPENDS ${_doorsim_quick})
