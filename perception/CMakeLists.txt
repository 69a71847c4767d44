doorsim_module(perception
  SOURCES src/detector_params.cpp src/height_band.cpp src/door_plane.cpp src/solid_handles.cpp src/solid_overlap.cpp src/reflective_patches.cpp src/no_returns.cpp
          src/image_view.cpp src/specular_handles.cpp src/handle_side.cpp src/candidate_images.cpp
          src/handle_detector.cpp src/cloud_io.cpp src/depth_image_io.cpp src/detection_io.cpp src/handle_geometry.cpp
          src/operating_envelope.cpp src/frame_folder.cpp src/door_opening.cpp src/top_layer.cpp
  DEPS doorsim::robot_model doorsim::core opencv_core Eigen3::Eigen nlohmann_json::nlohmann_json ${PCL_LIBRARIES}
  PRIVATE_DEPS opencv_imgproc opencv_imgcodecs nlohmann_json::nlohmann_json fmt::fmt yaml-cpp)
target_include_directories(doorsim_perception SYSTEM PUBLIC ${PCL_INCLUDE_DIRS})
target_compile_definitions(doorsim_perception PUBLIC ${PCL_DEFINITIONS})
# PCL's headers dominate the compile time on two cores: precompile the ones the stages use.
target_precompile_headers(doorsim_perception PRIVATE
  <pcl/point_cloud.h> <pcl/point_types.h> <pcl/filters/voxel_grid.h>
  <pcl/segmentation/sac_segmentation.h> <pcl/segmentation/extract_clusters.h>
  <pcl/segmentation/extract_polygonal_prism_data.h> <pcl/surface/convex_hull.h>
  <pcl/search/kdtree.h> <opencv2/imgproc.hpp>)
