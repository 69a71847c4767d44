#include <algorithm>
#include <cstdio>
#include <map>
#include <sstream>
#include <tuple>

#include "doorsim/core/xml_escape.h"
#include "doorsim/scenes/scene_builder.h"

namespace doorsim::scenes {
namespace {

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

std::string nums(std::initializer_list<double> values) {
  std::string out;
  for (double v : values) out += (out.empty() ? "" : " ") + num(v);
  return out;
}

const char* shape_name(GeomShape s) {
  switch (s) {
    case GeomShape::kBox: return "box";
    case GeomShape::kSphere: return "sphere";
    case GeomShape::kCapsule: return "capsule";
    case GeomShape::kEllipsoid: return "ellipsoid";
    case GeomShape::kCylinder: return "cylinder";
  }
  return "box";
}

// Phong parameters per finish, for the RGB pass only (the sensor model decides depth returns).
std::pair<double, double> specular_shininess(Material m) {
  switch (m) {
    case Material::kMatte: return {0.05, 0.05};
    case Material::kPainted: return {0.3, 0.3};
    case Material::kBrushed: return {0.6, 0.5};
    case Material::kChrome: return {1.0, 1.0};
    case Material::kGlass: return {1.0, 1.0};
    case Material::kDark: return {0.05, 0.05};
  }
  return {0.2, 0.2};
}

}  // namespace

std::string to_mjcf(const SceneBuild& build, const MjcfOptions& options) {
  // One material per (finish, colour) pair: MuJoCo takes a geom's colour from its material.
  using Key = std::tuple<int, double, double, double>;
  std::map<Key, std::string> materials;
  std::vector<std::string> geom_material(build.geoms.size());
  std::ostringstream assets;
  for (std::size_t i = 0; i < build.geoms.size(); ++i) {
    const GeomSpec& g = build.geoms[i];
    const Key key{static_cast<int>(g.material), g.rgba[0], g.rgba[1], g.rgba[2]};
    auto it = materials.find(key);
    if (it == materials.end()) {
      const std::string name = to_string(g.material) + "_" + std::to_string(materials.size());
      const auto [spec, shin] = specular_shininess(g.material);
      // Glass is see-through in the colour image too (the sensor model hides it for depth).
      const double alpha = g.material == Material::kGlass ? std::min(g.rgba[3], 0.3) : g.rgba[3];
      assets << "    <material name=\"" << name << "\" rgba=\"" << nums({g.rgba[0], g.rgba[1], g.rgba[2], alpha})
             << "\" specular=\"" << num(spec) << "\" shininess=\"" << num(shin) << "\"/>\n";
      it = materials.emplace(key, name).first;
    }
    geom_material[i] = it->second;
  }

  std::ostringstream x;
  x << "<mujoco model=\"" << xml_escape(build.spec.name) << "\">\n";
  x << "  <!-- doorsim scene '" << xml_escape(build.spec.name) << "', family '" << xml_escape(build.spec.family)
    << "'. World frame W: origin on the floor below the centre of the door opening, in the wall's\n"
       "       robot-side surface; +x into the robot's room, +z up. All geoms are static. -->\n";
  x << "  <compiler angle=\"radian\"/>\n";
  x << "  <visual>\n";
  x << "    <global offwidth=\"" << options.offscreen_width << "\" offheight=\"" << options.offscreen_height
    << "\"/>\n";
  // No multisampling: label and depth pixels must belong to exactly one geom.
  x << "    <quality offsamples=\"0\"/>\n";
  x << "    <headlight ambient=\"0.35 0.35 0.35\" diffuse=\"0.45 0.45 0.45\" specular=\"0.2 0.2 0.2\"/>\n";
  x << "  </visual>\n";
  x << "  <asset>\n" << assets.str() << "  </asset>\n";
  x << "  <worldbody>\n";
  x << "    <light name=\"ceiling\" pos=\"2.0 0 2.5\" dir=\"-0.6 0 -1\" diffuse=\"0.5 0.5 0.5\" castshadow=\"false\"/>\n";
  for (std::size_t i = 0; i < build.geoms.size(); ++i) {
    const GeomSpec& g = build.geoms[i];
    const Eigen::Vector3d p = g.X_WG.translation();
    const Eigen::Quaterniond q(g.X_WG.linear());
    Eigen::Vector3d size = g.size;
    int nsize = 3;
    if (g.shape == GeomShape::kSphere) nsize = 1;
    if (g.shape == GeomShape::kCapsule || g.shape == GeomShape::kCylinder) nsize = 2;
    std::string size_text;
    for (int k = 0; k < nsize; ++k) size_text += (k ? " " : "") + num(size[k]);
    x << "    <geom name=\"" << xml_escape(g.name) << "\" type=\"" << shape_name(g.shape) << "\" size=\""
      << size_text << "\" pos=\"" << nums({p.x(), p.y(), p.z()}) << "\" quat=\""
      << nums({q.w(), q.x(), q.y(), q.z()}) << "\" material=\"" << geom_material[i]
      << "\" contype=\"0\" conaffinity=\"0\" group=\"0\"/>\n";
  }
  x << "  </worldbody>\n</mujoco>\n";
  return x.str();
}

}  // namespace doorsim::scenes
