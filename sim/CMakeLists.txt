doorsim_module(sim
  SOURCES src/scene_model.cpp src/renderer.cpp src/frame_source.cpp src/frame_io.cpp
          src/sensor_profile.cpp src/sensor_model.cpp src/axial_noise.cpp src/thin_parts.cpp src/correlated_field.cpp src/incidence.cpp src/sensor_check.cpp
          src/plane_patch.cpp src/sensor_compare.cpp
  DEPS doorsim::robot_model doorsim::scenes opencv_core Eigen3::Eigen
  PRIVATE_DEPS mujoco::mujoco PkgConfig::OSMESA fmt::fmt ${PCL_LIBRARIES} opencv_imgcodecs opencv_imgproc nlohmann_json::nlohmann_json)
target_include_directories(doorsim_sim SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
target_compile_definitions(doorsim_sim PRIVATE ${PCL_DEFINITIONS})
# The axial-noise row loops vectorize only if sqrt need not set errno and a division may be
# computed where its result is then discarded (nothing here reads errno or FP exception flags).
set_source_files_properties(src/axial_noise.cpp PROPERTIES COMPILE_OPTIONS "-fno-math-errno;-fno-trapping-math")
