#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <thread>

#include "doorsim/core/input_error.h"
#include "doorsim/robot_model/base_pose.h"
#include "doorsim/scenes/catalog.h"
#include "doorsim/sim/frame_source.h"
#include "doorsim/sim/sensor_check.h"
#include "doorsim/sim/sensor_model.h"

namespace doorsim::sim {
namespace {

bool same_depth(const cv::Mat& a, const cv::Mat& b) {
  if (a.size() != b.size()) return false;
  for (int r = 0; r < a.rows; ++r)
    for (int c = 0; c < a.cols; ++c) {
      const float x = a.at<float>(r, c), y = b.at<float>(r, c);
      if (!((std::isnan(x) && std::isnan(y)) || x == y)) return false;
    }
  return true;
}

struct Fixture {
  std::shared_ptr<const SceneModel> scene;
  std::shared_ptr<const robot_model::ReemModel> robot;
  ViewRequest view;
  explicit Fixture(const std::string& name) {
    scene = SceneModel::compile(scenes::build_scene(scenes::load_catalog_scene(name)),
                                robot_model::CameraIntrinsics::xtion());
    robot = std::make_shared<robot_model::ReemModel>(robot_model::ReemModel::load_default());
    view.X_WB = robot_model::base_pose({1.0, 0.1, 0.2});
    view.aim = HeadAim::kLookAtHandle;
  }
};

TEST(SensorModel, IdealEqualsThePlainRenderExactly) {
  Fixture fx("oak_lever_chrome");
  FrameSource source(fx.scene, fx.robot, load_sensor_profile("ideal"));
  const Frame f = source.render(fx.view);
  Renderer plain(fx.scene);
  const RenderImages img = plain.render(f.X_WC, false);
  EXPECT_TRUE(same_depth(f.depth_m, img.depth_m));
  EXPECT_TRUE(same_depth(f.depth_m, f.ideal_depth_m));
  // And applying the ideal profile's model explicitly changes nothing either.
  SensorModel ideal_model(load_sensor_profile("ideal"));
  const SensorOutput out = ideal_model.apply(img, f.X_WC, plain, 99);
  EXPECT_TRUE(same_depth(out.depth_m, img.depth_m));
}

TEST(SensorModel, SameSeedIdenticalDifferentSeedsDiffer) {
  Fixture fx("walnut_knob_chrome");
  FrameSource a(fx.scene, fx.robot, load_sensor_profile("xtion"));
  FrameSource b(fx.scene, fx.robot, load_sensor_profile("xtion"));
  fx.view.sensor_seed = 5;
  const Frame f1 = a.render(fx.view);
  const Frame f2 = b.render(fx.view);
  EXPECT_TRUE(same_depth(f1.depth_m, f2.depth_m));
  EXPECT_EQ(cv::norm(f1.dropout, f2.dropout, cv::NORM_INF), 0.0);
  fx.view.sensor_seed = 6;
  const Frame f3 = a.render(fx.view);
  EXPECT_FALSE(same_depth(f1.depth_m, f3.depth_m));
  // Noise never moves the truth.
  EXPECT_TRUE(same_depth(f1.ideal_depth_m, f3.ideal_depth_m));
}

TEST(SensorModel, DeterministicAcrossThreads) {
  Fixture fx("hotel_lever_chrome");
  fx.view.sensor_seed = 42;
  Frame serial = FrameSource(fx.scene, fx.robot, load_sensor_profile("xtion")).render(fx.view);
  Frame t1, t2;
  std::thread a([&] { t1 = FrameSource(fx.scene, fx.robot, load_sensor_profile("xtion")).render(fx.view); });
  std::thread b([&] { t2 = FrameSource(fx.scene, fx.robot, load_sensor_profile("xtion")).render(fx.view); });
  a.join();
  b.join();
  EXPECT_TRUE(same_depth(serial.depth_m, t1.depth_m));
  EXPECT_TRUE(same_depth(serial.depth_m, t2.depth_m));
}

TEST(SensorModel, ChromeHandleLeavesAHoleMatteHandleDoesNot) {
  for (const auto& [scene, chrome] : std::vector<std::pair<std::string, bool>>{{"oak_lever_chrome", true},
                                                                                {"oak_lever_matte", false}}) {
    Fixture fx(scene);
    const Frame f = FrameSource(fx.scene, fx.robot, load_sensor_profile("xtion")).render(fx.view);
    int handle = 0, returned = 0;
    for (int r = 0; r < f.labels.rows; ++r)
      for (int c = 0; c < f.labels.cols; ++c) {
        if (!scenes::is_handle(static_cast<scenes::SemanticClass>(f.labels.at<unsigned char>(r, c)))) continue;
        ++handle;
        const float zs = f.depth_m.at<float>(r, c), zi = f.ideal_depth_m.at<float>(r, c);
        returned += (std::isfinite(zs) && std::abs(zs - zi) < 0.02f) ? 1 : 0;
      }
    ASSERT_GT(handle, 200) << scene;
    if (chrome) {
      EXPECT_LT(returned, handle / 4) << scene;
    } else {
      EXPECT_GT(returned, handle * 3 / 4) << scene;
    }
  }
}

TEST(SensorModel, ThinPartsVanish) {
  // A 1 px wide part (a thin sign edge-on is too hard to set up; use geom ids directly).
  Fixture fx("wall_plain");
  Renderer renderer(fx.scene);
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() << 0, 0, -1, 1, 0, 0, 0, -1, 0;
  X.translation() = Eigen::Vector3d(1.5, 0, 1.5);
  RenderImages img = renderer.render(X, false);
  const int wall = img.geom_id.at<int>(240, 320);
  // Paint a one-pixel line and a three-pixel bar of "another geom" (the floor's id) on the wall.
  int other = -1;
  for (int id = 0; id < fx.scene->geom_count(); ++id) {
    if (fx.scene->geom_class(id) == scenes::SemanticClass::kFloor) other = id;
  }
  ASSERT_GE(other, 0);
  ASSERT_NE(other, wall);
  for (int r = 100; r < 200; ++r) {
    img.geom_id.at<int>(r, 300) = other;
    for (int c = 400; c < 403; ++c) img.geom_id.at<int>(r, c) = other;
  }
  SensorProfile p = load_sensor_profile("ideal");
  p.thin = true;
  p.min_size_px = 2;
  SensorModel model(p);
    const SensorOutput out = model.apply(img, X, renderer, 1);
  EXPECT_EQ(out.dropout.at<unsigned char>(150, 300), static_cast<unsigned char>(Dropout::kThin));
  EXPECT_EQ(out.dropout.at<unsigned char>(150, 401), static_cast<unsigned char>(Dropout::kReturn));
  EXPECT_EQ(out.dropout.at<unsigned char>(150, 250), static_cast<unsigned char>(Dropout::kReturn));
}

TEST(SensorModel, RangeLimits) {
  Fixture fx("wall_plain");
  Renderer renderer(fx.scene);
  SensorProfile p = load_sensor_profile("ideal");
  p.range = true;
  p.min_range_m = 0.5;
  p.max_range_m = 3.5;
  for (const auto& [d, expect_return] : std::vector<std::pair<double, bool>>{{0.4, false}, {1.0, true}, {3.8, false}}) {
    Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
    X.linear() << 0, 0, -1, 1, 0, 0, 0, -1, 0;
    X.translation() = Eigen::Vector3d(d, 0, 1.5);
    const RenderImages img = renderer.render(X, false);
    SensorModel model(p);
    const SensorOutput out = model.apply(img, X, renderer, 1);
    EXPECT_EQ(std::isfinite(out.depth_m.at<float>(240, 320)), expect_return) << d;
  }
}

TEST(SensorProfile, ShippedProfilesAndBadFiles) {
  const SensorProfile x = load_sensor_profile("xtion");
  EXPECT_TRUE(x.projector_shadow && x.specular && x.grazing && x.thin && x.axial_noise && x.lateral_noise &&
              x.quantization && x.range);
  EXPECT_NEAR(x.baseline_m, 0.075, 1e-12);
  EXPECT_NEAR(x.depth_step(1.0, 577.3), 0.00289, 2e-5);  // DESIGN.md: about 3 mm at 1 m
  EXPECT_NEAR(x.depth_step(3.0, 580.0), 0.0259, 3e-4);   // and 2.6 cm at 3 m for f = 580
  EXPECT_NEAR(x.sigma_z(1.0, 0.0), 0.0012 + 0.0019 * 0.36, 1e-12);
  EXPECT_GT(x.sigma_z(1.0, 1.3), x.sigma_z(1.0, 0.5));
  EXPECT_THROW(load_sensor_profile("no_such_profile"), InputError);
  const auto path = std::filesystem::temp_directory_path() / "doorsim_bad_profile.yaml";
  std::ofstream(path) << "name: bad\nrange: {enabled: true, min_m: 2.0, max_m: 1.0}\n";
  EXPECT_THROW(load_sensor_profile(path.string()), InputError);
  std::ofstream(path) << "name: bad\nshadows: {enabled: true}\n";
  try {
    load_sensor_profile(path.string());
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("shadows"), std::string::npos);
  }
  std::ofstream(path) << "name: bad\ngrazing: {max_angle_deg: 120}\n";
  EXPECT_THROW(load_sensor_profile(path.string()), InputError);
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace doorsim::sim

namespace doorsim::sim {
namespace {

// Camera optical frame at p_W looking horizontally along `forward`.
Eigen::Isometry3d looking(const Eigen::Vector3d& p_W, const Eigen::Vector3d& forward) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  const Eigen::Vector3d z = forward.normalized(), y(0, 0, -1);
  X.linear().col(0) = y.cross(z);
  X.linear().col(1) = y;
  X.linear().col(2) = z;
  X.translation() = p_W;
  return X;
}

scenes::SceneBuild wall_with(const std::string& wall_material) {
  return scenes::build_scene(scenes::parse_scene_spec(
      "family: calibration\nwall: {width: 10, height: 5, material: " + wall_material + "}\n", "test wall"));
}

// A 1 m pane of glass at x = pane_x (facing +x), 1.5 m up.
void add_pane(scenes::SceneBuild& b, double pane_x) {
  scenes::GeomSpec g;
  g.name = "glass_pane";
  g.shape = scenes::GeomShape::kBox;
  g.size = {0.004, 0.5, 0.5};
  g.X_WG.translation() = Eigen::Vector3d(pane_x, 0.0, 1.5);
  g.rgba = {0.7, 0.8, 0.85, 1};
  g.material = scenes::Material::kGlass;
  g.cls = scenes::SemanticClass::kDoor;
  b.geoms.push_back(g);
  b.truth.geoms.push_back({g.name, g.cls, g.material, -1});
}

// Glass: the pane is in the ideal render (labels, ideal depth) but the sensor returns the wall
// behind it; a pane with nothing behind returns nothing (Dropout::kGlass).
TEST(SensorModel, GlassReturnsWhatIsBehindThePaneOrNothing) {
  scenes::SceneBuild b = wall_with("matte");
  add_pane(b, 0.5);
  const auto scene = SceneModel::compile(b, robot_model::CameraIntrinsics::xtion());
  Renderer renderer(scene);
  const Eigen::Isometry3d X = looking({1.5, 0, 1.5}, {-1, 0, 0});
  const RenderImages img = renderer.render(X, false);
  const int pane_id = img.geom_id.at<int>(240, 320);
  ASSERT_EQ(scene->geom_material(pane_id), scenes::Material::kGlass);
  EXPECT_NEAR(img.depth_m.at<float>(240, 320), 1.5 - 0.504, 0.002);  // the ideal render sees the pane
  SensorModel model(load_sensor_profile("xtion"));
  const SensorOutput out = model.apply(img, X, renderer, 3);
  int n = 0, wall = 0;
  for (int v = 200; v < 280; ++v)
    for (int u = 280; u < 360; ++u) {
      ++n;
      const float z = out.depth_m.at<float>(v, u);
      wall += std::isfinite(z) && std::abs(z - 1.5f) < 0.03f ? 1 : 0;
    }
  EXPECT_GT(wall, n * 95 / 100);
  // The same pane seen with nothing behind it (looking away from the wall, level).
  scenes::SceneBuild b2 = wall_with("matte");
  add_pane(b2, 1.5);
  const auto scene2 = SceneModel::compile(b2, robot_model::CameraIntrinsics::xtion());
  Renderer r2(scene2);
  const Eigen::Isometry3d X2 = looking({0.5, 0, 1.5}, {1, 0, 0});
  const RenderImages img2 = r2.render(X2, false);
  ASSERT_EQ(scene2->geom_material(img2.geom_id.at<int>(240, 320)), scenes::Material::kGlass);
  SensorModel model2(load_sensor_profile("xtion"));
  const SensorOutput out2 = model2.apply(img2, X2, r2, 3);
  EXPECT_FALSE(std::isfinite(out2.depth_m.at<float>(240, 320)));
  EXPECT_EQ(out2.dropout.at<unsigned char>(240, 320), static_cast<unsigned char>(Dropout::kGlass));
  // Deterministic with glass too.
  SensorModel again(load_sensor_profile("xtion"));
  const SensorOutput o1 = again.apply(img, X, renderer, 3);
  EXPECT_TRUE(same_depth(o1.depth_m, out.depth_m));
}

double return_fraction(const std::string& material, double distance_m, double incidence_deg) {
  const auto scene = SceneModel::compile(wall_with(material), robot_model::CameraIntrinsics::xtion());
  Renderer renderer(scene);
  const double a = incidence_deg * M_PI / 180.0;
  const Eigen::Vector3d forward(-std::cos(a), std::sin(a), 0.0);
  const Eigen::Vector3d hit(0.0, 0.0, 1.5);
  const Eigen::Isometry3d X = looking(hit - distance_m * forward, forward);
  const RenderImages img = renderer.render(X, false);
  SensorModel model(load_sensor_profile("xtion"));
  const SensorOutput out = model.apply(img, X, renderer, 5);
  int n = 0, returned = 0;
  for (int v = 220; v < 260; ++v)
    for (int u = 300; u < 340; ++u) {
      ++n;
      returned += std::isfinite(out.depth_m.at<float>(v, u)) ? 1 : 0;
    }
  return static_cast<double>(returned) / n;
}

// Dark surfaces: as bright as matte up close and head-on, but the signal falls with distance and
// obliquity, so at 3 m, or at 70° from 1.5 m, they return much less than a matte wall.
TEST(SensorModel, DarkSurfacesDropOutAtDistanceAndGrazing) {
  EXPECT_GT(return_fraction("dark", 1.0, 0.0), 0.99);
  EXPECT_GT(return_fraction("matte", 3.0, 0.0), 0.99);
  EXPECT_LT(return_fraction("dark", 3.0, 0.0), 0.05);
  EXPECT_GT(return_fraction("matte", 1.5, 70.0), 0.95);
  EXPECT_LT(return_fraction("dark", 1.5, 70.0), 0.3);
}

}  // namespace
}  // namespace doorsim::sim

namespace doorsim::sim {
namespace {

// The RealSense D435 profile: active stereo, σz = 0.08 px · z² / (383 px · 50 mm), published range.
TEST(StereoProfile, RealSenseD435Parameters) {
  const SensorProfile p = load_sensor_profile("realsense_d435");
  EXPECT_TRUE(p.stereo);
  EXPECT_FALSE(p.projector_shadow);
  EXPECT_NEAR(p.baseline_m, 0.050, 1e-12);
  EXPECT_NEAR(p.stereo_focal_px, 383.0, 1e-12);
  EXPECT_NEAR(p.sigma_z(1.0, 0.0), 0.08 / (383.0 * 0.05), 1e-9);    // 4.2 mm at 1 m
  EXPECT_NEAR(p.sigma_z(2.0, 0.0), 4 * 0.08 / (383.0 * 0.05), 1e-9);  // 16.7 mm at 2 m: z², not a + b(z − z0)²
  EXPECT_NEAR(p.sigma_z(2.0, 0.0) / 2.0, 0.0084, 1e-4);               // inside the datasheet's 2% at 2 m
  // The disparity step uses the D435's own focal length, whatever the render's is.
  EXPECT_NEAR(p.depth_step(2.0, 577.3), 4.0 / (32 * 383.0 * 0.05), 1e-9);
  EXPECT_NEAR(p.min_range_m, 0.28, 1e-12);
  EXPECT_NEAR(p.max_range_m, 10.0, 1e-12);
  // Stereo and a projector shadow, or a structured-light σz beside stereo's, contradict each other.
  const auto path = std::filesystem::temp_directory_path() / "doorsim_bad_stereo.yaml";
  std::ofstream(path) << "name: bad\nprojector_shadow: {enabled: true, baseline_m: 0.05}\n"
                         "stereo: {enabled: true, baseline_m: 0.05, focal_px: 383, subpixel_rms_px: 0.08}\n";
  EXPECT_THROW(load_sensor_profile(path.string()), InputError);
  std::ofstream(path) << "name: bad\naxial_noise: {enabled: true, a_m: 0.001}\n"
                         "stereo: {enabled: true, baseline_m: 0.05, focal_px: 383, subpixel_rms_px: 0.08}\n";
  try {
    load_sensor_profile(path.string());
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("a_m"), std::string::npos) << e.what();
  }
  std::filesystem::remove(path);
}

// Occlusion from the right imager (left-imager-referenced depth): the wall just left of a near
// box is hidden from the right imager, so it returns nothing (f·b·(1/z_fg − 1/z_bg) px), the
// right side does not; and the image's leftmost f·b/z columns, outside the right imager's field,
// return nothing, where the structured-light xtion (whose projector lights a wider field) returns.
TEST(StereoProfile, RightImagerOcclusionOnTheLeftAndTheLeftEdgeBand) {
  scenes::SceneBuild b = wall_with("matte");
  scenes::GeomSpec box;
  box.name = "near_box";
  box.shape = scenes::GeomShape::kBox;
  box.size = {0.1, 0.15, 0.15};
  box.X_WG.translation() = Eigen::Vector3d(0.4, 0.0, 1.5);  // front face at 0.5 m from the wall: z_fg 1.0
  box.rgba = {0.8, 0.3, 0.3, 1};
  box.cls = scenes::SemanticClass::kWall;
  b.geoms.push_back(box);
  b.truth.geoms.push_back({box.name, box.cls, box.material, -1});
  const auto scene = SceneModel::compile(b, robot_model::CameraIntrinsics::xtion());
  Renderer renderer(scene);
  const Eigen::Isometry3d X = looking({1.5, 0, 1.5}, {-1, 0, 0});
  const RenderImages img = renderer.render(X, false);
  SensorProfile p = load_sensor_profile("realsense_d435");
  p.lateral_noise = false;  // sharp borders, so the bands can be counted exactly
  SensorModel model(p);
  const SensorOutput out = model.apply(img, X, renderer, 11);
  const auto k = robot_model::CameraIntrinsics::xtion();
  const int v = static_cast<int>(k.cy);
  int first = -1, last = -1;  // the box's columns on the middle row
  for (int u = 0; u < k.width; ++u) {
    if (std::abs(img.depth_m.at<float>(v, u) - 1.0f) < 0.01f) {
      if (first < 0) first = u;
      last = u;
    }
  }
  ASSERT_GT(first, 60);
  int left = 0, right = 0;
  for (int u = first - 40; u < first; ++u) left += std::isfinite(out.depth_m.at<float>(v, u)) ? 0 : 1;
  for (int u = last + 1; u <= last + 40; ++u) right += std::isfinite(out.depth_m.at<float>(v, u)) ? 0 : 1;
  const double expected = k.fx * 0.05 * (1.0 / 1.0 - 1.0 / 1.5);  // 9.6 px
  EXPECT_NEAR(left, expected, 1.0);
  EXPECT_EQ(right, 0);
  EXPECT_EQ(out.dropout.at<unsigned char>(v, first - 3), static_cast<unsigned char>(Dropout::kShadow));
  // The left edge band: f·b/z = 577 · 0.05 / 1.5 = 19 px of the wall.
  int band = 0;
  for (int u = 0; u < 60; ++u) band += std::isfinite(out.depth_m.at<float>(v + 100, u)) ? 0 : 1;
  EXPECT_NEAR(band, k.fx * 0.05 / 1.5, 1.0);
  SensorModel xtion(load_sensor_profile("xtion"));
  const SensorOutput xo = xtion.apply(img, X, renderer, 11);
  int xband = 0;
  for (int u = 0; u < 10; ++u) xband += std::isfinite(xo.depth_m.at<float>(v + 100, u)) ? 0 : 1;
  EXPECT_LE(xband, 2);
}

// The stereo depth error grows with z²: on a wall at 1 and 3 m the residual's σ is close to the
// profile's 4.2 and 37.6 mm (9×), where the xtion's grows from 1.9 to 9.6 mm.
TEST(StereoProfile, DepthErrorGrowsWithTheSquareOfDepth) {
  const auto scene = SceneModel::compile(wall_with("matte"), robot_model::CameraIntrinsics::xtion());
  Renderer renderer(scene);
  const SensorProfile p = load_sensor_profile("realsense_d435");
  std::vector<double> sd;
  for (double z : {1.0, 3.0}) {
    const Eigen::Isometry3d X = looking({z, 0, 1.5}, {-1, 0, 0});
    const RenderImages img = renderer.render(X, false);
    SensorModel model(p);
    const SensorOutput out = model.apply(img, X, renderer, 21);
    double sum = 0, sum2 = 0;
    int n = 0;
    for (int v = 140; v < 340; ++v)
      for (int u = 200; u < 440; ++u) {
        const float zs = out.depth_m.at<float>(v, u);
        if (!std::isfinite(zs)) continue;
        const double e = zs - img.depth_m.at<float>(v, u);
        sum += e, sum2 += e * e, ++n;
      }
    ASSERT_GT(n, 1000);
    sd.push_back(std::sqrt(sum2 / n - (sum / n) * (sum / n)));
  }
  EXPECT_NEAR(sd[0], p.sigma_z(1.0, 0.0), 0.2 * p.sigma_z(1.0, 0.0));
  EXPECT_NEAR(sd[1], p.sigma_z(3.0, 0.0), 0.2 * p.sigma_z(3.0, 0.0));
  EXPECT_GT(sd[1] / sd[0], 7.0);
}

}  // namespace
}  // namespace doorsim::sim
