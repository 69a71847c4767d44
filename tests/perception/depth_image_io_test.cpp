// Depth images in: a synthetic depth PNG of a plane read back at the right 3D positions, the
// intrinsics formats (four numbers, ROS camera_info, sensor_msgs/CameraInfo dump), and bad input.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include "doorsim/core/input_error.h"
#include "doorsim/perception/depth_image_io.h"

namespace doorsim::perception {
namespace {

namespace fs = std::filesystem;

fs::path tmp(const std::string& name) { return fs::temp_directory_path() / ("doorsim_depthio_" + name); }

template <typename F>
std::string error_of(F f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

robot_model::CameraIntrinsics k4(double fx, double fy, double cx, double cy) {
  robot_model::CameraIntrinsics k;
  k.width = k.height = 0;
  k.fx = fx, k.fy = fy, k.cx = cx, k.cy = cy;
  return k;
}

// A plane z = 1.2 + 0.5 x (m) seen by a 640x480 camera, written in mm, with a hole of no returns.
struct PlaneImage {
  robot_model::CameraIntrinsics k = k4(570.0, 575.0, 315.0, 242.0);
  double z_at(int u, int) const {
    // z = 1.2 + 0.5 x, x = (u - cx)/fx z  =>  z = 1.2 / (1 - 0.5 (u - cx)/fx)
    return 1.2 / (1.0 - 0.5 * (u - k.cx) / k.fx);
  }
  bool hole(int u, int v) const { return u >= 100 && u < 140 && v >= 50 && v < 80; }
  cv::Mat image() const {
    cv::Mat d(480, 640, CV_16UC1);
    for (int v = 0; v < 480; ++v)
      for (int u = 0; u < 640; ++u) d.at<std::uint16_t>(v, u) = hole(u, v) ? 0 : std::lround(z_at(u, v) * 1000.0);
    return d;
  }
};

TEST(DepthImage, PlaneRoundTripWithinQuantizationAndHolesAreNaN) {
  const PlaneImage s;
  ASSERT_TRUE(cv::imwrite(tmp("plane.png").string(), s.image()));
  robot_model::CameraIntrinsics used;
  const LoadedCloud c = load_depth_image(tmp("plane.png"), s.k, 0.001, std::nullopt, "test", &used);
  ASSERT_EQ(c.cloud_C->width, 640u);
  ASSERT_EQ(c.cloud_C->height, 480u);
  EXPECT_TRUE(c.organized);
  EXPECT_FALSE(c.cloud_C->is_dense);
  EXPECT_EQ(used.width, 640);
  EXPECT_EQ(used.height, 480);
  int nan = 0;
  for (int v = 0; v < 480; v += 7) {
    for (int u = 0; u < 640; u += 5) {
      const auto& p = c.cloud_C->at(u, v);
      if (s.hole(u, v)) {
        EXPECT_TRUE(std::isnan(p.x) && std::isnan(p.y) && std::isnan(p.z));
        ++nan;
        continue;
      }
      const double z = s.z_at(u, v);
      const Eigen::Vector3d expected((u - s.k.cx) / s.k.fx * z, (v - s.k.cy) / s.k.fy * z, z);
      // Within the 1 mm quantization of depth (and its effect on x, y along the ray).
      EXPECT_NEAR(p.z, expected.z(), 0.0006);
      EXPECT_NEAR(p.x, expected.x(), 0.0006);
      EXPECT_NEAR(p.y, expected.y(), 0.0006);
      // On the plane.
      EXPECT_NEAR(p.z - (1.2 + 0.5 * p.x), 0.0, 0.001);
    }
  }
  EXPECT_GT(nan, 0);
  // The depth scale: the same image read as 0.5 mm units is half as far.
  const LoadedCloud half = load_depth_image(tmp("plane.png"), s.k, 0.0005);
  EXPECT_NEAR(half.cloud_C->at(320, 240).z, 0.5 * c.cloud_C->at(320, 240).z, 1e-6);
  fs::remove(tmp("plane.png"));
}

TEST(DepthImage, IntrinsicsFromNumbersCameraInfoAndKDump) {
  const auto a = parse_intrinsics("525 526.5 319.5 239.5");
  EXPECT_DOUBLE_EQ(a.fx, 525);
  EXPECT_DOUBLE_EQ(a.fy, 526.5);
  EXPECT_EQ(a.width, 0);
  std::ofstream(tmp("ci.yaml")) << "image_width: 640\nimage_height: 480\ncamera_name: xtion\n"
                                   "camera_matrix:\n  rows: 3\n  cols: 3\n  data: [570.3, 0, 319.5, 0, 570.3, 239.5, 0, 0, 1]\n"
                                   "distortion_model: plumb_bob\ndistortion_coefficients: {rows: 1, cols: 5, data: [0, 0, 0, 0, 0]}\n";
  const auto b = parse_intrinsics(tmp("ci.yaml").string());
  EXPECT_EQ(b.width, 640);
  EXPECT_EQ(b.height, 480);
  EXPECT_DOUBLE_EQ(b.fx, 570.3);
  EXPECT_DOUBLE_EQ(b.cy, 239.5);
  std::ofstream(tmp("k.yaml")) << "header: {frame_id: camera_depth_optical_frame}\nheight: 480\nwidth: 640\n"
                                  "distortion_model: plumb_bob\nD: [0, 0, 0, 0, 0]\n"
                                  "K: [385.1, 0.0, 321.2, 0.0, 385.1, 237.9, 0.0, 0.0, 1.0]\n";
  const auto c = parse_intrinsics(tmp("k.yaml").string());
  EXPECT_EQ(c.width, 640);
  EXPECT_DOUBLE_EQ(c.cx, 321.2);
  EXPECT_DOUBLE_EQ(c.fy, 385.1);
  fs::remove(tmp("ci.yaml"));
  fs::remove(tmp("k.yaml"));
}

TEST(DepthImage, BadInputIsAnInputErrorNamingFileKeyAndValue) {
  const PlaneImage s;
  cv::imwrite(tmp("ok.png").string(), s.image());
  // 8-bit grey, colour, 16-bit colour.
  cv::imwrite(tmp("gray8.png").string(), cv::Mat(480, 640, CV_8UC1, cv::Scalar(100)));
  cv::imwrite(tmp("bgr.png").string(), cv::Mat(480, 640, CV_8UC3, cv::Scalar(1, 2, 3)));
  cv::imwrite(tmp("bgr16.png").string(), cv::Mat(480, 640, CV_16UC3, cv::Scalar(1, 2, 3)));
  for (const char* f : {"gray8.png", "bgr.png", "bgr16.png"}) {
    const std::string e = error_of([&] { load_depth_image(tmp(f), s.k); });
    EXPECT_NE(e.find(f), std::string::npos) << e;
    EXPECT_NE(e.find("16-bit"), std::string::npos) << e;
  }
  // Unreadable, missing, truncated.
  std::ofstream(tmp("junk.png")) << "not an image at all, just text\n";
  EXPECT_NE(error_of([&] { load_depth_image(tmp("junk.png"), s.k); }).find("junk.png"), std::string::npos);
  EXPECT_NE(error_of([&] { load_depth_image(tmp("missing.png"), s.k); }).find("missing.png"), std::string::npos);
  fs::copy_file(tmp("ok.png"), tmp("cut.png"), fs::copy_options::overwrite_existing);
  fs::resize_file(tmp("cut.png"), fs::file_size(tmp("ok.png")) / 2);
  const std::string cut = error_of([&] { load_depth_image(tmp("cut.png"), s.k); });
  EXPECT_NE(cut.find("cut.png"), std::string::npos) << cut;
  EXPECT_NE(cut.find("truncated"), std::string::npos) << cut;
  // Bad intrinsics and depth scale.
  EXPECT_NE(error_of([&] { load_depth_image(tmp("ok.png"), k4(0, 570, 320, 240)); }).find("fx"), std::string::npos);
  EXPECT_NE(error_of([&] { load_depth_image(tmp("ok.png"), k4(570, -1, 320, 240)); }).find("fy"), std::string::npos);
  EXPECT_NE(error_of([&] { load_depth_image(tmp("ok.png"), k4(570, 570, 700, 240)); }).find("cx = 700"), std::string::npos);
  EXPECT_NE(error_of([&] { load_depth_image(tmp("ok.png"), k4(570, 570, 320, -5)); }).find("cy = -5"), std::string::npos);
  EXPECT_NE(error_of([&] { load_depth_image(tmp("ok.png"), s.k, 0.0); }).find("--depth-scale"), std::string::npos);
  EXPECT_NE(error_of([&] { load_depth_image(tmp("ok.png"), s.k, -1.0); }).find("--depth-scale"), std::string::npos);
  EXPECT_NE(error_of([] { parse_intrinsics("570 570 320"); }).find("--intrinsics"), std::string::npos);
  EXPECT_NE(error_of([] { parse_intrinsics("570 570 320 abc"); }).find("abc"), std::string::npos);
  // Image size in the YAML that does not match the PNG names the file and the key.
  std::ofstream(tmp("small.yaml")) << "image_width: 320\nimage_height: 480\n"
                                      "camera_matrix: {rows: 3, cols: 3, data: [570, 0, 160, 0, 570, 240, 0, 0, 1]}\n";
  const std::string size = error_of([&] {
    load_depth_image(tmp("ok.png"), parse_intrinsics(tmp("small.yaml").string()), 0.001, std::nullopt,
                     tmp("small.yaml").string());
  });
  EXPECT_NE(size.find("small.yaml"), std::string::npos) << size;
  EXPECT_NE(size.find("image_width = 320"), std::string::npos) << size;
  std::ofstream(tmp("nok.yaml")) << "image_width: 640\nimage_height: 480\n";
  EXPECT_NE(error_of([&] { parse_intrinsics(tmp("nok.yaml").string()); }).find("nok.yaml"), std::string::npos);
  std::ofstream(tmp("k8.yaml")) << "width: 640\nheight: 480\nK: [1, 2, 3]\n";
  EXPECT_NE(error_of([&] { parse_intrinsics(tmp("k8.yaml").string()); }).find("K"), std::string::npos);
  // The RGB image must match the depth image's size.
  cv::imwrite(tmp("rgb_small.png").string(), cv::Mat(240, 320, CV_8UC3, cv::Scalar(1, 2, 3)));
  EXPECT_NE(error_of([&] { load_depth_image(tmp("ok.png"), s.k, 0.001, tmp("rgb_small.png")); }).find("rgb_small.png"),
            std::string::npos);
  for (const char* f : {"ok.png", "gray8.png", "bgr.png", "bgr16.png", "junk.png", "cut.png", "small.yaml", "nok.yaml",
                        "k8.yaml", "rgb_small.png"})
    fs::remove(tmp(f));
}

}  // namespace
}  // namespace doorsim::perception
