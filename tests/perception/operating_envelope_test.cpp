// The detector's operating envelope: range and height band after the camera pose's uncertainty.
#include <gtest/gtest.h>

#include "doorsim/perception/handle_detector.h"
#include "doorsim/perception/operating_envelope.h"
#include "synthetic_cloud.h"

namespace doorsim::perception {
namespace {

const Eigen::Vector3d kCamera_B(0.0, 0.0, 1.73);

TEST(OperatingEnvelope, RangeAndHeightBand) {
  const DetectorParams p;
  EXPECT_DOUBLE_EQ(p.max_range_m, 2.5);
  // A lever 1.2 m ahead at 1.0 m: inside.
  EXPECT_EQ(outside_operating_envelope({1.2, 0.0, 1.0}, kCamera_B, p), "");
  // The same 3.5 m ahead: too far, and the reason says how far.
  const std::string far = outside_operating_envelope({3.5, 0.0, 1.0}, kCamera_B, p);
  EXPECT_NE(far.find("max_range_m"), std::string::npos) << far;
  EXPECT_NE(far.find("3.58 m"), std::string::npos) << far;
  // Below the band (0.80 m) by more than the pose's uncertainty at that range (5 mm + r·tan 0.5°).
  EXPECT_NE(outside_operating_envelope({1.2, 0.0, 0.75}, kCamera_B, p).find("handle band"), std::string::npos);
  // Within the uncertainty of the band's edge: inside (r ≈ 1.5 m: 5 + 13 mm).
  EXPECT_EQ(outside_operating_envelope({1.2, 0.0, 0.79}, kCamera_B, p), "");
  EXPECT_NE(outside_operating_envelope({1.2, 0.0, 1.25}, kCamera_B, p), "");
  // A larger angle uncertainty (a pose from --auto-level) widens the band with range.
  DetectorParams loose = p;
  loose.pose_angle_uncertainty_rad = 3.0 * M_PI / 180.0;
  EXPECT_EQ(outside_operating_envelope({1.2, 0.0, 0.75}, kCamera_B, loose), "");
  DetectorParams off = p;
  off.operating_envelope = false;
  EXPECT_EQ(outside_operating_envelope({9.0, 0.0, 0.1}, kCamera_B, off), "");
}

TEST(OperatingEnvelope, TheDetectorMarksFarCandidates) {
  // The synthetic door with a lever, seen from far enough that the grasp point is beyond
  // max_range_m: the candidate is still reported, marked out of envelope.
  testing::SyntheticScene s;  // a 13 × 2 cm grip 6 cm out of a door 1 m ahead, at 1.0 m
  s.boxes.push_back({{0.94, -0.20, 0.99}, {1.0, -0.07, 1.01}});
  s.edge_y = -0.28;
  const auto cloud = s.cloud();
  DetectorParams p;
  const Detection near = HandleDetector(p).detect(cloud, s.X_BC, s.k);
  ASSERT_FALSE(near.candidates.empty());
  for (const auto& c : near.candidates) EXPECT_EQ(c.out_of_envelope, "") << c.p_BG.transpose();
  p.max_range_m = 0.5;
  const Detection far = HandleDetector(p).detect(cloud, s.X_BC, s.k);
  ASSERT_EQ(far.candidates.size(), near.candidates.size());
  for (const auto& c : far.candidates) EXPECT_NE(c.out_of_envelope.find("max_range_m"), std::string::npos);
}

}  // namespace
}  // namespace doorsim::perception
