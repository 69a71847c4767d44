#include "doorsim/perception/cloud_io.h"

#include <pcl/ModelCoefficients.h>
#include <pcl/console/print.h>
#include <pcl/filters/extract_indices.h>
#include <pcl/io/pcd_io.h>
#include <pcl/sample_consensus/method_types.h>
#include <pcl/sample_consensus/model_types.h>
#include <pcl/segmentation/sac_segmentation.h>

#include <cmath>
#include <mutex>

#include "doorsim/core/input_error.h"
#include "doorsim/perception/stages.h"

namespace doorsim::perception {

LoadedCloud load_pcd(const std::filesystem::path& file) {
  const std::string name = file.string();
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec)) throw InputError(name, "", "", "no such PCD file");
  // PCL reports problems on stderr itself; we report them once, in our own words.
  static std::mutex console_mutex;
  std::lock_guard<std::mutex> lock(console_mutex);
  const auto old_level = pcl::console::getVerbosityLevel();
  pcl::console::setVerbosityLevel(pcl::console::L_ALWAYS);
  struct Restore {
    pcl::console::VERBOSITY_LEVEL level;
    ~Restore() { pcl::console::setVerbosityLevel(level); }
  } restore{old_level};

  pcl::PCDReader reader;
  pcl::PCLPointCloud2 header;
  Eigen::Vector4f origin;
  Eigen::Quaternionf orientation;
  int version = 0, data_type = 0;
  unsigned int data_idx = 0;
  if (reader.readHeader(name, header, origin, orientation, version, data_type, data_idx) != 0) {
    throw InputError(name, "header", "", "not a readable PCD file (bad or missing header)");
  }
  LoadedCloud out;
  bool x = false, y = false, z = false;
  for (const auto& f : header.fields) {
    out.fields.push_back(f.name);
    x = x || f.name == "x";
    y = y || f.name == "y";
    z = z || f.name == "z";
    out.has_colour = out.has_colour || f.name == "rgb" || f.name == "rgba";
  }
  if (!(x && y && z)) throw InputError(name, "FIELDS", "", "the cloud has no x y z fields");
  out.cloud_C = std::make_shared<CloudC>();
  int status = -1;
  try {
    status = reader.read(name, *out.cloud_C);
  } catch (const std::exception& e) {
    throw InputError(name, "DATA", "", std::string("cannot read the points: ") + e.what());
  }
  if (status != 0) throw InputError(name, "DATA", "", "cannot read the points (truncated or corrupted file)");
  const std::size_t expected = static_cast<std::size_t>(header.width) * header.height;
  if (out.cloud_C->size() != expected) {
    throw InputError(name, "POINTS", std::to_string(out.cloud_C->size()),
                     "point count disagrees with WIDTH x HEIGHT = " + std::to_string(expected));
  }
  out.organized = out.cloud_C->height > 1;
  return out;
}

Eigen::Isometry3d auto_level(const CloudC& cloud_C, const std::string& source) {
  // Work on a thinned copy: the floor is large.
  auto pts = std::make_shared<CloudB>();
  for (std::size_t i = 0; i < cloud_C.size(); i += 4) {
    const auto& p = cloud_C[i];
    if (std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z)) pts->push_back(PointB(p.x, p.y, p.z));
  }
  if (pts->size() < 500) throw InputError(source, "--auto-level", "", "too few points to find the floor");
  pts = voxel_downsample(*pts, 0.02);
  Eigen::Vector3d best_n = Eigen::Vector3d::Zero();
  double best_d = 0.0;
  bool found = false;
  const Eigen::Vector3d up_C(0, -1, 0);  // the camera is roughly upright
  for (int attempt = 0; attempt < 4 && pts->size() > 300; ++attempt) {
    pcl::SACSegmentation<PointB> seg(false);
    seg.setModelType(pcl::SACMODEL_PLANE);
    seg.setMethodType(pcl::SAC_RANSAC);
    seg.setDistanceThreshold(0.02);
    seg.setMaxIterations(500);
    seg.setOptimizeCoefficients(true);
    seg.setInputCloud(pts);
    pcl::PointIndices inliers;
    pcl::ModelCoefficients c;
    seg.segment(inliers, c);
    if (inliers.indices.size() < 300 || c.values.size() != 4) break;
    Eigen::Vector3d n(c.values[0], c.values[1], c.values[2]);
    double d = c.values[3];
    const double norm = n.norm();
    n /= norm;
    d /= norm;
    if (d < 0) {  // normal towards the camera (the origin of C)
      n = -n;
      d = -d;
    }
    // The floor: faces the camera from below.
    if (n.dot(up_C) > std::cos(70.0 * M_PI / 180.0)) {
      best_n = n;
      best_d = d;
      found = true;
      break;
    }
    pcl::ExtractIndices<PointB> extract;
    extract.setInputCloud(pts);
    extract.setIndices(std::make_shared<pcl::PointIndices>(inliers));
    extract.setNegative(true);
    auto rest = std::make_shared<CloudB>();
    extract.filter(*rest);
    pts = rest;
  }
  if (!found) throw InputError(source, "--auto-level", "", "no floor plane facing the camera in the cloud");
  // B in C: z up (the floor normal), x the viewing direction along the floor.
  const Eigen::Vector3d z_B = best_n;
  Eigen::Vector3d x_B = Eigen::Vector3d::UnitZ() - z_B.dot(Eigen::Vector3d::UnitZ()) * z_B;
  if (x_B.norm() < 1e-3) x_B = up_C - z_B.dot(up_C) * z_B;  // looking straight down
  x_B.normalize();
  const Eigen::Vector3d y_B = z_B.cross(x_B);
  Eigen::Matrix3d R_CB;
  R_CB << x_B, y_B, z_B;
  Eigen::Isometry3d X_BC = Eigen::Isometry3d::Identity();
  X_BC.linear() = R_CB.transpose();
  X_BC.translation() = Eigen::Vector3d(0, 0, best_d);  // camera height above the floor
  return X_BC;
}

}  // namespace doorsim::perception
