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

}  // namespace
}  // namespace doorsim::perception
