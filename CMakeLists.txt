cmake_minimum_required(VERSION 3.22)
# C is needed because PCL's config pulls VTK, whose MPI target requires the C language.
project(doorsim VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  # Paths relative to the source tree, so a fresh clone in another folder (CI's) hits the cache a
  # build elsewhere filled; the PCH-heavy targets need the sloppiness to be cached at all.
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CMAKE_COMMAND} -E env CCACHE_BASEDIR=${PROJECT_SOURCE_DIR} CCACHE_NOHASHDIR=1
      CCACHE_SLOPPINESS=pch_defines,time_macros,include_file_mtime,include_file_ctime ${CCACHE_PROGRAM})
endif()

option(DOORSIM_BUILD_TESTS "Build the GoogleTest suites and benchmarks" ON)
# The `fuzz` preset: libFuzzer executables of tests/fuzz/ (needs clang; docs/TESTING.md).
option(DOORSIM_FUZZ "Build the libFuzzer targets of tests/fuzz (clang only)" OFF)

add_compile_options(-Wall -Wextra -Wpedantic)

# Source-tree data (URDF, scene catalog, sensor profiles) is found through this path unless the
# DOORSIM_DATA_DIR environment variable overrides it at run time.
set(DOORSIM_DATA_DIR "${CMAKE_CURRENT_SOURCE_DIR}")

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)
find_package(spdlog REQUIRED)
find_package(TBB REQUIRED)
find_package(urdfdom REQUIRED)
find_package(mujoco REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs ml objdetect)
find_package(PCL 1.10 REQUIRED COMPONENTS common io filters sample_consensus segmentation surface search kdtree)
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
# The results history (reports/): Debian's libsqlite3-dev, through its C API.
find_package(SQLite3 REQUIRED)
# Model and ensemble files are gzipped YAML, read through zlib before OpenCV parses them.
find_package(ZLIB REQUIRED)
# The PCA's eigensolver (ensemble/src/symmetric_eigen.h): LAPACK's C interface (liblapacke-dev)
# over OpenBLAS (libopenblas-dev), linked explicitly so it never falls back to the reference BLAS.
find_path(LAPACKE_INCLUDE_DIR lapacke.h REQUIRED)
find_library(LAPACKE_LIBRARY lapacke REQUIRED)
find_library(OPENBLAS_LIBRARY openblas REQUIRED)
add_library(doorsim_lapack INTERFACE)
target_include_directories(doorsim_lapack INTERFACE ${LAPACKE_INCLUDE_DIR})
target_link_libraries(doorsim_lapack INTERFACE ${LAPACKE_LIBRARY} ${OPENBLAS_LIBRARY})
# base64 for the HTML report's inline images (Boost.Serialization's header-only iterators).
find_package(Boost REQUIRED)

# The program version the reports and the results history record: `git describe` of the source
# tree when it is configured (a release tarball without .git falls back to the project version).
find_package(Git QUIET)
set(DOORSIM_VERSION "${PROJECT_VERSION}")
if(GIT_FOUND)
  execute_process(COMMAND ${GIT_EXECUTABLE} describe --always --dirty
                  WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}
                  OUTPUT_VARIABLE _doorsim_git_describe OUTPUT_STRIP_TRAILING_WHITESPACE
                  RESULT_VARIABLE _doorsim_git_result ERROR_QUIET)
  if(_doorsim_git_result EQUAL 0 AND NOT _doorsim_git_describe STREQUAL "")
    set(DOORSIM_VERSION "${_doorsim_git_describe}")
  endif()
endif()
message(STATUS "doorsim version: ${DOORSIM_VERSION}")

include(cmake/DoorsimModule.cmake)

add_subdirectory(core)
add_subdirectory(robot_model)
add_subdirectory(scenes)
add_subdirectory(sim)
add_subdirectory(perception)
add_subdirectory(ensemble)
add_subdirectory(scenarios)
add_subdirectory(reports)
add_subdirectory(tools)

if(DOORSIM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(DOORSIM_FUZZ)
  add_subdirectory(tests/fuzz ${CMAKE_BINARY_DIR}/tests/fuzz)
endif()
