// Real clouds: reading PCD files of every kind, bad ones, and the real Kinect frame.
#include <gtest/gtest.h>
#include <pcl/io/pcd_io.h>

#include <filesystem>
#include <fstream>

#include "doorsim/core/input_error.h"
#include "doorsim/perception/cloud_io.h"
#include "doorsim/perception/stages.h"
#include "synthetic_cloud.h"

namespace doorsim::perception {
namespace {

namespace fs = std::filesystem;

// A copy of ../shared/reference/real-kinect/ ships in tests/data so a clone anywhere can run the tests.
const fs::path kKinect = fs::path(DOORSIM_TEST_DATA_DIR) / "real-kinect" / "floor_laptop_box.pcd";

fs::path tmp(const std::string& name) { return fs::temp_directory_path() / ("doorsim_pcd_" + name); }

std::string error_of(const fs::path& file) {
  try {
    load_pcd(file);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(LoadPcd, OrganizedAndUnorganizedXyzAndXyzrgba) {
  const testing::SyntheticScene s;
  const auto cloud = s.cloud();
  pcl::io::savePCDFileBinary(tmp("org.pcd").string(), cloud);
  LoadedCloud a = load_pcd(tmp("org.pcd"));
  EXPECT_TRUE(a.organized);
  EXPECT_TRUE(a.has_colour);
  EXPECT_EQ(a.cloud_C->width, 640u);
  pcl::PointCloud<pcl::PointXYZ> xyz;
  for (const auto& p : cloud) xyz.push_back(pcl::PointXYZ(p.x, p.y, p.z));
  pcl::io::savePCDFileASCII(tmp("xyz.pcd").string(), xyz);
  LoadedCloud b = load_pcd(tmp("xyz.pcd"));
  EXPECT_FALSE(b.organized);
  EXPECT_FALSE(b.has_colour);
  EXPECT_EQ(b.cloud_C->size(), cloud.size());
  fs::remove(tmp("org.pcd"));
  fs::remove(tmp("xyz.pcd"));
}

TEST(LoadPcd, BadFilesAreInputErrorsNamingTheFile) {
  EXPECT_NE(error_of(tmp("missing.pcd")).find("missing.pcd"), std::string::npos);
  std::ofstream(tmp("junk.pcd")) << "this is not a point cloud\n";
  EXPECT_NE(error_of(tmp("junk.pcd")).find("junk.pcd"), std::string::npos);
  // Truncated binary data.
  const testing::SyntheticScene s;
  pcl::io::savePCDFileBinary(tmp("full.pcd").string(), s.cloud());
  const auto size = fs::file_size(tmp("full.pcd"));
  fs::copy_file(tmp("full.pcd"), tmp("cut.pcd"), fs::copy_options::overwrite_existing);
  fs::resize_file(tmp("cut.pcd"), size / 2);
  EXPECT_NE(error_of(tmp("cut.pcd")).find("cut.pcd"), std::string::npos);
  // Header without x y z.
  std::ofstream(tmp("noxyz.pcd")) << "VERSION .7\nFIELDS intensity\nSIZE 4\nTYPE F\nCOUNT 1\nWIDTH 2\nHEIGHT 1\n"
                                     "VIEWPOINT 0 0 0 1 0 0 0\nPOINTS 2\nDATA ascii\n1\n2\n";
  EXPECT_NE(error_of(tmp("noxyz.pcd")).find("x y z"), std::string::npos);
  // Point count disagreeing with WIDTH × HEIGHT.
  std::ofstream(tmp("short.pcd")) << "VERSION .7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 4\nHEIGHT 1\n"
                                     "VIEWPOINT 0 0 0 1 0 0 0\nPOINTS 4\nDATA ascii\n1 2 3\n4 5 6\n";
  EXPECT_FALSE(error_of(tmp("short.pcd")).empty());
  // Empty cloud: reads, and the detector finds nothing in it.
  std::ofstream(tmp("empty.pcd")) << "VERSION .7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 0\nHEIGHT 1\n"
                                     "VIEWPOINT 0 0 0 1 0 0 0\nPOINTS 0\nDATA ascii\n";
  const std::string empty_error = error_of(tmp("empty.pcd"));
  if (empty_error.empty()) {
    EXPECT_TRUE(HandleDetector().detect(*load_pcd(tmp("empty.pcd")).cloud_C, s.X_BC).candidates.empty());
  }
  for (const char* f : {"junk.pcd", "full.pcd", "cut.pcd", "noxyz.pcd", "short.pcd", "empty.pcd"}) fs::remove(tmp(f));
}

// Headers whose lines disagree about the layout: PCL's readers would write each value by its
// type's size at the offsets the SIZE lines gave, past the data it sized at POINTS. Each is refused
// before a point is read, naming the key and the field; the same points with a consistent header read.
TEST(LoadPcd, HeadersWhoseLayoutDisagreesAreRefusedBeforeAnyPointIsRead) {
  const std::string body = "DATA ascii\n0 1 0\n1 0 1\n";
  const auto error_for = [&](const std::string& name, const std::string& header) {
    std::ofstream(tmp(name)) << "VERSION .7\nFIELDS x y z\n" << header << body;
    const std::string e = error_of(tmp(name));
    fs::remove(tmp(name));
    return e;
  };
  // SIZE 1 and no TYPE line: 4-byte floats one byte apart.
  const std::string no_type = error_for("notype.pcd", "SIZE 1 1 1\nWIDTH 2\nHEIGHT 1\nPOINTS 2\n");
  EXPECT_NE(no_type.find("notype.pcd"), std::string::npos) << no_type;
  EXPECT_NE(no_type.find("SIZE = y: the field's SIZE disagrees with its TYPE"), std::string::npos) << no_type;
  // SIZE, TYPE and COUNT after POINTS: 8-byte doubles in data sized for 4-byte floats.
  const std::string late = error_for("late.pcd", "WIDTH 2\nHEIGHT 1\nPOINTS 2\nSIZE 8 8 8\nTYPE F F F\nCOUNT 1 1 1\n");
  EXPECT_NE(late.find("POINTS = 2: WIDTH x HEIGHT disagrees"), std::string::npos) << late;
  // TYPE F with SIZE 2: no type PCL reads.
  const std::string half = error_for("half.pcd", "SIZE 2 2 2\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 2\nHEIGHT 1\nPOINTS 2\n");
  EXPECT_NE(half.find("TYPE = x: no type PCL can read"), std::string::npos) << half;
  // The same points with every line in order.
  std::ofstream(tmp("good.pcd")) << "VERSION .7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 2\nHEIGHT 1\n"
                                     "POINTS 2\n" << body;
  const LoadedCloud good = load_pcd(tmp("good.pcd"));
  fs::remove(tmp("good.pcd"));
  ASSERT_EQ(good.cloud_C->size(), 2u);
  EXPECT_EQ(good.cloud_C->points[1].x, 1.0f);
  EXPECT_EQ(good.cloud_C->points[1].z, 1.0f);
}

TEST(RealKinect, FloorLaptopBoxHasNoHandle) {
  ASSERT_TRUE(fs::exists(kKinect)) << kKinect;
  const LoadedCloud c = load_pcd(kKinect);
  EXPECT_TRUE(c.organized);
  EXPECT_EQ(c.cloud_C->width, 640u);
  EXPECT_EQ(c.cloud_C->height, 480u);
  // The floor gives the camera's height and tilt: a Kinect held somewhere above a carpet.
  const Eigen::Isometry3d X_BC = auto_level(*c.cloud_C, kKinect.string());
  EXPECT_GT(X_BC.translation().z(), 0.3);
  EXPECT_LT(X_BC.translation().z(), 2.5);
  EXPECT_LT(X_BC.linear().col(2).z(), 0.0);  // looking down
  const Detection d = HandleDetector().detect(*c.cloud_C, X_BC);
  EXPECT_TRUE(d.candidates.empty()) << d.candidates.size() << " candidates in a scene with no door";
  // The pinhole geometry of the real sensor is recovered from its own cloud.
  const auto k = estimate_intrinsics(*c.cloud_C);
  ASSERT_TRUE(k.has_value());
  EXPECT_NEAR(k->fx, 525.0, 40.0);
}

// A synthetic organized 640x480 view: the camera `height_m` above a floor, pitched down by
// `pitch_deg` (negative: up), a wall facing it `wall_m` ahead (horizontal distance); each pixel
// sees the nearer of the two, with +-1 mm of deterministic noise. `with_floor` false: the wall only.
struct LevelScene {
  double height_m = 1.5, pitch_deg = 40.0, wall_m = 1.0;
  bool with_floor = true;
  robot_model::CameraIntrinsics k = robot_model::CameraIntrinsics::xtion();
  Eigen::Isometry3d X_BC() const {
    // Optical axes in B for a camera looking along +x, pitched down by pitch about B's y.
    const double p = pitch_deg * M_PI / 180.0;
    const Eigen::Vector3d z_C(std::cos(p), 0, -std::sin(p)), x_C(0, -1, 0);
    const Eigen::Vector3d y_C = z_C.cross(x_C);
    Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
    X.linear() << x_C, y_C, z_C;
    X.translation() = Eigen::Vector3d(0, 0, height_m);
    return X;
  }
  CloudC cloud(double* floor_share = nullptr) const {
    const Eigen::Isometry3d X = X_BC();
    CloudC c(640, 480);
    c.is_dense = false;
    std::size_t floor = 0;
    for (int v = 0; v < 480; ++v) {
      for (int u = 0; u < 640; ++u) {
        const Eigen::Vector3d r_B = X.linear() * k.ray(u, v);
        double t = 1e9;
        bool on_floor = false;
        if (with_floor && r_B.z() < -1e-9) t = -height_m / r_B.z(), on_floor = true;
        if (r_B.x() > 1e-9 && wall_m / r_B.x() < t) t = wall_m / r_B.x(), on_floor = false;
        auto& p = c.at(u, v);
        const Eigen::Vector3d p_C = k.ray(u, v) * t;  // ray has z = 1 in C, so t is the depth
        const double noise = 0.001 * (((u * 7919 + v * 104729) % 201) / 100.0 - 1.0);
        p.x = p_C.x(), p.y = p_C.y(), p.z = p_C.z() + noise;
        p.rgba = 0;
        floor += on_floor;
      }
    }
    if (floor_share) *floor_share = static_cast<double>(floor) / (640.0 * 480.0);
    return c;
  }
};

TEST(AutoLevel, FindsASmallFloorWithTheCameraPitched40Down) {
  LevelScene s;
  // Move the wall until the floor shows in about 5% of the pixels (the bottom rows).
  double share = 0;
  CloudC cloud;
  for (s.wall_m = 0.6; s.wall_m < 3.0; s.wall_m += 0.01) {
    cloud = s.cloud(&share);
    if (share >= 0.05) break;
  }
  ASSERT_GT(share, 0.045);
  ASSERT_LT(share, 0.07);
  const Eigen::Isometry3d X_BC = auto_level(cloud, "synthetic");
  EXPECT_NEAR(X_BC.translation().z(), 1.5, 0.01);
  // The viewing direction: 40 deg below the horizon, within a degree; the image x axis level.
  const Eigen::Vector3d z_C = X_BC.linear().col(2);
  EXPECT_NEAR(std::asin(-z_C.z()) * 180.0 / M_PI, 40.0, 1.0);
  EXPECT_NEAR(X_BC.linear().col(0).z(), 0.0, std::sin(1.0 * M_PI / 180.0));
}

// (Looking up: with the Xtion's 45 deg vertical field the floor leaves the image above ~20 deg up.)
TEST(AutoLevel, ToleratesLookingDownBy45AndLevel) {
  for (const double pitch : {45.0, 30.0, 20.0, 10.0, 0.0}) {
    LevelScene s;
    s.pitch_deg = pitch;
    s.wall_m = 6.0;
    const Eigen::Isometry3d X_BC = auto_level(s.cloud(), "synthetic");
    EXPECT_NEAR(X_BC.translation().z(), 1.5, 0.02) << pitch;
    EXPECT_NEAR(std::asin(-X_BC.linear().col(2).z()) * 180.0 / M_PI, pitch, 1.0) << pitch;
  }
}

// Looking up: a wide-angle camera (120 deg across) still sees the floor at the bottom of the image.
// (At 40-45 deg up a wall facing the camera is as near -y as the floor and can be taken for it:
// orientation alone cannot tell them apart there.)
TEST(AutoLevel, ToleratesLookingUpWithAWideCamera) {
  for (const double pitch : {-15.0, -30.0}) {
    LevelScene s;
    s.k = robot_model::CameraIntrinsics::from_hfov(640, 480, 120.0 * M_PI / 180.0);
    s.pitch_deg = pitch;
    s.wall_m = 6.0;
    const Eigen::Isometry3d X_BC = auto_level(s.cloud(), "synthetic");
    EXPECT_NEAR(X_BC.translation().z(), 1.5, 0.02) << pitch;
    EXPECT_NEAR(std::asin(-X_BC.linear().col(2).z()) * 180.0 / M_PI, pitch, 1.0) << pitch;
  }
}

TEST(AutoLevel, WithoutAFloorTheErrorNamesTheLargestPlane) {
  LevelScene s;
  s.with_floor = false;
  s.pitch_deg = 0.0;
  s.wall_m = 2.0;
  std::string error;
  try {
    auto_level(s.cloud(), "synthetic.pcd");
  } catch (const InputError& e) {
    error = e.what();
  }
  EXPECT_NE(error.find("synthetic.pcd"), std::string::npos) << error;
  EXPECT_NE(error.find("largest plane found: normal (0.000, 0.000, -1.000) in C"), std::string::npos) << error;
  EXPECT_NE(error.find("(100.0%)"), std::string::npos) << error;
}

// The bar: a floor in 3% of the pixels is enough (here 3.0–3.5%).
TEST(AutoLevel, FindsAFloorInThreePercentOfThePixels) {
  LevelScene s;
  double share = 0;
  CloudC cloud;
  for (s.wall_m = 0.6; s.wall_m < 3.0; s.wall_m += 0.005) {
    cloud = s.cloud(&share);
    if (share >= 0.031) break;
  }
  ASSERT_GT(share, 0.030);
  ASSERT_LT(share, 0.036);
  EXPECT_NEAR(auto_level(cloud, "synthetic").translation().z(), 1.5, 0.02);
}

// Looking up by 45 deg with a very wide camera (150 deg across, so the floor shows from 3.2 m on)
// in a room whose far wall is 6 m away: the wall's normal is as near C's -y as the floor's and it
// has more points, but a camera 6 m up is no robot's.
TEST(AutoLevel, ToleratesLookingUpBy45WithAWideCamera) {
  LevelScene s;
  s.k = robot_model::CameraIntrinsics::from_hfov(640, 480, 150.0 * M_PI / 180.0);
  s.pitch_deg = -45.0;
  s.wall_m = 6.0;
  const Eigen::Isometry3d X_BC = auto_level(s.cloud(), "synthetic");
  EXPECT_NEAR(X_BC.translation().z(), 1.5, 0.02);
  EXPECT_NEAR(std::asin(-X_BC.linear().col(2).z()) * 180.0 / M_PI, -45.0, 1.0);
}

// A "floor" a few centimetres below the camera is a shelf or table top (a hand-held frame), not
// the floor a robot stands on: an error saying so, not a camera pose 4 cm off the ground.
TEST(AutoLevel, APlaneJustBelowTheCameraIsNotTheFloor) {
  LevelScene s;
  s.height_m = 0.08;
  s.pitch_deg = 20.0;
  s.wall_m = 1.0;
  std::string error;
  try {
    auto_level(s.cloud(), "handheld.png");
  } catch (const InputError& e) {
    error = e.what();
  }
  EXPECT_NE(error.find("handheld.png"), std::string::npos) << error;
  EXPECT_NE(error.find("not a floor"), std::string::npos) << error;
  EXPECT_NE(error.find("0.08"), std::string::npos) << error;
  EXPECT_NE(error.find(" m under it"), std::string::npos) << error;
}

}  // namespace
}  // namespace doorsim::perception
