#include "doorsim/perception/cloud_io.h"

#include <pcl/ModelCoefficients.h>
#include <pcl/console/print.h>
#include <pcl/filters/extract_indices.h>
#include <pcl/io/pcd_io.h>
#include <pcl/sample_consensus/method_types.h>
#include <pcl/sample_consensus/model_types.h>
#include <pcl/segmentation/sac_segmentation.h>

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <mutex>

#include "doorsim/core/input_error.h"
#include "doorsim/perception/stages.h"

namespace doorsim::perception {
namespace {

// PCL's console verbosity is process-wide: silenced for one call at a time, then restored.
class QuietPclConsole {
 public:
  QuietPclConsole() : lock_(mutex()), level_(pcl::console::getVerbosityLevel()) {
    pcl::console::setVerbosityLevel(pcl::console::L_ALWAYS);
  }
  ~QuietPclConsole() { pcl::console::setVerbosityLevel(level_); }
  QuietPclConsole(const QuietPclConsole&) = delete;
  QuietPclConsole& operator=(const QuietPclConsole&) = delete;

 private:
  static std::mutex& mutex() {
    static std::mutex m;
    return m;
  }
  std::lock_guard<std::mutex> lock_;
  pcl::console::VERBOSITY_LEVEL level_;
};

}  // namespace

LoadedCloud load_pcd(const std::filesystem::path& file) {
  const std::string name = file.string();
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec)) throw InputError(name, "", "", "no such PCD file");
  // PCL reports problems on stderr itself; we report them once, in our own words.
  const QuietPclConsole quiet;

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

namespace {

struct FoundPlane {
  Eigen::Vector3d n = Eigen::Vector3d::Zero();  ///< unit normal in C, towards the camera
  double d = 0.0;                               ///< n·p + d = 0: the camera's distance to the plane
  std::size_t inliers = 0;
  pcl::PointIndices indices;
};

// One RANSAC plane; with `axis` only planes whose normal is within `eps_rad` of it.
std::optional<FoundPlane> ransac_plane(const std::shared_ptr<CloudB>& pts, const Eigen::Vector3d* axis, double eps_rad) {
  if (pts->size() < 3) return std::nullopt;
  pcl::SACSegmentation<PointB> seg(false);
  seg.setModelType(axis ? pcl::SACMODEL_PERPENDICULAR_PLANE : pcl::SACMODEL_PLANE);
  if (axis) {
    seg.setAxis(axis->cast<float>());
    seg.setEpsAngle(eps_rad);
  }
  seg.setMethodType(pcl::SAC_RANSAC);
  seg.setDistanceThreshold(0.02);
  seg.setMaxIterations(1000);
  seg.setOptimizeCoefficients(true);
  seg.setInputCloud(pts);
  FoundPlane f;
  pcl::ModelCoefficients c;
  seg.segment(f.indices, c);
  if (f.indices.indices.size() < 3 || c.values.size() != 4) return std::nullopt;
  f.n = Eigen::Vector3d(c.values[0], c.values[1], c.values[2]);
  const double norm = f.n.norm();
  if (!(norm > 0)) return std::nullopt;
  f.n /= norm;
  f.d = c.values[3] / norm;
  if (f.d < 0) {  // normal towards the camera (the origin of C)
    f.n = -f.n;
    f.d = -f.d;
  }
  f.inliers = f.indices.indices.size();
  return f;
}

std::shared_ptr<CloudB> without(const std::shared_ptr<CloudB>& pts, const pcl::PointIndices& inliers) {
  pcl::ExtractIndices<PointB> extract;
  extract.setInputCloud(pts);
  extract.setIndices(std::make_shared<pcl::PointIndices>(inliers));
  extract.setNegative(true);
  auto rest = std::make_shared<CloudB>();
  extract.filter(*rest);
  return rest;
}

}  // namespace

Eigen::Isometry3d auto_level(const CloudC& cloud_C, const std::string& source) {
  // RANSAC that finds no plane of the asked orientation says so on stderr; we say it once, ourselves.
  const QuietPclConsole quiet;
  // A pixel-uniform sample (no voxel grid), so an inlier share is a share of the image's valid
  // pixels: a floor in 3% of them is 3% of the sample, however far and slanted it is.
  std::size_t valid = 0;
  for (const auto& p : cloud_C) valid += std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z);
  const std::size_t step = std::max<std::size_t>(1, valid / 20000);
  auto pts = std::make_shared<CloudB>();
  std::size_t k = 0;
  for (const auto& p : cloud_C) {
    if (!(std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z))) continue;
    if (k++ % step == 0) pts->push_back(PointB(p.x, p.y, p.z));
  }
  if (pts->size() < 200) {
    throw InputError(source, "--auto-level", std::to_string(valid) + " valid points", "too few points to find the floor");
  }
  const std::size_t total = pts->size();
  const std::size_t min_inliers = std::max<std::size_t>(30, static_cast<std::size_t>(std::ceil(0.03 * total)));
  // The floor faces the camera from below: its normal within 50 deg of C's -y (the camera looks
  // down or up by up to 45 deg). Up to three such planes (a table top, a step, the floor).
  const Eigen::Vector3d up_C(0, -1, 0);
  constexpr double kEps = 50.0 * M_PI / 180.0;
  // A robot's camera stands well above the floor it is on: a floor-facing plane nearer than this
  // below the camera is a shelf, a table or a cabinet top seen from just above (a hand-held
  // RealSense frame of a cabinet found one 4 mm below the camera), and levelling on it would put
  // the height band anywhere.
  // Nor is it higher than a building's storey: a "floor" farther than this is a wall faced from
  // below (looking up by 40-45 deg, a wall's normal is as near C's -y as the floor's).
  constexpr double kMinCameraHeightM = 0.25, kMaxCameraHeightM = 3.0;
  std::vector<FoundPlane> candidates;
  std::optional<FoundPlane> too_near;
  auto rest = pts;
  for (int attempt = 0; attempt < 3 && rest->size() >= 30; ++attempt) {
    auto f = ransac_plane(rest, &up_C, kEps);
    if (!f) break;
    // A plane found after another was taken out lost the points they share (the floor's strip
    // along a wall's foot): count its support on the whole sample, as the 3% means.
    std::size_t support = 0;
    for (const auto& q : *pts) support += std::abs(f->n.dot(q.getVector3fMap().cast<double>()) + f->d) <= 0.02;
    f->inliers = std::max(f->inliers, support);
    if (f->inliers < min_inliers) break;
    // The sample consensus model allows eps both ways; keep planes facing the camera from below.
    if (f->n.dot(up_C) >= std::cos(kEps) && f->d <= kMaxCameraHeightM) {
      if (f->d >= kMinCameraHeightM) {
        candidates.push_back(*f);
      } else if (!too_near) {
        too_near = *f;
      }
    }
    rest = without(rest, f->indices);
  }
  if (candidates.empty() && too_near) {
    throw InputError(source, "--auto-level", "",
                     fmt::format("no floor: the only plane facing the camera from below is {:.3f} m under it ({} of {} "
                                 "sampled points, {:.1f}%): a shelf or table top, not a floor (a robot's camera is at "
                                 "least {:.2f} m up); give --camera-pose or --joints",
                                 too_near->d, too_near->inliers, total, 100.0 * too_near->inliers / total,
                                 kMinCameraHeightM));
  }
  if (candidates.empty()) {
    // Say what was seen: the largest plane of any orientation.
    const auto big = ransac_plane(pts, nullptr, 0.0);
    if (!big) {
      throw InputError(source, "--auto-level", "", fmt::format("no floor: no plane at all among {} points", total));
    }
    const auto r3 = [](double x) { return std::round(x * 1000.0) / 1000.0 + 0.0; };  // no "-0.000"
    const double tilt = std::acos(std::clamp(big->n.dot(up_C), -1.0, 1.0)) * 180.0 / M_PI;
    throw InputError(source, "--auto-level", "",
                     fmt::format("no floor (a plane facing the camera from below, its normal within 50 deg of C's -y, "
                                 "in at least 3% of the valid points); largest plane found: normal ({:.3f}, {:.3f}, "
                                 "{:.3f}) in C ({:.0f} deg from -y), {:.2f} m from the camera, {} of {} sampled points "
                                 "({:.1f}%)",
                                 r3(big->n.x()), r3(big->n.y()), r3(big->n.z()), tilt, big->d, big->inliers, total,
                                 100.0 * big->inliers / total));
  }
  // The largest; but a parallel plane farther away (the floor below a table top) is the floor.
  FoundPlane best = candidates.front();
  for (const auto& c : candidates) {
    if (c.n.dot(best.n) > std::cos(10.0 * M_PI / 180.0) && c.d > best.d + 0.1) best = c;
  }
  const Eigen::Vector3d best_n = best.n;
  const double best_d = best.d;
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
