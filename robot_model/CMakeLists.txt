doorsim_module(robot_model
  SOURCES src/reem_model.cpp src/look_at.cpp src/camera_intrinsics.cpp src/base_pose.cpp
  DEPS doorsim::core Eigen3::Eigen
  PRIVATE_DEPS urdfdom::urdfdom_model)
