#pragma once
// Synthetic organized clouds for the detector's unit tests, made without the simulator: a camera
// at 1 m height looking horizontally (+x of B) at a vertical plane, with boxes standing on it and
// holes without returns.
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <Eigen/Geometry>
#include <cmath>
#include <limits>
#include <vector>

#include "doorsim/robot_model/camera_intrinsics.h"

namespace doorsim::perception::testing {

struct Box {  // axis-aligned in B
  Eigen::Vector3d lo, hi;
};

struct SyntheticScene {
  robot_model::CameraIntrinsics k = robot_model::CameraIntrinsics::xtion();
  Eigen::Isometry3d X_BC = Eigen::Isometry3d::Identity();
  double plane_x = 1.0;         ///< door plane x = plane_x in B (normal -x, towards the camera)
  std::vector<Box> boxes;       ///< solid things in front of the plane
  std::vector<Box> holes;       ///< regions of the plane (and anything in front) without returns
  double edge_y = -10.0;        ///< the door ends at y < edge_y … (door on y >= edge_y)
  double wall_step = 0.02;      ///< … beyond which a wall stands this much nearer

  SyntheticScene() {
    X_BC.linear().col(0) = Eigen::Vector3d(0, -1, 0);  // x right
    X_BC.linear().col(1) = Eigen::Vector3d(0, 0, -1);  // y down
    X_BC.linear().col(2) = Eigen::Vector3d(1, 0, 0);   // z forward
    X_BC.translation() = Eigen::Vector3d(0, 0, 1.0);
  }

  pcl::PointCloud<pcl::PointXYZRGBA> cloud() const {
    pcl::PointCloud<pcl::PointXYZRGBA> c(k.width, k.height);
    c.is_dense = false;
    const float nan = std::numeric_limits<float>::quiet_NaN();
    const Eigen::Vector3d o = X_BC.translation();
    for (int v = 0; v < k.height; ++v) {
      for (int u = 0; u < k.width; ++u) {
        const Eigen::Vector3d dir = X_BC.linear() * k.ray(u, v);
        // Nearest hit among the plane (or wall) and the boxes' front faces (x = lo.x).
        const double t_plane = (plane_x - o.x()) / dir.x();
        Eigen::Vector3d hit = o + t_plane * dir;
        if (hit.y() < edge_y) hit = o + ((plane_x - wall_step - o.x()) / dir.x()) * dir;
        for (const Box& b : boxes) {
          const double t = (b.lo.x() - o.x()) / dir.x();
          const Eigen::Vector3d p = o + t * dir;
          if (t > 0 && p.y() >= b.lo.y() && p.y() <= b.hi.y() && p.z() >= b.lo.z() && p.z() <= b.hi.z() &&
              p.x() < hit.x()) {
            hit = p;
          }
        }
        bool missing = false;
        for (const Box& h : holes) {
          missing = missing || (hit.y() >= h.lo.y() && hit.y() <= h.hi.y() && hit.z() >= h.lo.z() && hit.z() <= h.hi.z());
        }
        auto& pt = c.at(u, v);
        if (missing) {
          pt.x = pt.y = pt.z = nan;
        } else {
          const Eigen::Vector3d p_C = X_BC.inverse() * hit;
          pt.x = static_cast<float>(p_C.x());
          pt.y = static_cast<float>(p_C.y());
          pt.z = static_cast<float>(p_C.z());
        }
        pt.r = pt.g = pt.b = 128;
        pt.a = 255;
      }
    }
    return c;
  }
};

}  // namespace doorsim::perception::testing
