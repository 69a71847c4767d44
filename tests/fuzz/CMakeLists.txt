# Fuzz targets, one per input format (docs/TESTING.md). Each *_fuzz.cpp defines
# LLVMFuzzerTestOneInput over the real parser, and is built two ways:
# - DOORSIM_FUZZ=ON (the `fuzz` preset: clang, -fsanitize=fuzzer-no-link,address,undefined):
#   fuzz_NAME, a libFuzzer executable (-fsanitize=fuzzer), all of them under the target `fuzz_targets`;
# - otherwise (the normal build): fuzz_replay_NAME, the same source with replay_main.cpp, and a
#   `quick` ctest test that replays every file of corpus/NAME/ (seeds and kept findings).
set(DOORSIM_FUZZ_CORPUS ${CMAKE_CURRENT_SOURCE_DIR}/corpus)
if(NOT DOORSIM_FUZZ)
  # The asan preset sets it OFF (valgrind cannot run ASan programs).
  find_program(DOORSIM_VALGRIND valgrind)
  if(DOORSIM_VALGRIND MATCHES "NOTFOUND")
    message(WARNING "valgrind not found: the fuzz corpora replay without the memcheck tests (scripts/setup.sh installs it)")
  endif()
endif()

function(doorsim_fuzz_target name)
  cmake_parse_arguments(ARG "" "" "LIBS" ${ARGN})
  if(DOORSIM_FUZZ)
    set(exe fuzz_${name})
    add_executable(${exe} ${name}_fuzz.cpp fuzz_support.cpp)
    target_link_options(${exe} PRIVATE -fsanitize=fuzzer)
    set_property(GLOBAL APPEND PROPERTY DOORSIM_FUZZ_EXECUTABLES ${exe})
  else()
    set(exe fuzz_replay_${name})
    add_executable(${exe} ${name}_fuzz.cpp fuzz_support.cpp replay_main.cpp)
    add_test(NAME ${exe} COMMAND ${exe} ${DOORSIM_FUZZ_CORPUS}/${name})
    set_tests_properties(${exe} PROPERTIES LABELS quick TIMEOUT 300)
    set_property(GLOBAL APPEND PROPERTY DOORSIM_QUICK_TESTS ${exe})
    # The same replay under valgrind: PCL, OpenCV and yaml-cpp are Debian's builds, which ASan
    # does not instrument, so a write past a buffer inside them is invisible to the fuzz preset
    # until it corrupts the allocator (session 15: PCL's ASCII reader, docs/TESTING.md).
    if(DOORSIM_VALGRIND)
      add_test(NAME ${exe}_memcheck COMMAND ${DOORSIM_VALGRIND} -q --error-exitcode=1 --leak-check=no
               $<TARGET_FILE:${exe}> ${DOORSIM_FUZZ_CORPUS}/${name})
      set_tests_properties(${exe}_memcheck PROPERTIES LABELS quick TIMEOUT 600)
    endif()
  endif()
  target_link_libraries(${exe} PRIVATE ${ARG_LIBS})
  target_include_directories(${exe} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
endfunction()

doorsim_fuzz_target(pcd LIBS doorsim::perception)
doorsim_fuzz_target(scene_spec LIBS doorsim::scenes)
doorsim_fuzz_target(generator_config LIBS doorsim::scenes)
doorsim_fuzz_target(sensor_profile LIBS doorsim::sim)
doorsim_fuzz_target(detector_params LIBS doorsim::perception)
doorsim_fuzz_target(model_file LIBS doorsim::ensemble)
doorsim_fuzz_target(ensemble_file LIBS doorsim::ensemble)
doorsim_fuzz_target(suite LIBS doorsim::scenarios)
doorsim_fuzz_target(view_records LIBS doorsim::scenarios nlohmann_json::nlohmann_json)
doorsim_fuzz_target(dataset_config LIBS doorsim::scenarios)

if(DOORSIM_FUZZ)
  get_property(_doorsim_fuzz GLOBAL PROPERTY DOORSIM_FUZZ_EXECUTABLES)
  add_custom_target(fuzz_targets DEPENDS ${_doorsim_fuzz})
endif()

# The generated seeds (PCD encodings, a model file, an ensemble file): see make_seeds.cpp.
if(NOT DOORSIM_FUZZ)
  add_executable(fuzz_make_seeds EXCLUDE_FROM_ALL make_seeds.cpp)
  target_link_libraries(fuzz_make_seeds PRIVATE doorsim::ensemble doorsim::perception opencv_imgproc)
  target_include_directories(fuzz_make_seeds PRIVATE ${PROJECT_SOURCE_DIR}/tests/common)
endif()
