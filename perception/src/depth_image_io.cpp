#include "doorsim/perception/depth_image_io.h"

#include <fmt/format.h>

#include <array>
#include <cmath>
#include <fstream>
#include <iterator>
#include <limits>
#include <opencv2/imgcodecs.hpp>
#include <sstream>
#include <vector>

#include "doorsim/core/input_error.h"
#include "doorsim/core/yaml_node.h"

namespace doorsim::perception {
namespace {

namespace fs = std::filesystem;

std::string num(double v) { return fmt::format("{:g}", v); }

std::uint32_t be32(const unsigned char* p) {
  return (std::uint32_t(p[0]) << 24) | (std::uint32_t(p[1]) << 16) | (std::uint32_t(p[2]) << 8) | std::uint32_t(p[3]);
}

std::vector<unsigned char> read_bytes(const fs::path& file, const std::string& what) {
  std::error_code ec;
  if (!fs::is_regular_file(file, ec)) throw InputError(file.string(), "", "", "no such " + what + " file");
  std::ifstream in(file, std::ios::binary);
  std::vector<unsigned char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (!in.good() && !in.eof()) throw InputError(file.string(), "", "", "cannot read the " + what + " file");
  return bytes;
}

struct PngHeader {
  std::uint32_t width = 0, height = 0;
  int bit_depth = 0, colour_type = 0;
};

// Checks the PNG framing ourselves (signature, IHDR, the IEND chunk at the end) so a truncated
// or foreign file is reported in one line of ours and libpng never gets to print its own.
PngHeader check_png(const std::vector<unsigned char>& b, const std::string& name) {
  static const std::array<unsigned char, 8> sig = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  if (b.size() < 8 + 25 || !std::equal(sig.begin(), sig.end(), b.begin())) {
    throw InputError(name, "", "", "not a PNG file");
  }
  if (std::string(b.begin() + 12, b.begin() + 16) != "IHDR") throw InputError(name, "IHDR", "", "PNG without a header chunk");
  PngHeader h{be32(&b[16]), be32(&b[20]), b[24], b[25]};
  if (b.size() < 12 + 33 || std::string(b.end() - 8, b.end() - 4) != "IEND") {
    throw InputError(name, "IEND", "", "truncated PNG (no end chunk)");
  }
  return h;
}

const char* colour_name(int t) {
  switch (t) {
    case 0: return "grey";
    case 2: return "RGB";
    case 3: return "palette";
    case 4: return "grey+alpha";
    case 6: return "RGBA";
    default: return "unknown";
  }
}

cv::Mat decode(const std::vector<unsigned char>& b, const std::string& name, int flags) {
  cv::Mat m;
  try {
    m = cv::imdecode(b, flags);
  } catch (const cv::Exception& e) {
    throw InputError(name, "", "", std::string("cannot decode the PNG: ") + e.what());
  }
  if (m.empty()) throw InputError(name, "", "", "cannot decode the PNG (corrupted data)");
  return m;
}

void check_intrinsics(const robot_model::CameraIntrinsics& k, const std::string& src) {
  if (!(std::isfinite(k.fx) && k.fx > 0)) throw InputError(src, "fx", num(k.fx), "focal length must be positive");
  if (!(std::isfinite(k.fy) && k.fy > 0)) throw InputError(src, "fy", num(k.fy), "focal length must be positive");
  if (k.width > 0 && !(k.cx >= -0.5 && k.cx <= k.width - 0.5)) {
    throw InputError(src, "cx", num(k.cx), fmt::format("principal point outside the image (width {})", k.width));
  }
  if (k.height > 0 && !(k.cy >= -0.5 && k.cy <= k.height - 0.5)) {
    throw InputError(src, "cy", num(k.cy), fmt::format("principal point outside the image (height {})", k.height));
  }
}

}  // namespace

robot_model::CameraIntrinsics parse_intrinsics(const std::string& text) {
  robot_model::CameraIntrinsics k;
  k.width = k.height = 0;
  std::error_code ec;
  if (!fs::is_regular_file(text, ec)) {
    std::istringstream in(text);
    std::vector<double> v;
    std::string tok;
    while (in >> tok) {
      char* end = nullptr;
      const double d = std::strtod(tok.c_str(), &end);
      if (end == tok.c_str() || *end != '\0') {
        throw InputError("command line", "--intrinsics", "'" + text + "'",
                         "not a file and not four numbers \"fx fy cx cy\" ('" + tok + "')");
      }
      v.push_back(d);
    }
    if (v.size() != 4) {
      throw InputError("command line", "--intrinsics", "'" + text + "'", "not a file and not four numbers \"fx fy cx cy\"");
    }
    k.fx = v[0], k.fy = v[1], k.cx = v[2], k.cy = v[3];
    check_intrinsics(k, "--intrinsics");
    return k;
  }
  const YamlNode root = YamlNode::load_file(text);
  if (!root.is_map()) root.fail("camera intrinsics must be a YAML map (ROS camera_info)");
  std::vector<double> K;
  if (root.has("camera_matrix")) {
    const YamlNode cm = root["camera_matrix"];
    if (!cm.is_map()) cm.fail("need {rows: 3, cols: 3, data: [9 numbers]}");
    if (cm.integer_or("rows", 3, 0, 100) != 3 || cm.integer_or("cols", 3, 0, 100) != 3) {
      cm.fail("camera_matrix must be 3x3");
    }
    if (!cm.has("data")) cm.fail("no data key (9 numbers)");
    K = cm.numbers_or("data", std::vector<double>(9, 0.0), -1e9, 1e9);
  } else if (root.has("K")) {
    K = root.numbers_or("K", std::vector<double>(9, 0.0), -1e9, 1e9);
  } else {
    root.fail("no camera_matrix (ROS camera_info) or K (sensor_msgs/CameraInfo) key");
  }
  k.fx = K[0], k.cx = K[2], k.fy = K[4], k.cy = K[5];
  const char* wk = root.has("image_width") ? "image_width" : "width";
  const char* hk = root.has("image_height") ? "image_height" : "height";
  if (!root.has(wk)) root.fail_key("image_width", "missing (or width)");
  if (!root.has(hk)) root.fail_key("image_height", "missing (or height)");
  k.width = root.integer_or(wk, 0, 1, 100000);
  k.height = root.integer_or(hk, 0, 1, 100000);
  check_intrinsics(k, text);
  return k;
}

LoadedCloud load_depth_image(const fs::path& depth_png, robot_model::CameraIntrinsics k, double depth_scale,
                             const std::optional<fs::path>& rgb, const std::string& intrinsics_source,
                             robot_model::CameraIntrinsics* used) {
  const std::string name = depth_png.string();
  if (!(std::isfinite(depth_scale) && depth_scale > 0 && depth_scale <= 1)) {
    throw InputError("command line", "--depth-scale", num(depth_scale), "need 0 < metres per unit <= 1");
  }
  const auto bytes = read_bytes(depth_png, "depth PNG");
  const PngHeader h = check_png(bytes, name);
  if (h.bit_depth != 16 || h.colour_type != 0) {
    throw InputError(name, "bit depth/colour", fmt::format("{}-bit {}", h.bit_depth, colour_name(h.colour_type)),
                     "a depth image must be a 16-bit single-channel (grey) PNG");
  }
  if (h.width == 0 || h.height == 0) throw InputError(name, "size", "0", "empty image");
  const cv::Mat depth = decode(bytes, name, cv::IMREAD_UNCHANGED);
  if (depth.type() != CV_16UC1) throw InputError(name, "", "", "not a 16-bit single-channel depth image");
  if (k.width == 0 && k.height == 0) {
    k.width = depth.cols;
    k.height = depth.rows;
  } else if (k.width != depth.cols) {
    throw InputError(intrinsics_source, "image_width", std::to_string(k.width),
                     fmt::format("does not match {} ({}x{})", name, depth.cols, depth.rows));
  } else if (k.height != depth.rows) {
    throw InputError(intrinsics_source, "image_height", std::to_string(k.height),
                     fmt::format("does not match {} ({}x{})", name, depth.cols, depth.rows));
  }
  check_intrinsics(k, intrinsics_source);

  cv::Mat colour;
  if (rgb) {
    const auto cb = read_bytes(*rgb, "RGB image");
    try {
      colour = cv::imdecode(cb, cv::IMREAD_COLOR);  // 8-bit BGR, whatever the file's format
    } catch (const cv::Exception&) {
    }
    if (colour.empty()) throw InputError(rgb->string(), "", "", "cannot read the RGB image");
    if (colour.cols != depth.cols || colour.rows != depth.rows) {
      throw InputError(rgb->string(), "size", fmt::format("{}x{}", colour.cols, colour.rows),
                       fmt::format("does not match the depth image {} ({}x{})", name, depth.cols, depth.rows));
    }
  }

  LoadedCloud out;
  out.cloud_C = std::make_shared<CloudC>(static_cast<std::uint32_t>(depth.cols), static_cast<std::uint32_t>(depth.rows));
  auto& cloud = *out.cloud_C;
  cloud.is_dense = false;
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const double ifx = 1.0 / k.fx, ify = 1.0 / k.fy;
  for (int v = 0; v < depth.rows; ++v) {
    const auto* row = depth.ptr<std::uint16_t>(v);
    const cv::Vec3b* crow = colour.empty() ? nullptr : colour.ptr<cv::Vec3b>(v);
    const double yr = (v - k.cy) * ify;
    for (int u = 0; u < depth.cols; ++u) {
      auto& p = cloud.at(u, v);
      if (crow) {
        p.b = crow[u][0], p.g = crow[u][1], p.r = crow[u][2];
        p.a = 255;
      } else {
        p.rgba = 0;
      }
      if (row[u] == 0) {
        p.x = p.y = p.z = nan;
        continue;
      }
      const double z = row[u] * depth_scale;
      p.x = static_cast<float>((u - k.cx) * ifx * z);
      p.y = static_cast<float>(yr * z);
      p.z = static_cast<float>(z);
    }
  }
  out.organized = true;
  out.has_colour = !colour.empty();
  out.fields = {"x", "y", "z"};
  if (out.has_colour) out.fields.push_back("rgba");
  if (used) *used = k;
  return out;
}

}  // namespace doorsim::perception
