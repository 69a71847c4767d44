#include "doorsim/perception/cloud_io.h"

#include <pcl/ModelCoefficients.h>
#include <pcl/PCLPointField.h>
#include <pcl/conversions.h>
#include <pcl/console/print.h>
#include <pcl/filters/extract_indices.h>
#include <pcl/io/pcd_io.h>
#include <pcl/sample_consensus/method_types.h>
#include <pcl/sample_consensus/model_types.h>
#include <pcl/segmentation/sac_segmentation.h>

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <optional>
#include <mutex>
#include <sstream>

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

// PCL's PCDReader::readHeader allocates POINTS x (the SIZE x COUNT sum) bytes as soon as it reads
// the POINTS line, before anything is checked: a 200-byte file claiming 10^10 points throws
// std::bad_alloc, or takes all the memory the machine has. So the header's claim is checked
// first, against what the file can hold: every point takes at least a byte per field in any
// encoding, and PCL's LZF compression (binary_compressed) shrinks data by less than 256 times.
// This reads only those header lines (PCL's syntax: KEYWORD value..., as PCL's readHeader does);
// PCL still parses the file itself.
void check_claimed_size(const std::string& name, std::uintmax_t file_bytes) {
  std::ifstream in(name, std::ios::binary);
  std::string line;
  std::uint64_t step = 0, points = 0, width = 0, height = 0;
  bool have_points = false;
  std::vector<std::uint64_t> sizes;
  int fields_seen = 0;
  const auto fail = [&](const std::string& key, const std::string& value, const std::string& problem) {
    throw InputError(name, key, value, problem);
  };
  constexpr std::uint64_t kMaxPoints = std::uint64_t{1} << 36, kMaxStep = std::uint64_t{1} << 24;  // no overflow below
  const auto check = [&](std::uint64_t n, std::uint64_t point_bytes) {
    if (point_bytes > kMaxStep) fail("SIZE", std::to_string(point_bytes) + " bytes per point", "more than 16 MB per point");
    if (n > kMaxPoints || n * std::max<std::uint64_t>(point_bytes, 1) > 256 * static_cast<std::uint64_t>(file_bytes) + 4096) {
      fail("POINTS", std::to_string(n),
           "more points than the file's " + std::to_string(file_bytes) + " bytes can hold (truncated or corrupted header)");
    }
  };
  while (std::getline(in, line)) {
    std::istringstream words(line);
    std::string word;
    words >> word;
    // As PCL matches them: by prefix, in this order; a line it does not know ends its header (not
    // DATA: PCL reads on past it, until the first line that is not a keyword's).
    const auto is = [&](const char* k) { return word.rfind(k, 0) == 0; };
    if (is("FIELDS") || is("COLUMNS")) {  // PCL: 4 bytes a field until SIZE says otherwise
      // A second FIELDS line (PCL reads on past DATA, so one can follow the points) resizes PCL's
      // fields under the sizes and counts it already has, and its reader then corrupts the heap
      // (found by fuzzing). No PCD writer repeats it.
      if (fields_seen++) fail(word, line.substr(word.size()), "the header defines its fields a second time");
      std::string f;
      step = 0;
      while (words >> f) step += 4;
      continue;
    }
    if (word.empty() || is("#") || is("VERSION") || is("TYPE") || is("VIEWPOINT") || is("DATA")) continue;
    std::string key;
    for (const char* k : {"SIZE", "COUNT", "WIDTH", "HEIGHT", "POINTS"})
      if (key.empty() && is(k)) key = k;
    if (key.empty()) break;  // the end of what PCL reads as the header
    std::vector<std::uint64_t> values;
    std::string w;
    while (words >> w) {
      if (w.empty() || w.size() > 15 || w.find_first_not_of("0123456789") != std::string::npos) {
        fail(key, w, "expected whole numbers >= 0 (of at most 15 digits)");
      }
      values.push_back(std::stoull(w));
    }
    if (values.empty()) fail(key, "", "no value");
    if (key == "SIZE") {
      for (std::uint64_t s : values)
        if (s != 1 && s != 2 && s != 4 && s != 8) fail(key, std::to_string(s), "a field's size is 1, 2, 4 or 8 bytes");
      sizes = values;
      step = 0;
      for (std::uint64_t s : sizes) step += s;
    } else if (key == "COUNT") {
      if (values.size() != sizes.size()) fail(key, line.substr(6), "not one count per SIZE");
      step = 0;
      for (std::size_t i = 0; i < values.size(); ++i) {
        if (values[i] > 1000000) fail(key, std::to_string(values[i]), "more than 1,000,000 values in a field");
        // PCL "removes" a field of COUNT 0 and leaves its header inconsistent (a heap corruption).
        if (values[i] == 0) fail(key, "0", "a field with no values (COUNT must be at least 1)");
        step += values[i] * sizes[i];
      }
    } else {
      (key == "POINTS" ? points : key == "WIDTH" ? width : height) = values.front();
      have_points = have_points || key == "POINTS";
      // PCL allocates at every POINTS line, with the point size of that moment.
      if (key == "POINTS") check(points, step);
    }
  }
  if (!have_points) {
    if (width > kMaxPoints || height > kMaxPoints) fail("WIDTH", std::to_string(width) + " x " + std::to_string(height), "too large");
    points = width * std::max<std::uint64_t>(height, 1);
  }
  check(points, step);
}

// PCL's body readers write each value at point * point_step + offset + k * (its type's size),
// into the data its readHeader sized at the POINTS line, and trust that the header's lines agree:
// SIZE 1 with no TYPE line leaves 4-byte floats one byte apart, a SIZE line after POINTS makes the
// points larger than the data, TYPE F with SIZE 2 is no type at all. Any of these has PCL write
// past its buffer before it returns (heap corruption in code no sanitizer sees; found by
// fuzzing). So the layout PCL parsed is checked before it reads a point: every field's values of
// a type PCL knows, the fields tiling the point with no gap or overlap, the data exactly the
// points. With that, every write of PCL's ASCII, binary and compressed readers stays inside.
void check_layout(const std::string& name, const pcl::PCLPointCloud2& header) {
  std::uint64_t offset = 0;
  for (const auto& f : header.fields) {
    const std::uint64_t type_bytes = pcl::getFieldSize(f.datatype);
    if (type_bytes == 0) {
      throw InputError(name, "TYPE", f.name, "no type PCL can read (TYPE F with SIZE 4 or 8, I or U with 1, 2, 4 or 8)");
    }
    if (f.offset != offset) {
      throw InputError(name, "SIZE", f.name, "the field's SIZE disagrees with its TYPE (or SIZE or COUNT come after POINTS)");
    }
    offset += type_bytes * f.count;
  }
  if (offset != header.point_step) {
    throw InputError(name, "SIZE", std::to_string(header.point_step) + " bytes per point",
                     "disagrees with the fields' TYPE and COUNT (" + std::to_string(offset) + " bytes)");
  }
  const std::uint64_t points = static_cast<std::uint64_t>(header.width) * header.height;
  if (points >= (std::uint64_t{1} << 31) || points * header.point_step != header.data.size()) {
    throw InputError(name, "POINTS", std::to_string(points),
                     "WIDTH x HEIGHT disagrees with the points the header sized (POINTS before SIZE or COUNT)");
  }
}

}  // namespace

LoadedCloud load_pcd(const std::filesystem::path& file) {
  const std::string name = file.string();
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec)) throw InputError(name, "", "", "no such PCD file");
  // PCL reports problems on stderr itself; we report them once, in our own words.
  const QuietPclConsole quiet;
  const std::uintmax_t bytes = std::filesystem::file_size(file, ec);
  if (ec) throw InputError(name, "", "", "cannot read the PCD file's size");
  check_claimed_size(name, bytes);

  pcl::PCDReader reader;
  pcl::PCLPointCloud2 header;
  Eigen::Vector4f origin;
  Eigen::Quaternionf orientation;
  int version = 0, data_type = 0;
  unsigned int data_idx = 0;
  int header_status = -1;
  try {  // PCL lets std::out_of_range out of a bare "DATA" line
    header_status = reader.readHeader(name, header, origin, orientation, version, data_type, data_idx);
  } catch (const std::exception& e) {
    throw InputError(name, "header", "", std::string("not a readable PCD file (") + e.what() + ")");
  }
  if (header_status != 0) throw InputError(name, "header", "", "not a readable PCD file (bad or missing header)");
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
  // PCL's conversion of a cloud of no points indexes its empty vector (undefined behaviour).
  if (static_cast<std::uint64_t>(header.width) * header.height == 0) throw InputError(name, "POINTS", "0", "the cloud has no points");
  check_layout(name, header);
  if (data_type == 2) {
    // binary_compressed: PCL allocates the uncompressed size the data's first 8 bytes state
    // (compressed, uncompressed: two uint32) whatever the header said, up to 4 GB. They must
    // agree with the header and the file.
    std::ifstream in(name, std::ios::binary);
    in.seekg(data_idx);
    std::uint32_t sizes[2] = {0, 0};
    in.read(reinterpret_cast<char*>(sizes), sizeof sizes);
    if (!in || sizes[1] != header.data.size() || data_idx + 8ull + sizes[0] > bytes) {
      throw InputError(name, "DATA", "binary_compressed", "compressed sizes disagree with the header or the file (truncated or corrupted)");
    }
  }
  out.cloud_C = std::make_shared<CloudC>();
  int status = -1;
  pcl::PCLPointCloud2 blob;
  try {
    status = reader.read(name, blob);
  } catch (const std::exception& e) {
    throw InputError(name, "DATA", "", std::string("cannot read the points: ") + e.what());
  }
  if (status != 0) throw InputError(name, "DATA", "", "cannot read the points (truncated or corrupted file)");
  // The layout was checked before the read (check_layout: PCL read the same header again). What it
  // does not cover is the row step, which PCL set at the WIDTH line with the point size of that
  // moment, and which its conversion walks the rows by.
  if (static_cast<std::uint64_t>(blob.row_step) * blob.height > blob.data.size()) {
    throw InputError(name, "DATA", std::to_string(blob.data.size()) + " bytes", "fewer bytes than the header's points need");
  }
  try {
    pcl::fromPCLPointCloud2(blob, *out.cloud_C);
  } catch (const std::exception& e) {
    throw InputError(name, "DATA", "", std::string("cannot convert the points: ") + e.what());
  }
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
