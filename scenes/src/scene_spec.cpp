#include "doorsim/scenes/scene_spec.h"

#include <cmath>

#include "doorsim/core/input_error.h"
#include "doorsim/core/yaml_node.h"
#include "doorsim/scenes/fixture_kinds.h"

namespace doorsim::scenes {
namespace {

constexpr double kDeg = M_PI / 180.0;

Eigen::Vector4d read_rgba(const YamlNode& n, const Eigen::Vector4d& fallback) {
  const std::vector<double> c = n.numbers_or("color", {fallback[0], fallback[1], fallback[2]}, 0.0, 1.0);
  return {c[0], c[1], c[2], 1.0};
}

Material read_material(const YamlNode& n, Material fallback) {
  return *material_from_string(n.choice_or("material", to_string(fallback), material_names()));
}

WallSpec read_wall(const YamlNode& n) {
  WallSpec w;
  if (!n.has("wall")) return w;
  const YamlNode m = n["wall"];
  m.allow_only({"width", "height", "thickness", "color", "material"});
  w.width_m = m.number_or("width", w.width_m, 1.5, 10.0);
  w.height_m = m.number_or("height", w.height_m, 2.2, 5.0);
  w.thickness_m = m.number_or("thickness", w.thickness_m, 0.05, 0.5);
  w.rgba = read_rgba(m, w.rgba);
  w.material = read_material(m, w.material);
  return w;
}

FloorSpec read_floor(const YamlNode& n) {
  FloorSpec f;
  if (!n.has("floor")) return f;
  const YamlNode m = n["floor"];
  m.allow_only({"depth", "color", "material"});
  f.depth_m = m.number_or("depth", f.depth_m, 1.0, 20.0);
  f.rgba = read_rgba(m, f.rgba);
  f.material = read_material(m, f.material);
  return f;
}

DoorSpec read_door(const YamlNode& n) {
  DoorSpec d;
  if (!n.has("door")) {
    d.present = false;
    return d;
  }
  const YamlNode m = n["door"];
  m.allow_only({"width", "height", "thickness", "recess", "ajar_deg", "hinge_side", "color", "material"});
  d.width_m = m.number_or("width", d.width_m, 0.7, 1.0);
  d.height_m = m.number_or("height", d.height_m, 1.9, 2.2);
  d.thickness_m = m.number_or("thickness", d.thickness_m, 0.02, 0.08);
  d.recess_m = m.number_or("recess", d.recess_m, 0.0, 0.1);
  d.ajar_rad = m.number_or("ajar_deg", 0.0, 0.0, 90.0) * kDeg;
  d.hinge_side = m.choice_or("hinge_side", "left", {"left", "right"}) == "left" ? HingeSide::kLeft
                                                                               : HingeSide::kRight;
  d.rgba = read_rgba(m, d.rgba);
  d.material = read_material(m, d.material);
  return d;
}

FrameSpec read_frame(const YamlNode& n) {
  FrameSpec f;
  if (!n.has("frame")) return f;
  const YamlNode m = n["frame"];
  m.allow_only({"width", "depth", "color", "material"});
  f.width_m = m.number_or("width", f.width_m, 0.0, 0.2);
  f.depth_m = m.number_or("depth", f.depth_m, 0.002, 0.05);
  f.rgba = read_rgba(m, f.rgba);
  f.material = read_material(m, f.material);
  return f;
}

FixtureSpec read_fixture(const YamlNode& m) {
  FixtureSpec f;
  f.kind = m.string("kind");
  const FixtureKind* kind = find_fixture_kind(f.kind);
  if (kind == nullptr) {
    std::string list;
    for (const auto& k : fixture_kinds()) list += (list.empty() ? "" : ", ") + k.name;
    m["kind"].fail("unknown fixture kind (expected one of " + list + ")");
  }
  std::vector<std::string> allowed = {"kind", "mount", "height", "backset", "y", "x", "material", "color", "hand"};
  for (const auto& p : kind->params) allowed.push_back(p.name);
  m.allow_only(allowed);

  std::vector<std::string> mounts;
  for (Mount mt : kind->mounts) mounts.push_back(to_string(mt));
  const std::string mount = m.choice_or("mount", mounts.front(), mounts);
  f.mount = mount == "door" ? Mount::kDoor : (mount == "wall" ? Mount::kWall : Mount::kFloor);
  if (f.mount == Mount::kFloor) {
    if (m.has("height")) m.fail_key("height", "floor-standing fixtures are placed by x and y, not height");
    if (m.has("backset")) m.fail_key("backset", "floor-standing fixtures are placed by x and y, not backset");
    f.height_m = 0.0;
    f.y_m = m.number("y", -5.0, 5.0);
    f.x_m = m.number_or("x", 0.0, 0.0, 1.5);
  } else {
    if (m.has("x")) m.fail_key("x", "only floor-standing fixtures are placed by x");
    f.height_m = m.number_or("height", kind->default_height_m, kind->min_height_m, kind->max_height_m);
  }
  if (f.mount == Mount::kDoor) {
    if (m.has("y")) m.fail_key("y", "door-mounted fixtures are placed by backset, not y");
    f.backset_m = m.number_or("backset", kind->default_backset_m, 0.0, 1.0);
  } else if (f.mount == Mount::kWall) {
    if (m.has("backset")) m.fail_key("backset", "wall-mounted fixtures are placed by y, not backset");
    f.y_m = m.number("y", -5.0, 5.0);
  }
  const std::string hand = m.choice_or("hand", "auto", {"auto", "left", "right"});
  if (m.has("hand") && kind->cls != SemanticClass::kLever) m.fail_key("hand", "only levers have a hand");
  f.hand = hand == "left" ? -1 : (hand == "right" ? 1 : 0);
  f.material = read_material(m, kind->default_material);
  const Eigen::Vector4d fallback =
      kind->default_color ? Eigen::Vector4d(kind->default_color->x(), kind->default_color->y(), kind->default_color->z(), 1.0)
                          : default_rgba(f.material);
  f.rgba = read_rgba(m, fallback);
  for (const auto& p : kind->params) f.params[p.name] = m.number_or(p.name, p.fallback, p.lo, p.hi);
  return f;
}

}  // namespace

std::string to_string(HingeSide side) { return side == HingeSide::kLeft ? "left" : "right"; }
std::string to_string(Mount mount) {
  switch (mount) {
    case Mount::kDoor: return "door";
    case Mount::kWall: return "wall";
    case Mount::kFloor: return "floor";
  }
  return "door";
}

namespace {
SceneSpec spec_from_yaml(const YamlNode& root, const std::string& file_label) {
  if (!root.is_map()) root.fail("a scene spec must be a YAML map");
  root.allow_only({"name", "family", "description", "wall", "floor", "door", "frame", "fixtures"});
  SceneSpec s;
  s.source_file = file_label;
  s.name = root.string_or("name", "");
  s.family = root.string_or("family", "");
  if (s.family.empty()) root.fail_key("family", "missing required key");
  s.description = root.string_or("description", "");
  s.wall = read_wall(root);
  s.floor = read_floor(root);
  s.door = read_door(root);
  s.frame = read_frame(root);
  if (root.has("fixtures")) {
    const YamlNode list = root["fixtures"];
    if (!list.is_sequence()) list.fail("expected a list of fixtures");
    for (std::size_t i = 0; i < list.size(); ++i) {
      const YamlNode item = list.at(i);
      if (!item.is_map()) item.fail("expected a fixture map");
      s.fixtures.push_back(read_fixture(item));
      if (s.fixtures.back().mount == Mount::kDoor && !s.door.present) {
        item.fail_key("mount", "fixture mounted on the door, but the scene has no door");
      }
    }
  }
  return s;
}
}  // namespace

SceneSpec parse_scene_spec(const std::string& yaml_text, const std::string& file_label) {
  return spec_from_yaml(YamlNode::parse(yaml_text, file_label), file_label);
}

SceneSpec load_scene_spec(const std::filesystem::path& file) {
  SceneSpec s = spec_from_yaml(YamlNode::load_file(file), file.string());
  if (s.name.empty()) s.name = file.stem().string();
  return s;
}

}  // namespace doorsim::scenes
