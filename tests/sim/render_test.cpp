#include <gtest/gtest.h>
#include <mujoco/mujoco.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <cmath>
#include <map>
#include <set>
#include <thread>

#include "doorsim/robot_model/base_pose.h"
#include "doorsim/scenes/catalog.h"
#include "doorsim/scenes/fixture_kinds.h"
#include "doorsim/sim/frame_source.h"
#include "doorsim/sim/renderer.h"

namespace doorsim::sim {
namespace {

using robot_model::CameraIntrinsics;

std::shared_ptr<const SceneModel> compile_yaml(const std::string& yaml) {
  return SceneModel::compile(scenes::build_scene(scenes::parse_scene_spec(yaml, "test.yaml")),
                             CameraIntrinsics::xtion());
}

// Camera at (d, 0, 1.2) looking straight at the wall (along -x), x right, y down.
Eigen::Isometry3d facing_wall(double d) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear().col(0) = Eigen::Vector3d(0, 1, 0);
  X.linear().col(1) = Eigen::Vector3d(0, 0, -1);
  X.linear().col(2) = Eigen::Vector3d(-1, 0, 0);
  X.translation() = Eigen::Vector3d(d, 0, 1.5);
  return X;
}

TEST(Renderer, WallAtKnownDistanceWithinOneMillimetre) {
  auto scene = compile_yaml("family: t\nwall: {width: 10, height: 5}\n");
  Renderer renderer(scene);
  for (double d : {0.8, 2.0, 3.4}) {
    const RenderImages img = renderer.render(facing_wall(d), false);
    ASSERT_EQ(img.depth_m.cols, 640);
    ASSERT_EQ(img.depth_m.rows, 480);
    double worst = 0.0;
    for (int r = 0; r < img.depth_m.rows; ++r) {
      for (int c = 0; c < img.depth_m.cols; ++c) {
        const float z = img.depth_m.at<float>(r, c);
        ASSERT_TRUE(std::isfinite(z)) << r << "," << c;
        worst = std::max(worst, std::abs(z - d));
        ASSERT_EQ(scene->geom_class(img.geom_id.at<int>(r, c)), scenes::SemanticClass::kWall);
      }
    }
    EXPECT_LT(worst, 1e-3) << "at " << d << " m";
    RecordProperty("worst_error_at_" + std::to_string(static_cast<int>(d * 10)) + "dm_um", static_cast<int>(worst * 1e6));
  }
}

TEST(Renderer, ImageIsUprightAndNotMirrored) {
  // Camera tilted down over the floor edge: the floor must fill the bottom rows; a box on the
  // camera's right (+y in W here) must appear in the right half of the image.
  auto scene = compile_yaml(
      "family: t\nwall: {width: 10, height: 5}\n"
      "door: {width: 0.9, hinge_side: left}\nframe: {width: 0.07}\n");
  Renderer renderer(scene);
  Eigen::Isometry3d X = facing_wall(3.0);
  X.translation().z() = 1.0;
  const RenderImages img = renderer.render(X, false);
  // Bottom rows see the floor, top rows see the wall.
  EXPECT_EQ(scene->geom_class(img.geom_id.at<int>(479, 320)), scenes::SemanticClass::kFloor);
  EXPECT_EQ(scene->geom_class(img.geom_id.at<int>(0, 20)), scenes::SemanticClass::kWall);
  // The right jamb of the casing (+y in W, the camera's right) is right of the image centre.
  const auto& k = scene->intrinsics();
  const Eigen::Vector3d p_W(0.01, 0.453 + 0.035, 1.0);
  const Eigen::Vector3d p_C = X.inverse() * p_W;
  const auto uv = k.project(p_C);
  ASSERT_TRUE(uv);
  EXPECT_GT(uv->x(), 320);
  EXPECT_EQ(scene->geom_class(img.geom_id.at<int>(std::lround(uv->y()), std::lround(uv->x()))),
            scenes::SemanticClass::kFrame);
}

TEST(Renderer, DepthLabelsAndColourAgreeAtEdges) {
  auto scene = SceneModel::compile(scenes::build_scene(scenes::load_catalog_scene("oak_lever_matte")),
                                   CameraIntrinsics::xtion());
  Renderer renderer(scene);
  // Look at the door from 1.2 m, slightly above, so the sky (nothing) shows above the wall too.
  Eigen::Isometry3d X = facing_wall(1.2);
  X.translation() = Eigen::Vector3d(1.2, 0.3, 2.4);
  const RenderImages img = renderer.render(X, true);
  ASSERT_FALSE(img.bgr.empty());
  int hit = 0, miss = 0;
  for (int r = 0; r < 480; ++r) {
    for (int c = 0; c < 640; ++c) {
      const bool has_geom = img.geom_id.at<int>(r, c) >= 0;
      const bool has_depth = std::isfinite(img.depth_m.at<float>(r, c));
      const cv::Vec3b px = img.bgr.at<cv::Vec3b>(r, c);
      const bool has_colour = px[0] || px[1] || px[2];
      ASSERT_EQ(has_geom, has_depth) << r << "," << c;
      ASSERT_EQ(has_geom, has_colour) << r << "," << c;
      (has_geom ? hit : miss)++;
    }
  }
  EXPECT_GT(hit, 1000);
  EXPECT_GT(miss, 1000);  // the part of the view above the wall
}

TEST(FrameSource, GraspPointProjectsOntoItsHandle) {
  auto robot = std::make_shared<robot_model::ReemModel>(robot_model::ReemModel::load_default());
  for (const char* name : {"oak_lever_matte", "pine_knob_matte", "steel_pull_bar_matte"}) {
    SCOPED_TRACE(name);
    auto scene = SceneModel::compile(scenes::build_scene(scenes::load_catalog_scene(name)), CameraIntrinsics::xtion());
    FrameSource source(scene, robot);
    for (double yaw_deg : {-30.0, 0.0, 30.0}) {
      ViewRequest view;
      view.X_WB = robot_model::base_pose({1.0, 0.0, yaw_deg * M_PI / 180});
      view.aim = HeadAim::kLookAtHandle;
      const Frame f = source.render(view);
      ASSERT_EQ(f.truth->handles.size(), 1u);
      const auto& h = f.truth->handles[0];
      const auto uv = f.intrinsics.project(f.X_WC.inverse() * h.p_WG);
      ASSERT_TRUE(uv);
      // Look-at puts the grasp point at the image centre.
      EXPECT_NEAR(uv->x(), f.intrinsics.cx, 1.0);
      EXPECT_NEAR(uv->y(), f.intrinsics.cy, 1.0);
      const int u = static_cast<int>(std::lround(uv->x())), v = static_cast<int>(std::lround(uv->y()));
      const auto cls = static_cast<scenes::SemanticClass>(f.labels.at<unsigned char>(v, u));
      EXPECT_TRUE(scenes::is_handle(cls)) << scenes::to_string(cls);
      const int ti = scene->truth_index(f.geom_id.at<int>(v, u));
      ASSERT_GE(ti, 0);
      EXPECT_EQ(f.truth->geoms[ti].fixture_index, h.fixture_index);
      // The cloud point there is on the near surface of the handle, in front of the grasp point.
      const auto& p = f.cloud_C->at(u, v);
      const Eigen::Vector3d p_CG = f.X_WC.inverse() * h.p_WG;
      EXPECT_LT(p.z, p_CG.z());
      EXPECT_GT(p.z, p_CG.z() - 0.04);
    }
  }
}

TEST(SceneModel, EveryCatalogSceneCompilesAndMatchesItsTruth) {
  for (const auto& name : scenes::catalog_names()) {
    SCOPED_TRACE(name);
    const scenes::SceneBuild build = scenes::build_scene(scenes::load_catalog_scene(name));
    auto scene = SceneModel::compile(build, CameraIntrinsics::xtion());
    const mjModel* m = scene->model();
    ASSERT_EQ(m->ngeom, static_cast<int>(build.geoms.size()));
    mjData* d = mj_makeData(m);
    mj_forward(m, d);
    for (int g = 0; g < m->ngeom; ++g) ASSERT_GE(scene->truth_index(g), 0);
    // MuJoCo's placement of every geom matches ours (catches quaternion order and size errors).
    for (int g = 0; g < m->ngeom; ++g) {
      const scenes::GeomSpec& spec = build.geoms[scene->truth_index(g)];
      for (int k = 0; k < 3; ++k) EXPECT_NEAR(d->geom_xpos[3 * g + k], spec.X_WG.translation()[k], 1e-5);
      Eigen::Matrix3d R;
      for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) R(r, c) = d->geom_xmat[9 * g + 3 * r + c];
      EXPECT_LT((R - spec.X_WG.linear()).norm(), 1e-5) << spec.name;
    }
    // Each truth grasp point is inside one of its handle's geoms as MuJoCo placed them.
    for (const auto& h : build.truth.handles) {
      bool inside = false;
      for (int g = 0; g < m->ngeom; ++g) {
        const int ti = scene->truth_index(g);
        if (build.truth.geoms[ti].fixture_index != h.fixture_index) continue;
        scenes::GeomSpec placed = build.geoms[ti];
        Eigen::Matrix3d R;
        for (int r = 0; r < 3; ++r)
          for (int c = 0; c < 3; ++c) R(r, c) = d->geom_xmat[9 * g + 3 * r + c];
        placed.X_WG.linear() = R;
        placed.X_WG.translation() = Eigen::Vector3d(d->geom_xpos[3 * g], d->geom_xpos[3 * g + 1], d->geom_xpos[3 * g + 2]);
        for (int k = 0; k < 3; ++k) placed.size[k] = m->geom_size[3 * g + k];
        if (scenes::contains_point(placed, h.p_WG, 1e-5)) inside = true;
      }
      EXPECT_TRUE(inside) << h.name;
    }
    mj_deleteData(d);
  }
}

// Camera at eye looking at target (optical frame: z forward, x right, y down; W's z is up).
Eigen::Isometry3d looking_at(const Eigen::Vector3d& eye, const Eigen::Vector3d& target) {
  const Eigen::Vector3d z = (target - eye).normalized();
  const Eigen::Vector3d x = z.cross(Eigen::Vector3d::UnitZ()).normalized();
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear().col(0) = x;
  X.linear().col(1) = z.cross(x);
  X.linear().col(2) = z;
  X.translation() = eye;
  return X;
}

TEST(Renderer, EveryFixtureKindShowsItsClassesInTheLabels) {
  // One scene per kind that is not in the catalogue, on its default mount beside a 0.9 m door;
  // the camera looks at the fixture's middle from far enough to see all of it, a little above.
  static const std::set<std::string> kCatalogueKinds = {
      "knob", "lever", "pull_bar", "deadbolt_thumbturn", "key_cylinder", "light_switch", "card_reader",
      "sign", "push_plate", "kick_plate", "hinge", "door_stop", "coat_hook"};
  int scenes_rendered = 0;
  for (const auto& kind : scenes::fixture_kinds()) {
    if (kCatalogueKinds.count(kind.name)) continue;
    SCOPED_TRACE(kind.name);
    const scenes::Mount mount = kind.mounts.front();
    std::string f = "{kind: " + kind.name;
    if (mount == scenes::Mount::kWall) f += ", y: 1.4";
    if (mount == scenes::Mount::kFloor) f += ", y: 1.4, x: 0.05";
    const scenes::SceneBuild build = scenes::build_scene(scenes::parse_scene_spec(
        "family: t\nwall: {width: 5.0}\ndoor: {width: 0.9, hinge_side: left}\nfixtures:\n  - " + f + "}\n", "k.yaml"));
    // Where the fixture is, and which classes its parts carry.
    Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e9), hi = Eigen::Vector3d::Constant(-1e9);
    std::set<scenes::SemanticClass> classes;
    for (const auto& g : build.geoms) {
      if (g.fixture_index != 0) continue;
      const Eigen::Vector3d e = scenes::aabb_half_extents(g);
      lo = lo.cwiseMin(g.X_WG.translation() - e);
      hi = hi.cwiseMax(g.X_WG.translation() + e);
      classes.insert(g.cls);
    }
    const Eigen::Vector3d centre = (lo + hi) / 2;
    const double extent = std::max({hi.y() - lo.y(), hi.z() - lo.z(), 0.1});
    const double distance = std::max(0.8, 0.6 * extent / std::tan(20.0 * M_PI / 180.0)) + (hi.x() - lo.x());
    auto scene = SceneModel::compile(build, CameraIntrinsics::xtion());
    {
      // MuJoCo places every part where the builder put it (catches rotation and size errors in
      // the new shapes' segments and corners).
      const mjModel* m = scene->model();
      mjData* d = mj_makeData(m);
      mj_forward(m, d);
      for (int g = 0; g < m->ngeom; ++g) {
        const scenes::GeomSpec& spec = build.geoms[scene->truth_index(g)];
        for (int k = 0; k < 3; ++k) EXPECT_NEAR(d->geom_xpos[3 * g + k], spec.X_WG.translation()[k], 1e-5) << spec.name;
        Eigen::Matrix3d R;
        for (int r = 0; r < 3; ++r)
          for (int c = 0; c < 3; ++c) R(r, c) = d->geom_xmat[9 * g + 3 * r + c];
        EXPECT_LT((R - spec.X_WG.linear()).norm(), 1e-5) << spec.name;
      }
      mj_deleteData(d);
    }
    Renderer renderer(scene);
    const RenderImages img =
        renderer.render(looking_at(centre + Eigen::Vector3d(distance, 0.0, 0.3 * distance), centre), false);
    std::map<scenes::SemanticClass, int> pixels;
    for (int r = 0; r < img.geom_id.rows; ++r)
      for (int c = 0; c < img.geom_id.cols; ++c) pixels[scene->geom_class(img.geom_id.at<int>(r, c))]++;
    for (scenes::SemanticClass cls : classes) {
      EXPECT_GE(pixels[cls], 4) << scenes::to_string(cls) << " not in the label image";
    }
    ++scenes_rendered;
  }
  EXPECT_EQ(scenes_rendered, static_cast<int>(scenes::fixture_kinds().size() - kCatalogueKinds.size()));
}

TEST(FrameSource, NewHandleShapesProjectTheirGraspPointOntoTheHandle) {
  auto robot = std::make_shared<robot_model::ReemModel>(robot_model::ReemModel::load_default());
  for (const char* kind : {"lever_return", "lever_plate", "knob_plate", "knob_ball", "knob_egg", "knob_disc", "d_pull"}) {
    SCOPED_TRACE(kind);
    const std::string yaml = std::string("family: t\ndoor: {width: 0.9, hinge_side: left}\nfixtures: [{kind: ") + kind + "}]\n";
    auto scene = compile_yaml(yaml);
    FrameSource source(scene, robot);
    ViewRequest view;
    view.X_WB = robot_model::base_pose({1.0, 0.0, 0.0});
    view.aim = HeadAim::kLookAtHandle;
    const Frame f = source.render(view);
    ASSERT_EQ(f.truth->handles.size(), 1u);
    const auto uv = f.intrinsics.project(f.X_WC.inverse() * f.truth->handles[0].p_WG);
    ASSERT_TRUE(uv);
    const auto cls = static_cast<scenes::SemanticClass>(
        f.labels.at<unsigned char>(static_cast<int>(std::lround(uv->y())), static_cast<int>(std::lround(uv->x()))));
    EXPECT_EQ(cls, scenes::find_fixture_kind(kind)->cls) << scenes::to_string(cls);
  }
}

TEST(Renderer, TwoRenderersInTwoThreadsGiveIdenticalImages) {
  auto scene = SceneModel::compile(scenes::build_scene(scenes::load_catalog_scene("hotel_lever_chrome")),
                                   CameraIntrinsics::xtion());
  Eigen::Isometry3d X = facing_wall(1.1);
  X.translation().y() = 0.2;
  RenderImages a, b;
  std::thread ta([&] {
    Renderer r(scene);
    for (int i = 0; i < 3; ++i) a = r.render(X, true);
  });
  std::thread tb([&] {
    Renderer r(scene);
    for (int i = 0; i < 3; ++i) b = r.render(X, true);
  });
  ta.join();
  tb.join();
  EXPECT_EQ(cv::norm(a.geom_id, b.geom_id, cv::NORM_INF), 0.0);
  EXPECT_EQ(cv::norm(a.bgr, b.bgr, cv::NORM_INF), 0.0);
  // NaN-aware depth comparison.
  for (int r = 0; r < 480; ++r) {
    for (int c = 0; c < 640; ++c) {
      const float za = a.depth_m.at<float>(r, c), zb = b.depth_m.at<float>(r, c);
      ASSERT_TRUE((std::isnan(za) && std::isnan(zb)) || za == zb) << r << "," << c;
    }
  }
}

}  // namespace
}  // namespace doorsim::sim
