// The detector's stages on synthetic clouds (no simulator): each stage alone, then the whole.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <random>

#include "doorsim/core/input_error.h"
#include "doorsim/perception/handle_detector.h"
#include "doorsim/perception/handle_geometry.h"
#include "doorsim/perception/stages.h"
#include "synthetic_cloud.h"

namespace doorsim::perception {
namespace {

using testing::Box;
using testing::SyntheticScene;

// A 13 × 2 cm grip standing 6 cm out of the door, right of the image centre, near the door's edge.
SyntheticScene lever_scene() {
  SyntheticScene s;
  s.boxes.push_back({{0.94, -0.20, 0.99}, {1.0, -0.07, 1.01}});
  s.edge_y = -0.28;
  return s;
}

// The scene's door plane as the detector's first stages find it (band 0.7–1.1 m, 1 cm voxels).
DoorPlane door_plane_of(const SyntheticScene& s, const pcl::PointCloud<pcl::PointXYZRGBA>& cloud, const DetectorParams& p) {
  const auto band = height_band(cloud, s.X_BC, 0.7, 1.1);
  const auto voxels = voxel_downsample(*band.points_B, 0.01);
  return find_door_plane(*voxels, s.X_BC.translation(), p);
}

TEST(HeightBand, KeepsOnlyTheBandAndTransformsToBase) {
  const SyntheticScene s = lever_scene();
  const auto cloud = s.cloud();
  const HeightBand band = height_band(cloud, s.X_BC, 0.9, 1.1);
  ASSERT_GT(band.points_B->size(), 1000u);
  for (std::size_t i = 0; i < band.points_B->size(); ++i) {
    const auto& p = (*band.points_B)[i];
    EXPECT_GE(p.z, 0.9f);
    EXPECT_LE(p.z, 1.1f);
    // The point is the source pixel's point, in B.
    const auto& q = cloud[band.source_index[i]];
    const Eigen::Vector3d b = s.X_BC * Eigen::Vector3d(q.x, q.y, q.z);
    EXPECT_NEAR(b.x(), p.x, 1e-5);
    EXPECT_NEAR(b.z(), p.z, 1e-5);
  }
  const auto voxels = voxel_downsample(*band.points_B, 0.01);
  EXPECT_LT(voxels->size(), band.points_B->size());
  EXPECT_GT(voxels->size(), 500u);
}

TEST(DoorPlane, FindsTheVerticalPlaneFacingTheCamera) {
  const SyntheticScene s = lever_scene();
  const auto band = height_band(s.cloud(), s.X_BC, 0.7, 1.1);
  const auto voxels = voxel_downsample(*band.points_B, 0.01);
  std::vector<int> inliers;
  const DoorPlane plane = find_door_plane(*voxels, s.X_BC.translation(), DetectorParams{}, &inliers);
  ASSERT_TRUE(plane.found);
  EXPECT_NEAR(plane.normal().x(), -1.0, 1e-3);  // towards the camera
  EXPECT_NEAR(plane.normal().z(), 0.0, 1e-12);  // exactly horizontal
  EXPECT_NEAR(plane.signed_distance({1.0, 0.0, 1.0}), 0.0, 2e-3);
  EXPECT_GT(plane.signed_distance(s.X_BC.translation()), 0.9);
  EXPECT_EQ(plane.inliers, static_cast<int>(inliers.size()));
}

TEST(DoorPlane, NoVerticalPlaneInAFloorOnlyCloud) {
  CloudB floor;
  for (int i = 0; i < 60; ++i)
    for (int j = 0; j < 60; ++j) floor.push_back(PointB(0.5f + i * 0.01f, -0.3f + j * 0.01f, 0.8f));
  EXPECT_FALSE(find_door_plane(floor, {0, 0, 1.5}, DetectorParams{}).found);
  EXPECT_FALSE(find_door_plane(CloudB(), {0, 0, 1.5}, DetectorParams{}).found);
}

TEST(SolidHandles, ClusterOnThePlaneWithItsGraspPoint) {
  const SyntheticScene s = lever_scene();
  const auto band = height_band(s.cloud(), s.X_BC, 0.7, 1.1);
  const auto voxels = voxel_downsample(*band.points_B, 0.01);
  std::vector<std::vector<int>> inliers;
  const DetectorParams p;
  const auto planes = find_door_planes(*voxels, s.X_BC.translation(), p, inliers);
  ASSERT_GE(planes.size(), 1u);
  const auto clusters = find_solid_handles(*voxels, inliers[0], planes[0], s.X_BC.translation(), p);
  ASSERT_EQ(clusters.size(), 1u);
  const SolidCluster& c = clusters[0];
  EXPECT_NEAR(c.p_BG.y(), -0.135, 0.01);
  EXPECT_NEAR(c.p_BG.z(), 1.0, 0.01);
  EXPECT_NEAR(c.top_m, 0.06, 0.006);
  EXPECT_NEAR(c.extent_m.x(), 0.13, 0.02);
  EXPECT_GT(c.support, 20);
}

// A few mixed-depth points at the free end of the lever stand 1–4 cm past its front (as a
// sensor's outline pixels do): the grip band from the highest point would sit on them, 5.5 cm
// along the lever from its middle; from the 90th percentile of the heights (the default since
// session 19) it stays on the bar.
TEST(SolidHandles, AFewPointsPastTheGripDoNotMoveTheGraspPoint) {
  const SyntheticScene s = lever_scene();
  const auto band = height_band(s.cloud(), s.X_BC, 0.7, 1.1);
  auto voxels = voxel_downsample(*band.points_B, 0.01);
  for (float x : {0.93f, 0.92f, 0.91f, 0.90f}) voxels->push_back(PointB(x, -0.195f, 1.0f));
  std::vector<std::vector<int>> inliers;
  DetectorParams p;
  EXPECT_EQ(p.grip_top_quantile, 0.9);
  p.grip_top_quantile = 1.0;
  const auto planes = find_door_planes(*voxels, s.X_BC.translation(), p, inliers);
  ASSERT_GE(planes.size(), 1u);
  const auto highest = find_solid_handles(*voxels, inliers[0], planes[0], s.X_BC.translation(), p);
  ASSERT_EQ(highest.size(), 1u);
  EXPECT_LT(highest[0].p_BG.y(), -0.18);  // on the stray points
  p.grip_top_quantile = 0.9;
  const auto robust = find_solid_handles(*voxels, inliers[0], planes[0], s.X_BC.translation(), p);
  ASSERT_EQ(robust.size(), 1u);
  EXPECT_NEAR(robust[0].p_BG.y(), -0.135, 0.01);
  EXPECT_NEAR(robust[0].p_BG.x(), 0.95, 0.01);  // the bar's front, set back by its radius
  EXPECT_NEAR(robust[0].top_m, 0.10, 0.006);    // the extent still reaches the highest point
}

// Handle centres go up to 1.10 m (DESIGN.md; the generator draws them there): a 6 cm knob centred
// at 1.10 m reaches 1.13 m. The default band keeps all of it, so the knob is measured 6 cm across;
// the thesis's 1.10 m ceiling cut it in half (dev2, session 18: a fifth of the handles centred at
// 1.05–1.10 m were refused as "knob: 2.7 cm across < 3.0 cm").
TEST(SolidHandles, TheBandKeepsAKnobAtTheTopOfTheHandleRange) {
  SyntheticScene s;
  s.boxes.push_back({{0.94, 0.10, 1.07}, {1.0, 0.16, 1.13}});
  const DetectorParams p;
  const Detection d = HandleDetector(p).detect(s.cloud(), s.X_BC, s.k);
  ASSERT_EQ(d.candidates.size(), 1u);
  EXPECT_NEAR(d.candidates[0].extent_m.y(), 0.06, 0.011);
  EXPECT_TRUE(implausible_handle_geometry(d.candidates[0], 1, p).empty());
  DetectorParams thesis = p;
  thesis.max_height_m = 1.10;
  const Detection cut = HandleDetector(thesis).detect(s.cloud(), s.X_BC, s.k);
  ASSERT_EQ(cut.candidates.size(), 1u);
  EXPECT_LT(cut.candidates[0].extent_m.y(), 0.035);
}

// A knob seen from the side: its ball (10 cm off the door) hides the middle of the neck behind it
// (4 cm off), so the two are separate clusters, the neck's grasp point 6 cm behind the ball's
// (dev2's off-grasp knob false positives, session 18). Their footprints on the door overlap: one
// object, and the ball is kept. With the rule off, both are candidates.
TEST(SolidHandles, AKnobsBallAndTheNeckItHidesAreOneCandidate) {
  SyntheticScene s;
  s.boxes.push_back({{0.90, 0.38, 0.99}, {1.0, 0.44, 1.05}});  // the ball
  s.boxes.push_back({{0.96, 0.36, 1.00}, {1.0, 0.42, 1.04}});  // the neck, half hidden
  const auto cloud = s.cloud();
  const Detection d = HandleDetector().detect(cloud, s.X_BC, s.k);
  ASSERT_EQ(d.candidates.size(), 1u);
  EXPECT_NEAR(d.candidates[0].p_BG.x(), 0.91, 0.01);
  DetectorParams off;
  off.solid_overlap_fraction = 0.0;
  const Detection both = HandleDetector(off).detect(cloud, s.X_BC, s.k);
  ASSERT_EQ(both.candidates.size(), 2u);
  EXPECT_NEAR(std::max(both.candidates[0].p_BG.x(), both.candidates[1].p_BG.x()), 0.97, 0.01);
}

// A knob beside an ajar door's latch edge (dev3's `gen_0300538`, session 31): its rose stands over
// the door, but its ball, 10 cm off the door, is taken over the jamb plane beside it, 12 cm off
// that. Off its own plane the rose stands lower; on the jamb's plane the two footprints do not
// meet, so the old test kept both, and the rose, a knob's size, was answered as the knob with a
// grasp point 5 cm behind it. On the door's plane the ball stands farther off than the rose and
// covers it: with solid_overlap_across_planes (the default since session 31) the rose is the
// hidden part, and only it.
TEST(SolidHandles, AKnobsRoseIsBehindItsBallOverAnotherPlane) {
  const auto cluster = [](Eigen::Vector3d lo, Eigen::Vector3d hi, double top_m) {
    SolidCluster c;
    c.points_B = std::make_shared<CloudB>();
    for (double x = lo.x(); x <= hi.x() + 1e-9; x += 0.01)
      for (double y = lo.y(); y <= hi.y() + 1e-9; y += 0.01)
        for (double z = lo.z(); z <= hi.z() + 1e-9; z += 0.01) c.points_B->push_back(PointB(x, y, z));
    c.p_BG = 0.5 * (lo + hi);
    c.top_m = top_m;
    return c;
  };
  std::vector<DoorPlane> planes(2);
  planes[0].found = planes[1].found = true;
  planes[0].coefficients_B = Eigen::Vector4d(-1, 0, 0, 1.0);  // the door, x = 1 m, facing the robot
  planes[1].coefficients_B = Eigen::Vector4d(0, -1, 0, 0.5);  // the jamb, y = 0.5 m, facing the door's middle
  std::vector<std::pair<SolidCluster, int>> solids;
  solids.emplace_back(cluster({0.96, 0.36, 0.96}, {0.98, 0.44, 1.04}, 0.04), 0);  // the rose, over the door
  solids.emplace_back(cluster({0.90, 0.38, 0.98}, {0.93, 0.42, 1.02}, 0.12), 1);  // the ball, over the jamb
  solids.emplace_back(cluster({0.96, -0.30, 0.96}, {0.98, -0.22, 1.04}, 0.04), 0);  // a knob's grip, alone
  // A wall 45 cm nearer than the door (dev's `gen_0300155`), and a speck on it that lies over that
  // knob along the door's normal: farther off the door than any handle, so the knob is not behind it.
  planes.emplace_back();
  planes[2].found = true;
  planes[2].coefficients_B = Eigen::Vector4d(-1, 0, 0, 0.57);
  solids.emplace_back(cluster({0.53, -0.28, 0.98}, {0.55, -0.24, 1.02}, 0.04), 2);
  DetectorParams p;
  EXPECT_TRUE(p.solid_overlap_across_planes);  // the default since session 31
  p.solid_overlap_across_planes = false;
  // (The speck is behind the knob by the old test: lower off its own plane, inside the knob's box.)
  EXPECT_EQ(clusters_behind_others(solids, planes, p), (std::vector<bool>{false, false, false, true}));
  p.solid_overlap_across_planes = true;
  EXPECT_EQ(clusters_behind_others(solids, planes, p), (std::vector<bool>{true, false, false, true}));
  // Over one plane the rule is the old one: the rose under a ball over the door is behind either way.
  solids[1].second = 0;
  solids[1].first.top_m = 0.10;
  EXPECT_EQ(clusters_behind_others(solids, planes, p), (std::vector<bool>{true, false, false, true}));
  p.solid_overlap_across_planes = false;
  EXPECT_EQ(clusters_behind_others(solids, planes, p), (std::vector<bool>{true, false, false, true}));
}

// A deadbolt thumbturn has a knob's size (a 6 cm rose, its blade 4.4 cm off the door), but its
// outermost part is the blade, 1.5 cm across; a knob's is its grip (dev2's `gen_0300457`: a
// thumbturn answered Type 1 in 6 of 10 views). The outermost 1.5 cm, measured at the image's
// resolution, tells them apart: with the check on (the default since session 19), the thumbturn
// is no knob and the knob is; with it off, both are.
TEST(SolidHandles, AThumbturnsBladeIsNoKnobsGrip) {
  SyntheticScene s;
  s.boxes.push_back({{0.974, 0.10, 0.97}, {1.0, 0.16, 1.03}});   // the rose, 2.6 cm thick
  s.boxes.push_back({{0.956, 0.1225, 0.98}, {1.0, 0.1375, 1.02}});  // the blade, 1.5 cm wide
  s.boxes.push_back({{0.95, -0.20, 0.97}, {1.0, -0.14, 1.03}});  // a knob, 6 cm across
  const auto cloud = s.cloud();
  const Detection d = HandleDetector().detect(cloud, s.X_BC, s.k);
  ASSERT_EQ(d.candidates.size(), 2u);
  int turn = -1, knob = -1;
  for (int i = 0; i < 2; ++i) (d.candidates[i].p_BG.y() > 0 ? turn : knob) = i;
  ASSERT_GE(turn, 0);
  ASSERT_GE(knob, 0);
  EXPECT_NEAR(d.candidates[turn].top_extent_m.minCoeff(), 0.015, 0.004);
  EXPECT_GT(d.candidates[knob].top_extent_m.minCoeff(), 0.045);
  DetectorParams p;
  EXPECT_NE(implausible_handle_geometry(d.candidates[turn], 1, p).find("thumbturn"), std::string::npos)
      << implausible_handle_geometry(d.candidates[turn], 1, p);
  EXPECT_TRUE(implausible_handle_geometry(d.candidates[knob], 1, p).empty()) << implausible_handle_geometry(d.candidates[knob], 1, p);
  EXPECT_TRUE(implausible_handle_geometry(d.candidates[turn], 2, p).find("thumbturn") == std::string::npos);
  p.knob_top_min_width_m = 0.0;
  EXPECT_TRUE(implausible_handle_geometry(d.candidates[turn], 1, p).empty()) << implausible_handle_geometry(d.candidates[turn], 1, p);
}

TEST(SolidHandles, SizeFilterRejectsSpecksAndTallStrips) {
  SyntheticScene s;
  s.boxes.push_back({{0.95, 0.10, 1.00}, {1.0, 0.108, 1.008}});  // a speck, under 1 cm
  s.boxes.push_back({{0.95, -0.30, 0.62}, {1.0, -0.25, 1.15}});  // a strip taller than the band
  const auto band = height_band(s.cloud(), s.X_BC, 0.7, 1.1);
  const auto voxels = voxel_downsample(*band.points_B, 0.01);
  std::vector<int> inliers;
  const DetectorParams p;
  const DoorPlane plane = find_door_plane(*voxels, s.X_BC.translation(), p, &inliers);
  EXPECT_TRUE(find_solid_handles(*voxels, inliers, plane, s.X_BC.translation(), p).empty());
}

TEST(SpecularHandles, HoleInThePlaneGivesAGraspPointInFrontOfIt) {
  SyntheticScene s;
  s.holes.push_back({{-1, 0.05, 0.97}, {2, 0.17, 1.03}});  // 12 × 6 cm without returns
  const auto cloud = s.cloud();
  const auto band = height_band(cloud, s.X_BC, 0.7, 1.1);
  const auto voxels = voxel_downsample(*band.points_B, 0.01);
  std::vector<int> inliers;
  const DetectorParams p;
  const DoorPlane plane = find_door_plane(*voxels, s.X_BC.translation(), p, &inliers);
  ImageView view{&cloud, s.k, s.X_BC};
  cv::Mat labels;
  DetectorParams no_shift = p;
  no_shift.specular_parallax_shift = 0;
  const auto holes = find_specular_handles(view, {plane}, no_shift, labels);
  ASSERT_EQ(holes.size(), 1u);
  // The ray through the hole's centre meets the plane 6 cm in front of the door.
  EXPECT_NEAR(holes[0].p_BG.x(), 1.0 - 0.06, 1e-3);
  EXPECT_NEAR(holes[0].p_BG.y(), 0.11 * 0.94, 0.01);
  EXPECT_NEAR(holes[0].p_BG.z(), 1.0, 0.01);
  EXPECT_NEAR(holes[0].extent_m.x(), 0.12, 0.01);
  // With the parallax shift: the same grasp plane, moved along the door away from the camera by
  // shift × offset × (the ray's in-plane part over its normal part).
  const auto shifted = find_specular_handles(view, {plane}, p, labels);
  ASSERT_EQ(shifted.size(), 1u);
  const Eigen::Vector3d ray = holes[0].p_BG - s.X_BC.translation();
  const Eigen::Vector2d in_plane(ray.y(), ray.z());
  const Eigen::Vector2d expected =
      Eigen::Vector2d(holes[0].p_BG.y(), holes[0].p_BG.z()) + p.specular_parallax_shift * p.grasp_offset_m / std::abs(ray.x()) * in_plane;
  EXPECT_NEAR(shifted[0].p_BG.x(), 1.0 - 0.06, 1e-3);
  EXPECT_NEAR((shifted[0].p_BG_centroid - holes[0].p_BG).norm(), 0.0, 1e-12);  // what merging compares
  EXPECT_NEAR(shifted[0].p_BG.y(), expected.x(), 2e-3);
  EXPECT_NEAR(shifted[0].p_BG.z(), expected.y(), 2e-3);
  EXPECT_GT((Eigen::Vector2d(shifted[0].p_BG.y(), shifted[0].p_BG.z()) - Eigen::Vector2d(holes[0].p_BG.y(), holes[0].p_BG.z())).norm(), 0.003);  // 3.3 mm: a slant of 0.11
}

// A chrome knob is convex: where its surface faces the sensor it returns (the glint), inside its
// hole and several centimetres in front of the door. A flat reflective fitting has no such
// returns: a hole whose island of returns lies on the door or 1 cm off it counts none.
TEST(SpecularHandles, AHolesGlintIsTheReturnsInFrontOfTheDoorInsideIt) {
  const auto glint_of = [](double island_x) {
    SyntheticScene s;
    // A 12 × 6 cm hole round a 1 × 1 cm island at (0.11, 1.0) …
    s.holes.push_back({{-1, 0.05, 0.97}, {2, 0.17, 0.995}});
    s.holes.push_back({{-1, 0.05, 1.005}, {2, 0.17, 1.03}});
    s.holes.push_back({{-1, 0.05, 0.995}, {2, 0.105, 1.005}});
    s.holes.push_back({{-1, 0.115, 0.995}, {2, 0.17, 1.005}});
    // … where the sensor sees something at x = island_x (the door: 1.0).
    if (island_x < 1.0) s.boxes.push_back({{island_x, 0.1, 0.99}, {1.0, 0.12, 1.01}});
    const auto cloud = s.cloud();
    const DetectorParams p;
    const DoorPlane plane = door_plane_of(s, cloud, p);
    cv::Mat labels;
    const auto holes = find_specular_handles(ImageView{&cloud, s.k, s.X_BC}, {plane}, p, labels);
    EXPECT_EQ(holes.size(), 1u) << island_x;
    return holes.empty() ? -1 : holes[0].glint_px;
  };
  const int knob = glint_of(0.94);  // 6 cm in front: a knob's front
  EXPECT_GE(knob, 16);              // about 6 × 6 px at 0.94 m
  EXPECT_LE(knob, 64);
  EXPECT_EQ(glint_of(1.0), 0);   // the door seen through the hole
  EXPECT_EQ(glint_of(0.99), 0);  // 1 cm off the door: a flat fitting's face
}

TEST(SpecularHandles, HolesTouchingTheBorderOrTooThinAreNot) {
  SyntheticScene s;
  s.holes.push_back({{-1, 0.30, 0.90}, {2, 2.0, 1.05}});    // runs off the image
  s.holes.push_back({{-1, -0.1, 0.80}, {2, -0.097, 1.1}});  // a 3 mm gap
  const auto cloud = s.cloud();
  const DetectorParams p;
  const DoorPlane plane = door_plane_of(s, cloud, p);
  cv::Mat labels;
  EXPECT_TRUE(find_specular_handles(ImageView{&cloud, s.k, s.X_BC}, {plane}, p, labels).empty());
}

// A chrome knob's hole beside an ajar door's edge runs into the gap past the edge: one region
// without returns that touches the image border. The wide part (the gap) is taken away and the
// knob's part found as a hole of its own; with the split off (the default), nothing is found.
TEST(SpecularHandles, AHoleJoinedToAWideRegionIsSplitOff) {
  SyntheticScene s;
  s.holes.push_back({{-1, 0.30, 0.90}, {2, 2.0, 1.05}});   // the gap: 15 cm tall, off the image
  s.holes.push_back({{-1, 0.22, 0.97}, {2, 0.305, 1.03}});  // the knob, 6 cm tall, joined to it
  const auto cloud = s.cloud();
  DetectorParams p;
  p.hole_split_width_m = 0.08;
  const DoorPlane plane = door_plane_of(s, cloud, p);
  cv::Mat labels;
  const ImageView view{&cloud, s.k, s.X_BC};
  const auto holes = find_specular_handles(view, {plane}, p, labels);
  ASSERT_EQ(holes.size(), 1u);
  EXPECT_NEAR(holes[0].p_BG_centroid.z(), 1.0, 0.01);
  EXPECT_NEAR(holes[0].p_BG_centroid.y(), 0.26 * 0.94, 0.015);  // on the knob, not in the gap
  EXPECT_LT(holes[0].extent_m.x(), 0.10);
  EXPECT_TRUE(find_specular_handles(view, {plane}, DetectorParams{}, labels).empty());
  // A sliver along the gap's edge is no hole: the knob 8 mm thick finds nothing.
  SyntheticScene thin = s;
  thin.holes[1] = {{-1, 0.22, 0.996}, {2, 0.305, 1.004}};
  const auto thin_cloud = thin.cloud();
  EXPECT_TRUE(find_specular_handles(ImageView{&thin_cloud, thin.k, thin.X_BC}, {plane}, p, labels).empty());
}

// A chrome knob on an ajar door's edge runs into the shadow line along the edge, 5 mm wide, which
// runs off the image: one region without returns that touches the border, with no wide part to
// take away. Opened with a 2 cm disc, the line goes and the knob is found as a hole of its own;
// with the cut off (the default), nothing is found.
TEST(SpecularHandles, AHoleJoinedByAThinLineToTheBorderIsCutFree) {
  SyntheticScene s;
  s.holes.push_back({{-1, 0.20, 0.97}, {2, 0.26, 1.03}});    // the knob, 6 cm
  s.holes.push_back({{-1, 0.25, 0.998}, {2, 2.0, 1.003}});  // the line, off the image
  const auto cloud = s.cloud();
  DetectorParams p;
  p.hole_split_thin_m = 0.02;
  const DoorPlane plane = door_plane_of(s, cloud, p);
  cv::Mat labels;
  const ImageView view{&cloud, s.k, s.X_BC};
  const auto holes = find_specular_handles(view, {plane}, p, labels);
  ASSERT_EQ(holes.size(), 1u);
  EXPECT_NEAR(holes[0].p_BG_centroid.z(), 1.0, 0.01);
  EXPECT_NEAR(holes[0].p_BG_centroid.y(), 0.23 * 0.94, 0.015);  // on the knob, not on the line
  EXPECT_LT(holes[0].extent_m.x(), 0.08);
  EXPECT_TRUE(find_specular_handles(view, {plane}, DetectorParams{}, labels).empty());
  // A line alone is no hole, cut or not.
  SyntheticScene line;
  line.holes.push_back(s.holes[1]);
  const auto line_cloud = line.cloud();
  EXPECT_TRUE(find_specular_handles(ImageView{&line_cloud, line.k, line.X_BC}, {plane}, p, labels).empty());
}

// A brushed-metal leaf drops a fifth of its pixels at random (the sensor model's brushed dropout
// at a slant). In 8-connected regions that speckle joins a chrome knob's 6 cm hole to its
// neighbours, and clumps of it are holes of their own (dev2's `gen_0300220`: 200 candidates a
// view). Opened with a 3 px square (speckle_open_px), the speckle goes and the hole is the knob's.
TEST(NoReturns, ASpeckledLeafKeepsAKnobsHoleTheKnobsSize) {
  SyntheticScene s;
  s.holes.push_back({{-1, 0.20, 0.97}, {2, 0.26, 1.03}});  // the knob, 6 cm
  auto cloud = s.cloud();
  std::mt19937 rng(7);
  std::bernoulli_distribution speckle(0.2);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  for (auto& pt : cloud.points) {
    if (speckle(rng)) pt.x = pt.y = pt.z = nan;
  }
  DetectorParams p;
  const DoorPlane plane = door_plane_of(s, cloud, p);
  const ImageView view{&cloud, s.k, s.X_BC};
  DetectorParams opened = p;
  opened.speckle_open_px = 3;
  const NoReturns raw = no_returns(view, p), clean = no_returns(view, opened);
  EXPECT_GT(raw.count, 1000);
  EXPECT_LT(clean.count, 10);
  // Every pixel of the knob's hole is still without returns.
  const auto centre = view.pixel_of(Eigen::Vector3d(1.0, 0.23, 1.0));
  ASSERT_TRUE(centre);
  const cv::Rect knob(static_cast<int>(centre->x()) - 8, static_cast<int>(centre->y()) - 8, 17, 17);
  EXPECT_EQ(cv::countNonZero(clean.mask(knob)), knob.area());
  cv::Mat labels;
  const auto holes = find_specular_handles(view, {plane}, opened, labels);
  ASSERT_EQ(holes.size(), 1u);
  EXPECT_NEAR(holes[0].extent_m.x(), 0.06, 0.01);
  EXPECT_NEAR(holes[0].extent_m.y(), 0.06, 0.01);
  EXPECT_NEAR(holes[0].p_BG_centroid.y(), 0.23 * 0.94, 0.01);
  // Without the opening, clumps of speckle are holes of their own (31 here), and the knob's takes
  // in the speckle around it.
  const auto raw_holes = find_specular_handles(view, {plane}, p, labels);
  EXPECT_GT(raw_holes.size(), 10u);
  double knob_raw = 0;
  for (const HoleCluster& h : raw_holes) {
    if ((h.p_BG_centroid - holes[0].p_BG_centroid).norm() < 0.02) knob_raw = h.extent_m.maxCoeff();
  }
  EXPECT_GT(knob_raw, holes[0].extent_m.maxCoeff() + 0.005);
}

// A chrome push plate beside a lever drops out as a wide region without returns on the door. It
// is door the sensor cannot see, not the lever's shadow: with shadow_fill_width_m the shadow
// image paints it black; a knob-sized hole stays white; off, nothing changes.
TEST(ReflectivePatches, AWidePlateIsDoorAKnobsHoleIsNot) {
  SyntheticScene s = lever_scene();
  s.holes.push_back({{-1, -0.26, 1.05}, {2, -0.02, 1.30}});  // the plate above the lever, 24 x 25 cm
  s.holes.push_back({{-1, 0.30, 0.97}, {2, 0.36, 1.03}});  // a knob's hole, 6 cm
  const auto cloud = s.cloud();
  DetectorParams p;
  p.shadow_fill_width_m = 0.10;
  const DoorPlane plane = door_plane_of(s, cloud, p);
  const ImageView view{&cloud, s.k, s.X_BC};
  cv::Mat labels;
  find_specular_handles(view, {plane}, p, labels);
  const cv::Mat patches = reflective_patches(view, labels, p);
  auto pixel = [&](double y, double z) {
    const auto px = view.pixel_of(Eigen::Vector3d(1.0, y, z));
    return patches.at<unsigned char>(static_cast<int>(px->y()), static_cast<int>(px->x()));
  };
  EXPECT_EQ(pixel(-0.14, 1.17), 255);  // the plate's middle
  EXPECT_EQ(pixel(-0.03, 1.06), 255);  // … and its corner: the square fits there too
  EXPECT_EQ(pixel(0.33, 1.0), 0);     // the knob's hole
  EXPECT_EQ(pixel(-0.5, 1.0), 0);     // door
  DetectorParams off = p;
  off.shadow_fill_width_m = 0.0;
  EXPECT_EQ(cv::countNonZero(reflective_patches(view, labels, off)), 0);
  // The lever's shadow image, with and without.
  auto lever_image = [&](const DetectorParams& q) {
    const Detection d = HandleDetector(q).detect(cloud, s.X_BC, s.k);
    for (const Candidate& c : d.candidates) {
      if (c.kind == CandidateKind::kSolid) return c.shadow_image;
    }
    return cv::Mat();
  };
  const cv::Mat filled = lever_image(p), plain = lever_image(off);
  ASSERT_FALSE(filled.empty());
  ASSERT_FALSE(plain.empty());
  EXPECT_EQ(filled.at<unsigned char>(75, 75), 255);  // the lever's grip is still removed
  const int white_filled = cv::countNonZero(filled), white_plain = cv::countNonZero(plain);
  // The plate covers the window's top 5–18.75 cm above the lever, about 55 x 95 px.
  EXPECT_GT(white_plain - white_filled, 3000) << white_plain << " " << white_filled;
}

TEST(Detector, WholePipelineOnASyntheticDoor) {
  const SyntheticScene s = lever_scene();
  const auto cloud = s.cloud();
  const Detection d = HandleDetector().detect(cloud, s.X_BC);  // intrinsics estimated from the cloud
  ASSERT_TRUE(d.plane.found);
  ASSERT_EQ(d.candidates.size(), 1u);
  const Candidate& c = d.candidates[0];
  EXPECT_EQ(c.kind, CandidateKind::kSolid);
  EXPECT_NEAR(c.p_BG.y(), -0.135, 0.01);
  // The door ends 8 cm right of the grip, where a wall 2 cm nearer begins: the handle is on the right.
  EXPECT_EQ(c.side, HandleSide::kRight);
  // … and that edge is what the door-context check measures: 14.5 cm from the grip's centre (y −0.135
  // to the wall at −0.28), found on a 1 cm grid.
  EXPECT_NEAR(c.edge_distance_m, 0.145, 0.011);
  EXPECT_FALSE(c.pixel_box.empty());
  // Shadow image: the removed grip is white, the door around it black.
  ASSERT_EQ(c.shadow_image.rows, 150);
  ASSERT_EQ(c.shadow_image.cols, 150);
  EXPECT_EQ(c.shadow_image.at<unsigned char>(75, 75), 255);
  EXPECT_EQ(c.shadow_image.at<unsigned char>(75 - 20, 75), 0);
  EXPECT_EQ(c.shadow_image.at<unsigned char>(75 + 20, 75), 0);
}

// A sign 2.5 cm off the door (a lever stands 4 cm or more off it): no handle's size, so it gets
// no images and the reason; the lever beside it is unchanged; with images_for_unclassified, it
// gets its images too (the dataset builder's setting).
TEST(Detector, CandidatesOfNoHandlesSizeGetNoImages) {
  SyntheticScene s = lever_scene();
  s.boxes.push_back({{0.975, 0.05, 0.90}, {1.0, 0.15, 0.98}});
  const auto cloud = s.cloud();
  const Detection d = HandleDetector().detect(cloud, s.X_BC, s.k);
  ASSERT_EQ(d.candidates.size(), 2u);
  int lever = -1, sign = -1;
  for (int i = 0; i < 2; ++i) (d.candidates[i].p_BG.y() < 0 ? lever : sign) = i;
  ASSERT_GE(lever, 0);
  ASSERT_GE(sign, 0);
  EXPECT_TRUE(d.candidates[lever].implausible.empty());
  EXPECT_FALSE(d.candidates[lever].shadow_image.empty());
  EXPECT_NE(d.candidates[sign].implausible.find("off the door"), std::string::npos) << d.candidates[sign].implausible;
  EXPECT_TRUE(d.candidates[sign].shadow_image.empty());
  DetectorParams all;
  all.images_for_unclassified = true;
  const Detection e = HandleDetector(all).detect(cloud, s.X_BC, s.k);
  ASSERT_EQ(e.candidates.size(), 2u);
  EXPECT_FALSE(e.candidates[sign].implausible.empty());
  EXPECT_FALSE(e.candidates[sign].shadow_image.empty());
  DetectorParams off;
  off.geometry_gate = false;
  const Detection f = HandleDetector(off).detect(cloud, s.X_BC, s.k);
  EXPECT_TRUE(f.candidates[sign].implausible.empty());
  EXPECT_FALSE(f.candidates[sign].shadow_image.empty());
}

// A reflective mail slot just under a knob (dev2's gen_0300305: the knob was lost in all 10 views).
// The slot's hole is bigger than the knob's box and touches its margin, but its centroid is 10 cm
// away: another object, so both are candidates. A hole that close to a small solid part (the
// highlight of a reflective lever, its hole joined under it) still takes its place.
TEST(Detector, ABigHoleBesideAKnobDoesNotTakeItsPlace) {
  SyntheticScene s;
  s.boxes.push_back({{0.94, 0.10, 0.99}, {1.0, 0.15, 1.04}});  // the knob, 6 cm off the door
  s.holes.push_back({{-1, 0.05, 0.86}, {2, 0.30, 0.988}});     // the slot, 2 mm under it
  const auto cloud = s.cloud();
  const Detection d = HandleDetector().detect(cloud, s.X_BC, s.k);
  ASSERT_EQ(d.candidates.size(), 2u);
  int knob = -1, slot = -1;
  for (int i = 0; i < 2; ++i) (d.candidates[i].kind == CandidateKind::kSolid ? knob : slot) = i;
  ASSERT_GE(knob, 0);
  ASSERT_GE(slot, 0);
  EXPECT_NEAR(d.candidates[knob].p_BG.y(), 0.125, 0.01);
  EXPECT_NEAR(d.candidates[knob].p_BG.z(), 1.015, 0.01);
  EXPECT_NEAR(d.candidates[slot].extent_m.x(), 0.25, 0.02);

  SyntheticScene lever;
  lever.boxes.push_back({{0.97, -0.16, 1.005}, {1.0, -0.11, 1.025}});  // the highlight, 3 cm off
  lever.holes.push_back({{-1, -0.20, 0.975}, {2, -0.07, 1.004}});       // the rest, just under it
  const auto lever_cloud = lever.cloud();
  const Detection e = HandleDetector().detect(lever_cloud, lever.X_BC, lever.k);
  ASSERT_EQ(e.candidates.size(), 1u);
  EXPECT_EQ(e.candidates[0].kind, CandidateKind::kSpecular);
  EXPECT_NEAR(e.candidates[0].extent_m.x(), 0.13, 0.02);
}

// A wall handrail runs out of view: the image edge cuts it to a lever's length, so its measured
// size says nothing, and the geometry check does not pass it; the lever beside it is unchanged.
TEST(Detector, ACandidateCutByTheImageBorderHasNoKnownSize) {
  SyntheticScene s = lever_scene();
  s.boxes.push_back({{0.94, 0.30, 0.99}, {1.0, 1.0, 1.01}});  // y 0.30 … 1.0; the image ends near 0.52
  const auto cloud = s.cloud();
  const Detection d = HandleDetector().detect(cloud, s.X_BC, s.k);
  ASSERT_EQ(d.candidates.size(), 2u);
  int lever = -1, rail = -1;
  for (int i = 0; i < 2; ++i) (d.candidates[i].p_BG.y() < 0 ? lever : rail) = i;
  ASSERT_GE(lever, 0);
  ASSERT_GE(rail, 0);
  EXPECT_FALSE(d.candidates[lever].cut_by_image_border);
  EXPECT_TRUE(d.candidates[lever].implausible.empty()) << d.candidates[lever].implausible;
  EXPECT_TRUE(d.candidates[rail].cut_by_image_border);
  EXPECT_LE(d.candidates[rail].pixel_box.x, 2);
  EXPECT_GT(d.candidates[rail].extent_m.x(), 0.15);  // a bar's length, if it were all there
  EXPECT_NE(d.candidates[rail].implausible.find("cut by the image border"), std::string::npos)
      << d.candidates[rail].implausible;
  DetectorParams off;
  off.border_gate = false;
  const Detection e = HandleDetector(off).detect(cloud, s.X_BC, s.k);
  ASSERT_EQ(e.candidates.size(), 2u);
  EXPECT_TRUE(e.candidates[rail].cut_by_image_border);
  EXPECT_TRUE(e.candidates[rail].implausible.empty()) << e.candidates[rail].implausible;
}

// A 30 cm bar in the middle of a leaf, no door edge within 40 cm: neither a small fixture 4 cm past
// its end (a post's fringe is as small) nor a column of speckle dropouts 22 cm from its centre (a
// dark leaf's, which Canny outlines and the Hough transform chains) is a door edge, so the bar gets
// no side and the door-context check would make it "unsure" (session 16: dev's towel bars).
TEST(Detector, SmallThingsBesideABarAreNoDoorEdge) {
  const auto bar_of = [](const Detection& d) -> const Candidate* {
    const Candidate* widest = nullptr;
    for (const Candidate& c : d.candidates)
      if (c.kind == CandidateKind::kSolid && (!widest || c.extent_m.x() > widest->extent_m.x())) widest = &c;
    return widest;
  };
  SyntheticScene s;
  s.boxes.push_back({{0.94, -0.15, 0.99}, {1.0, 0.15, 1.01}});
  {
    const Detection d = HandleDetector().detect(s.cloud(), s.X_BC, s.k);
    ASSERT_NE(bar_of(d), nullptr);
    EXPECT_NEAR(bar_of(d)->extent_m.x(), 0.30, 0.02);
    EXPECT_EQ(bar_of(d)->side, HandleSide::kUnknown);
  }
  SyntheticScene fixture = s;
  fixture.boxes.push_back({{0.975, 0.19, 0.985}, {1.0, 0.22, 1.015}});  // 3 × 3 cm, 2.5 cm off the door
  {
    const Detection d = HandleDetector().detect(fixture.cloud(), fixture.X_BC, fixture.k);
    ASSERT_NE(bar_of(d), nullptr);
    EXPECT_EQ(bar_of(d)->side, HandleSide::kUnknown) << bar_of(d)->edge_distance_m;
    EXPECT_TRUE(std::isnan(bar_of(d)->edge_distance_m));
  }
  SyntheticScene speckle = s;
  for (double z = 0.80; z < 1.20; z += 0.01) speckle.holes.push_back({{-1, 0.22, z}, {2, 0.225, z + 0.005}});
  {
    const Detection d = HandleDetector().detect(speckle.cloud(), speckle.X_BC, speckle.k);
    ASSERT_NE(bar_of(d), nullptr);
    EXPECT_EQ(bar_of(d)->side, HandleSide::kUnknown) << bar_of(d)->edge_distance_m;
  }
  // A real edge is still found: the wall 2 cm nearer from 25 cm right of the bar's centre.
  SyntheticScene edge = s;
  edge.edge_y = -0.25;
  const Detection d = HandleDetector().detect(edge.cloud(), edge.X_BC, edge.k);
  ASSERT_NE(bar_of(d), nullptr);
  EXPECT_EQ(bar_of(d)->side, HandleSide::kRight);
  EXPECT_NEAR(bar_of(d)->edge_distance_m, 0.25, 0.011);
}

TEST(Detector, MirroredDoorGivesTheOtherSide) {
  SyntheticScene s;
  s.boxes.push_back({{0.94, 0.07, 0.99}, {1.0, 0.20, 1.01}});
  // Door on y <= 0.28 this time: the wall is on the camera's left.
  s.edge_y = -10;
  SyntheticScene mirrored = s;
  const auto cloud = [&] {
    auto c = s.cloud();
    // Bring the wall in on the left (y > 0.28 in B): re-create the points there 2 cm nearer.
    for (int v = 0; v < s.k.height; ++v)
      for (int u = 0; u < s.k.width; ++u) {
        auto& pt = c.at(u, v);
        const Eigen::Vector3d b = s.X_BC * Eigen::Vector3d(pt.x, pt.y, pt.z);
        if (b.y() > 0.28 && b.x() > 0.99) {
          const Eigen::Vector3d n = s.X_BC.inverse() * (b * ((0.98 - 0) / b.x()) + Eigen::Vector3d(0, 0, 1.0 - (0.98 / b.x())));
          pt.x = static_cast<float>(n.x());
          pt.y = static_cast<float>(n.y());
          pt.z = static_cast<float>(n.z());
        }
      }
    return c;
  }();
  const Detection d = HandleDetector().detect(cloud, s.X_BC, s.k);
  ASSERT_EQ(d.candidates.size(), 1u);
  EXPECT_EQ(d.candidates[0].side, HandleSide::kLeft);
}

TEST(Detector, UnorganizedCloudSkipsSpecularAndSaysSo) {
  const SyntheticScene s = lever_scene();
  auto cloud = s.cloud();
  cloud.width = cloud.width * cloud.height;
  cloud.height = 1;
  const Detection d = HandleDetector().detect(cloud, s.X_BC);
  EXPECT_FALSE(d.organized);
  EXPECT_TRUE(d.specular_skipped);
  ASSERT_FALSE(d.notes.empty());
  EXPECT_NE(d.notes[0].find("unorganized"), std::string::npos);
  ASSERT_EQ(d.candidates.size(), 1u);  // the solid path still works
  EXPECT_TRUE(d.candidates[0].pixel_box.empty());
  EXPECT_EQ(d.candidates[0].shadow_image.at<unsigned char>(75, 75), 255);
  EXPECT_EQ(d.candidates[0].shadow_image.at<unsigned char>(30, 75), 0);
}

TEST(Detector, EmptyAndAllNaNCloudsGiveNoCandidates) {
  const SyntheticScene s;
  pcl::PointCloud<pcl::PointXYZRGBA> empty;
  EXPECT_TRUE(HandleDetector().detect(empty, s.X_BC).candidates.empty());
  pcl::PointCloud<pcl::PointXYZRGBA> nan_cloud(640, 480);
  for (auto& p : nan_cloud) p.x = p.y = p.z = std::numeric_limits<float>::quiet_NaN();
  const Detection d = HandleDetector().detect(nan_cloud, s.X_BC);
  EXPECT_TRUE(d.candidates.empty());
  EXPECT_FALSE(d.plane.found);
}

TEST(Detector, HeightBandIsChangeableAtRunTime) {
  const SyntheticScene s = lever_scene();
  const auto cloud = s.cloud();
  HandleDetector detector;
  EXPECT_EQ(detector.detect(cloud, s.X_BC).candidates.size(), 1u);
  detector.set_height_band(1.05, 1.4);  // the grip at 1.0 m is now outside
  EXPECT_TRUE(detector.detect(cloud, s.X_BC).candidates.empty());
}

TEST(Intrinsics, EstimatedFromAnOrganizedCloud) {
  const SyntheticScene s;
  const auto k = estimate_intrinsics(s.cloud());
  ASSERT_TRUE(k.has_value());
  EXPECT_NEAR(k->fx, s.k.fx, 0.05);
  EXPECT_NEAR(k->cx, s.k.cx, 0.05);
  EXPECT_NEAR(k->cy, s.k.cy, 0.05);
  pcl::PointCloud<pcl::PointXYZRGBA> scrambled = s.cloud();
  std::reverse(scrambled.points.begin(), scrambled.points.begin() + scrambled.size() / 2);
  EXPECT_FALSE(estimate_intrinsics(scrambled).has_value());
}

TEST(DetectorParams, YamlOverridesAndBadKeys) {
  const auto path = std::filesystem::temp_directory_path() / "doorsim_params.yaml";
  std::ofstream(path) << "min_height_m: 0.8\nplane_max_tilt_deg: 5\nextra_images: true\n";
  const DetectorParams p = load_detector_params(path);
  EXPECT_DOUBLE_EQ(p.min_height_m, 0.8);
  EXPECT_NEAR(p.plane_max_tilt_rad, 5 * M_PI / 180, 1e-12);
  EXPECT_TRUE(p.extra_images);
  std::ofstream(path) << "min_hieght_m: 0.8\n";
  EXPECT_THROW(load_detector_params(path), InputError);
  std::ofstream(path) << "min_height_m: 1.2\nmax_height_m: 1.0\n";
  EXPECT_THROW(load_detector_params(path), InputError);
  // The glint check's band must be a band.
  std::ofstream(path) << "knob_hole_min_glint_px: 2\nhole_glint_min_height_m: 0.05\n";
  const DetectorParams glint = load_detector_params(path);
  EXPECT_EQ(glint.knob_hole_min_glint_px, 2);
  EXPECT_DOUBLE_EQ(glint.hole_glint_min_height_m, 0.05);
  std::ofstream(path) << "hole_glint_min_height_m: 0.05\nhole_glint_max_height_m: 0.04\n";
  try {
    load_detector_params(path);
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("hole_glint_max_height_m"), std::string::npos) << e.what();
  }
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace doorsim::perception
