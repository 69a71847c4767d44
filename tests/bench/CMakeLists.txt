# Google Benchmark programs. They are built with the tests; each also runs once, very briefly, as a
# ctest smoke test (label `bench`) so a broken benchmark is caught. Figures: docs/PERFORMANCE.md.
function(doorsim_bench name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} benchmark::benchmark)
  add_test(NAME ${name}_smoke COMMAND ${name} --benchmark_min_time=0.001)
  set_tests_properties(${name}_smoke PROPERTIES LABELS "bench")
endfunction()

doorsim_bench(render_bench SOURCES render_bench.cpp LIBS doorsim::sim)
doorsim_bench(sensor_bench SOURCES sensor_bench.cpp LIBS doorsim::sim)
doorsim_bench(detector_bench SOURCES detector_bench.cpp LIBS doorsim::perception doorsim::sim opencv_imgcodecs)
doorsim_bench(classify_bench SOURCES classify_bench.cpp LIBS doorsim::ensemble doorsim::perception doorsim::sim TBB::tbb)
doorsim_bench(run_bench SOURCES run_bench.cpp LIBS doorsim::scenarios)
# The HOG PCA fit by each solver (synthetic rows; DOORSIM_PCA_BENCH_FEATURES sets their width).
doorsim_bench(pca_bench SOURCES pca_bench.cpp LIBS doorsim::ensemble)
doorsim_bench(generator_bench SOURCES generator_bench.cpp LIBS doorsim::scenes)
set_tests_properties(classify_bench_smoke run_bench_smoke PROPERTIES FIXTURES_REQUIRED default_ensemble)
# The thesis grid's per-fold cost; its data (the thesis-sized dataset) is not built by the tests,
# so the smoke run reports the missing data and exits.
doorsim_bench(grid_fold_bench SOURCES grid_fold_bench.cpp LIBS doorsim::ensemble doorsim::core TBB::tbb)
# Peak memory over a 2,000-view run (the smoke run: 64 views, no default ensemble needed).
doorsim_bench(memory_bench SOURCES memory_bench.cpp LIBS doorsim::scenarios opencv_imgproc)
target_include_directories(memory_bench PRIVATE ${PROJECT_SOURCE_DIR}/tests/common)
set_tests_properties(memory_bench_smoke PROPERTIES ENVIRONMENT "DOORSIM_MEMORY_BENCH_VIEWS=64")
