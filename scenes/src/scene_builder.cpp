#include "doorsim/scenes/scene_builder.h"

#include <cmath>
#include <sstream>

#include "doorsim/core/input_error.h"

namespace doorsim::scenes {
namespace {

constexpr double kSideGap = 0.003;   // leaf to jamb, each side
constexpr double kTopGap = 0.003;    // leaf to head jamb
constexpr double kUndercut = 0.008;  // leaf bottom above the floor

Eigen::Isometry3d translation(double x, double y, double z) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = Eigen::Vector3d(x, y, z);
  return X;
}

// A box between two corners, in W.
GeomSpec box_between(const std::string& name, const Eigen::Vector3d& lo, const Eigen::Vector3d& hi,
                     const Eigen::Vector4d& rgba, Material material, SemanticClass cls) {
  GeomSpec g;
  g.name = name;
  g.shape = GeomShape::kBox;
  g.size = (hi - lo) / 2;
  g.X_WG = translation((lo.x() + hi.x()) / 2, (lo.y() + hi.y()) / 2, (lo.z() + hi.z()) / 2);
  g.rgba = rgba;
  g.material = material;
  g.cls = cls;
  return g;
}

std::string fmt(double v) {
  std::ostringstream s;
  s.precision(4);
  s << v;
  return s.str();
}

struct Aabb {
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e9);
  Eigen::Vector3d hi = Eigen::Vector3d::Constant(-1e9);
  void add(const GeomSpec& g) {
    const Eigen::Vector3d h = aabb_half_extents(g);
    lo = lo.cwiseMin(g.X_WG.translation() - h);
    hi = hi.cwiseMax(g.X_WG.translation() + h);
  }
};

}  // namespace

Eigen::Vector3d aabb_half_extents(const GeomSpec& g) {
  const Eigen::Matrix3d R = g.X_WG.linear();
  const Eigen::Vector3d a = R.col(2);  // primitive axis for capsules and cylinders
  Eigen::Vector3d h;
  for (int i = 0; i < 3; ++i) {
    const double radial = std::sqrt(std::max(0.0, 1.0 - a[i] * a[i]));
    switch (g.shape) {
      case GeomShape::kBox: h[i] = R.row(i).cwiseAbs().dot(g.size); break;
      case GeomShape::kSphere: h[i] = g.size[0]; break;
      case GeomShape::kCapsule: h[i] = std::abs(a[i]) * g.size[1] + g.size[0]; break;
      case GeomShape::kCylinder: h[i] = std::abs(a[i]) * g.size[1] + g.size[0] * radial; break;
      case GeomShape::kEllipsoid: h[i] = R.row(i).cwiseProduct(g.size.transpose()).norm(); break;
    }
  }
  return h;
}

bool contains_point(const GeomSpec& g, const Eigen::Vector3d& p_W, double tol) {
  const Eigen::Vector3d p = g.X_WG.inverse() * p_W;
  switch (g.shape) {
    case GeomShape::kBox: return (p.cwiseAbs() - g.size).maxCoeff() <= tol;
    case GeomShape::kSphere: return p.norm() <= g.size[0] + tol;
    case GeomShape::kCapsule: {
      const double z = std::clamp(p.z(), -g.size[1], g.size[1]);
      return (p - Eigen::Vector3d(0, 0, z)).norm() <= g.size[0] + tol;
    }
    case GeomShape::kCylinder:
      return std::abs(p.z()) <= g.size[1] + tol && p.head<2>().norm() <= g.size[0] + tol;
    case GeomShape::kEllipsoid: return p.cwiseQuotient(g.size).norm() <= 1.0 + tol / g.size.minCoeff();
  }
  return false;
}

SceneBuild build_scene(const SceneSpec& spec) {
  SceneBuild b;
  b.spec = spec;
  const std::string& file = spec.source_file;
  const WallSpec& wall = spec.wall;
  const DoorSpec& door = spec.door;
  const FrameSpec& frame = spec.frame;
  b.truth.scene = spec.name;
  b.truth.family = spec.family;

  const double half_open = door.width_m / 2 + kSideGap;
  const double open_top = kUndercut + door.height_m + kTopGap;
  const double casing = door.present ? frame.width_m : 0.0;
  const double T = wall.thickness_m;

  b.geoms.push_back(box_between("floor", {-2.0, -wall.width_m / 2, -0.05},
                                {spec.floor.depth_m, wall.width_m / 2, 0.0}, spec.floor.rgba,
                                spec.floor.material, SemanticClass::kFloor));
  if (door.present) {
    if (wall.width_m / 2 < half_open + casing + 0.1) {
      throw InputError(file, "wall.width", fmt(wall.width_m), "wall too narrow for the door and its frame");
    }
    if (wall.height_m < open_top + casing + 0.05) {
      throw InputError(file, "wall.height", fmt(wall.height_m), "wall too low for the door and its frame");
    }
    b.geoms.push_back(box_between("wall_left", {-T, -wall.width_m / 2, 0}, {0, -half_open, wall.height_m},
                                  wall.rgba, wall.material, SemanticClass::kWall));
    b.geoms.push_back(box_between("wall_right", {-T, half_open, 0}, {0, wall.width_m / 2, wall.height_m},
                                  wall.rgba, wall.material, SemanticClass::kWall));
    b.geoms.push_back(box_between("wall_lintel", {-T, -half_open, open_top}, {0, half_open, wall.height_m},
                                  wall.rgba, wall.material, SemanticClass::kWall));
    if (casing > 0.0) {
      const double fd = frame.depth_m;
      b.geoms.push_back(box_between("frame_left", {0, -half_open - casing, 0}, {fd, -half_open, open_top},
                                    frame.rgba, frame.material, SemanticClass::kFrame));
      b.geoms.push_back(box_between("frame_right", {0, half_open, 0}, {fd, half_open + casing, open_top},
                                    frame.rgba, frame.material, SemanticClass::kFrame));
      b.geoms.push_back(box_between("frame_head", {0, -half_open - casing, open_top},
                                    {fd, half_open + casing, open_top + casing}, frame.rgba,
                                    frame.material, SemanticClass::kFrame));
    }
  } else {
    b.geoms.push_back(box_between("wall", {-T, -wall.width_m / 2, 0}, {0, wall.width_m / 2, wall.height_m},
                                  wall.rgba, wall.material, SemanticClass::kWall));
  }

  // Door frame D at the hinge edge of the leaf's robot-side face; the leaf swings away from the
  // robot (towards -x) by ajar_rad. s is the sign of y_W pointing from the hinge to the latch.
  const double s = door.hinge_side == HingeSide::kLeft ? 1.0 : -1.0;
  Eigen::Isometry3d X_WD = translation(-door.recess_m, -s * door.width_m / 2, 0.0);
  X_WD.rotate(Eigen::AngleAxisd(s * door.ajar_rad, Eigen::Vector3d::UnitZ()));
  if (door.present) {
    DoorTruth& dt = b.truth.door;
    dt.present = true;
    dt.hinge_side = door.hinge_side;
    dt.width_m = door.width_m;
    dt.height_m = door.height_m;
    dt.ajar_rad = door.ajar_rad;
    dt.X_WD = X_WD;
    dt.normal_W = X_WD.linear() * Eigen::Vector3d::UnitX();
    GeomSpec leaf;
    leaf.name = "door_leaf";
    leaf.shape = GeomShape::kBox;
    leaf.size = Eigen::Vector3d(door.thickness_m / 2, door.width_m / 2, door.height_m / 2);
    leaf.X_WG = X_WD * translation(-door.thickness_m / 2, s * door.width_m / 2, kUndercut + door.height_m / 2);
    leaf.rgba = door.rgba;
    leaf.material = door.material;
    leaf.cls = SemanticClass::kDoor;
    b.geoms.push_back(leaf);
  }

  for (std::size_t i = 0; i < spec.fixtures.size(); ++i) {
    FixtureSpec f = spec.fixtures[i];
    const FixtureKind& kind = *find_fixture_kind(f.kind);
    const std::string key = "fixtures[" + std::to_string(i) + "]";
    const std::string name = "f" + std::to_string(i) + "_" + f.kind;
    if (kind.cls == SemanticClass::kLever && f.hand == 0) f.hand = static_cast<int>(-s);  // bar points to the hinge
    if (f.kind == "hinge") f.hand = static_cast<int>(s);                   // leaf towards the latch

    Eigen::Isometry3d X_WF;
    double along = 0.0;
    if (f.mount == Mount::kDoor) {
      along = std::isnan(f.backset_m) ? door.width_m / 2 : door.width_m - f.backset_m;
      if (f.kind == "hinge") along = f.params.at("leaf_width") / 2;
      X_WF = X_WD * translation(0.0, s * along, f.height_m);
    } else if (f.mount == Mount::kWall) {
      X_WF = translation(0.0, f.y_m, f.height_m);
    } else {
      X_WF = translation(f.x_m, f.y_m, 0.0);  // on the floor, the object's back x_m off the wall
    }
    const FixtureGeometry fg = build_fixture_geometry(f, door.width_m);
    Aabb box;
    for (const LocalGeom& lg : fg.geoms) {
      GeomSpec g;
      g.name = name + "_" + lg.part;
      g.shape = lg.shape;
      g.size = lg.size;
      g.X_WG = X_WF * lg.X_FG;
      g.rgba = lg.rgba.value_or(f.rgba);
      g.material = f.material;
      g.cls = lg.cls.value_or(kind.cls);
      g.fixture_index = static_cast<int>(i);
      box.add(g);
      b.geoms.push_back(g);
    }
    // Fit check, in D for door fixtures (the closed-door extents) and in W for wall fixtures.
    if (f.mount == Mount::kDoor) {
      Aabb in_d;
      for (std::size_t k = b.geoms.size() - fg.geoms.size(); k < b.geoms.size(); ++k) {
        GeomSpec gd = b.geoms[k];
        gd.X_WG = X_WD.inverse() * gd.X_WG;
        in_d.add(gd);
      }
      const double tol = f.kind == "hinge" ? f.params.at("knuckle_diameter") : 1e-3;
      const double y_lo = std::min(0.0, s * door.width_m) - tol, y_hi = std::max(0.0, s * door.width_m) + tol;
      if (in_d.lo.y() < y_lo || in_d.hi.y() > y_hi) {
        throw InputError(file, key + ".backset", fmt(f.backset_m),
                         f.kind + " extends off the door leaf (door is " + fmt(door.width_m) + " m wide)");
      }
      if (in_d.lo.z() < kUndercut - 1e-3 || in_d.hi.z() > kUndercut + door.height_m + 1e-3) {
        throw InputError(file, key + ".height", fmt(f.height_m), f.kind + " extends off the door leaf");
      }
    } else if (f.mount == Mount::kFloor) {
      // On the floor: within the wall's width and the floor's depth, and clear of the opening's
      // footprint (the robot's way through the door) unless it stands 1 m or more off the wall.
      if (box.lo.y() < -wall.width_m / 2 || box.hi.y() > wall.width_m / 2) {
        throw InputError(file, key + ".y", fmt(f.y_m),
                         f.kind + " extends past the wall's width (wall is " + fmt(wall.width_m) + " m wide)");
      }
      if (box.hi.x() > spec.floor.depth_m) {
        throw InputError(file, key + ".x", fmt(f.x_m), f.kind + " extends off the floor");
      }
      const double clear = half_open + casing;
      if (door.present && f.x_m < 1.0 && box.hi.y() > -clear && box.lo.y() < clear) {
        throw InputError(file, key + ".y", fmt(f.y_m),
                         f.kind + " stands in front of the door opening (clear of |y| > " + fmt(clear) +
                             " m needed, or x >= 1 m)");
      }
    } else {
      if (box.lo.y() < -wall.width_m / 2 || box.hi.y() > wall.width_m / 2 || box.lo.z() < 0 ||
          box.hi.z() > wall.height_m) {
        throw InputError(file, key + ".y", fmt(f.y_m), f.kind + " extends off the wall");
      }
      const bool over_opening = door.present && box.hi.y() > -half_open - casing &&
                                box.lo.y() < half_open + casing && box.lo.z() < open_top + casing;
      if (over_opening) {
        throw InputError(file, key + ".y", fmt(f.y_m),
                         f.kind + " overlaps the door opening or its frame (clear of |y| > " +
                             fmt(half_open + casing) + " m needed)");
      }
    }

    FixtureTruth ft;
    ft.name = name;
    ft.kind = f.kind;
    ft.cls = kind.cls;
    ft.material = f.material;
    ft.mount = f.mount;
    ft.X_WF = X_WF;
    b.truth.fixtures.push_back(ft);
    if (fg.p_FG) {
      HandleTruth h;
      h.fixture_index = static_cast<int>(i);
      h.name = name;
      h.kind = f.kind;
      h.type = thesis_type(kind.cls);
      h.material = f.material;
      h.p_WG = X_WF * *fg.p_FG;
      h.axis_W = X_WF.linear() * fg.axis_F;
      h.grip_half_length_m = fg.grip_half_length_m;
      const bool on_latch_half = along > door.width_m / 2;
      const bool hinge_left = door.hinge_side == HingeSide::kLeft;
      h.side = (on_latch_half != hinge_left) ? Side::kLeft : Side::kRight;
      b.truth.handles.push_back(h);
    }
  }

  for (const GeomSpec& g : b.geoms) b.truth.geoms.push_back({g.name, g.cls, g.material, g.fixture_index});
  return b;
}

std::string to_string(Side side) { return side == Side::kLeft ? "left" : "right"; }

}  // namespace doorsim::scenes
