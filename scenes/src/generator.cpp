// The scene generator (generator.h): draws a door, its handle, look-alikes and clutter from a
// config and a seed, writes them as a scene spec's YAML, and checks the draw by parsing that text
// back and building it. Placement is drawn inside what fits (from each fixture's extents), so a
// draw that still does not fit is rare; it is redrawn from the next sub-seed and counted.
#include "doorsim/scenes/generator.h"

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "doorsim/core/hash.h"
#include "doorsim/core/input_error.h"
#include "doorsim/scenes/fixture_kinds.h"
#include "doorsim/scenes/scene_builder.h"
#include "generator_kinds.h"

namespace doorsim::scenes {
namespace {

// Scene-builder constants the placement must respect (scene_builder.cpp).
constexpr double kSideGap = 0.003, kTopGap = 0.003, kUndercut = 0.008;
constexpr double kMargin = 0.004;  // clearance kept from every edge a fixture must stay inside

class Draw {
 public:
  explicit Draw(std::uint64_t seed) : rng_(seed) {}
  double u(double lo, double hi) { return lo + (hi - lo) * static_cast<double>(rng_() >> 11) * 0x1.0p-53; }
  double u(Range r) { return u(r.lo, r.hi); }
  bool p(double probability) { return u(0.0, 1.0) < probability; }
  int count(std::pair<int, int> c) { return c.first + static_cast<int>(rng_() % static_cast<std::uint64_t>(c.second - c.first + 1)); }
  std::string pick(const Weights& w) {
    double sum = 0;
    for (const auto& [name, weight] : w) sum += weight;
    double x = u(0.0, sum);
    for (const auto& [name, weight] : w) {
      if (x < weight) return name;
      x -= weight;
    }
    return w.back().first;
  }
  const FixtureKind& kind(const Weights& w, KindRole role) {
    if (!w.empty()) return *find_fixture_kind(pick(w));
    const auto all = kinds_of_role(role);
    return *all[rng_() % all.size()];
  }

 private:
  std::mt19937_64 rng_;
};

// Numbers as the spec files hold them: at most four decimals (0.1 mm), no trailing zeros.
std::string num(double v) {
  std::string s = fmt::format("{:.4f}", v);
  while (s.back() == '0') s.pop_back();
  if (s.back() == '.') s += '0';
  return s == "-0.0" ? "0.0" : s;
}

YAML::Node colour(double r, double g, double b) {
  YAML::Node c;
  c.SetStyle(YAML::EmitterStyle::Flow);
  for (double v : {r, g, b}) c.push_back(fmt::format("{:.3f}", std::clamp(v, 0.0, 1.0)));
  return c;
}

// A grey of brightness `grey`, each channel scaled by up to ±hue.
YAML::Node tinted(Draw& d, double grey, double hue) {
  return colour(grey * (1 + d.u(-hue, hue)), grey * (1 + d.u(-hue, hue)), grey * (1 + d.u(-hue, hue)));
}

Range intersect(Range a, double lo, double hi) { return {std::max(a.lo, lo), std::min(a.hi, hi)}; }

// A fixture's extents in its frame F (x out of the surface, y along it, z up).
struct Extents {
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e9), hi = Eigen::Vector3d::Constant(-1e9);
};

Extents extents_of(const FixtureSpec& f, double door_width_m) {
  Extents e;
  for (const LocalGeom& lg : build_fixture_geometry(f, door_width_m).geoms) {
    GeomSpec g;
    g.shape = lg.shape;
    g.size = lg.size;
    g.X_WG = lg.X_FG;
    const Eigen::Vector3d h = aabb_half_extents(g), c = lg.X_FG.translation();
    e.lo = e.lo.cwiseMin(c - h);
    e.hi = e.hi.cwiseMax(c + h);
  }
  return e;
}

// What a drawn scene looks like so far: the numbers placement needs.
struct Layout {
  bool door = false;
  double wall_width = 4, wall_height = 2.6;
  double door_width = 0.9, door_height = 2.03;
  double s = 1;  ///< +1: hinge on the robot's left, the latch towards +y (scene_builder's s)
  double casing = 0;
  bool has_handle = false;
  double handle_height = 1.0, handle_backset = 0.065;
  double half_open() const { return door_width / 2 + kSideGap; }
  double open_top() const { return kUndercut + door_height + kTopGap; }
};

// A fixture of `kind` with every size parameter drawn over its whole range.
FixtureSpec draw_sizes(const FixtureKind& kind, Draw& d, const Layout& lay) {
  FixtureSpec f;
  f.kind = kind.name;
  for (const ParamDef& p : kind.params) {
    // A parameter whose default and lower end are 0 means "fit to the door" (kick plates).
    f.params[p.name] = (p.fallback == 0.0 && p.lo == 0.0) ? 0.0 : std::stod(num(d.u(p.lo, p.hi)));
  }
  if (kind.cls == SemanticClass::kLever) f.hand = static_cast<int>(-lay.s);  // as scene_builder's auto hand
  return f;
}

YAML::Node fixture_node(const FixtureKind& kind) {
  YAML::Node n;
  n.SetStyle(YAML::EmitterStyle::Flow);
  n["kind"] = kind.name;
  return n;
}

void add_look(YAML::Node& n, const FixtureKind& kind, const FixtureSpec& sizes, Draw& d, const Weights& materials) {
  const std::string material = d.pick(materials);
  n["material"] = material;
  // Painted and matte parts come in any colour some of the time; metal keeps its own; dark parts
  // (black matte, rubber) are black.
  if ((material == "painted" || material == "matte") && d.p(0.5)) n["color"] = tinted(d, d.u(0.05, 0.95), 0.3);
  if (material == "dark") n["color"] = colour(0.06, 0.06, 0.06);
  for (const ParamDef& p : kind.params)
    if (!(p.fallback == 0.0 && p.lo == 0.0)) n[p.name] = num(sizes.params.at(p.name));
}

bool mounts_on(const FixtureKind& k, const std::string& mount) {
  return std::any_of(k.mounts.begin(), k.mounts.end(), [&](Mount m) { return to_string(m) == mount; });
}

// Backsets that keep a door fixture on the leaf, within `want`; empty range: none.
Range backset_room(const Extents& e, const Layout& lay, Range want) {
  // F's +y points to the latch edge when s = +1 (scene_builder), so the part towards the latch
  // reaches s·y: it needs backset >= that reach, and the part towards the hinge width - backset.
  const double to_latch = lay.s > 0 ? e.hi.y() : -e.lo.y(), to_hinge = lay.s > 0 ? -e.lo.y() : e.hi.y();
  return intersect(want, to_latch + kMargin, lay.door_width - to_hinge - kMargin);
}

Range door_height_room(const Extents& e, const Layout& lay, Range want) {
  return intersect(want, kUndercut - e.lo.z() + kMargin, kUndercut + lay.door_height - e.hi.z() - kMargin);
}

// Wall positions |y| beside the opening (or anywhere on a wall without one) that keep the part
// on the wall and clear of the opening and its casing.
Range wall_y_room(const Extents& e, const Layout& lay, double reach_m) {
  const double half_w = std::max(-e.lo.y(), e.hi.y());
  const double inner = lay.door ? lay.half_open() + lay.casing + half_w + kMargin : 0.0;
  return {inner, std::min(lay.wall_width / 2 - half_w - kMargin, inner + reach_m)};
}

struct Placed {
  YAML::Node node;
  bool ok = false;
};

Placed place_handle(const GeneratorConfig& c, Draw& d, Layout& lay) {
  const FixtureKind& kind = d.kind(c.handle_kinds, KindRole::kHandle);
  const FixtureSpec sizes = draw_sizes(kind, d, lay);
  const FixtureGeometry g = build_fixture_geometry(sizes, lay.door_width);
  const Extents e = extents_of(sizes, lay.door_width);
  const Range b = backset_room(e, lay, g.grip_half_length_m > 0 ? c.pull_backset_m : c.backset_m);
  const Range h = door_height_room(e, lay, intersect(c.handle_height_m, kind.min_height_m, kind.max_height_m));
  if (b.hi < b.lo || h.hi < h.lo) return {};
  YAML::Node n = fixture_node(kind);
  lay.handle_height = std::stod(num(d.u(h)));
  lay.handle_backset = std::stod(num(d.u(b)));
  n["height"] = num(lay.handle_height);
  n["backset"] = num(lay.handle_backset);
  add_look(n, kind, sizes, d, c.handle_material);
  return {n, true};
}

Placed place_look_alike(const GeneratorConfig& c, Draw& d, const Layout& lay) {
  const FixtureKind& kind = d.kind(c.look_alike_kinds, KindRole::kLookAlike);
  const FixtureSpec sizes = draw_sizes(kind, d, lay);
  const Extents e = extents_of(sizes, lay.door_width);
  const bool on_door = lay.door && mounts_on(kind, "door") && (!mounts_on(kind, "wall") || d.p(0.5));
  if (!on_door && !mounts_on(kind, "wall")) return {};
  const bool near = lay.has_handle && d.p(c.p_near_handle);
  // Anywhere plausible: half of them inside the detector's height band, the rest over the
  // kind's whole range; near the handle: at its height, give or take a hand's width.
  Range want_h = intersect({0.15, 2.0}, kind.min_height_m, kind.max_height_m);
  if (near) {
    want_h = intersect({lay.handle_height - 0.25, lay.handle_height + 0.25}, want_h.lo, want_h.hi);
  } else if (d.p(0.5)) {
    want_h = intersect({0.7, 1.2}, want_h.lo, want_h.hi);
  }
  YAML::Node n = fixture_node(kind);
  if (kind.mounts.front() != (on_door ? Mount::kDoor : Mount::kWall)) n["mount"] = on_door ? "door" : "wall";
  if (on_door) {
    const Range h = door_height_room(e, lay, want_h);
    if (h.hi < h.lo) return {};
    n["height"] = num(d.u(h));
    if (kind.cls != SemanticClass::kHinge && !(std::isnan(kind.default_backset_m) && d.p(0.5))) {
      Range want_b{0.03, lay.door_width - 0.03};
      if (near) want_b = {lay.handle_backset - 0.25, lay.handle_backset + 0.25};
      const Range b = backset_room(e, lay, want_b);
      if (b.hi < b.lo) return {};
      n["backset"] = num(d.u(b));
    }
  } else {
    const Range h = intersect(want_h, -e.lo.z() + kMargin, lay.wall_height - e.hi.z() - kMargin);
    const Range y = wall_y_room(e, lay, near ? 0.35 : 2.0);
    if (h.hi < h.lo || y.hi < y.lo) return {};
    n["height"] = num(d.u(h));
    const double side = near ? lay.s : (d.p(0.5) ? 1.0 : -1.0);  // near: the latch side
    n["y"] = num(side * d.u(y));
  }
  add_look(n, kind, sizes, d, c.look_alike_material);
  return {n, true};
}

Placed place_clutter(const GeneratorConfig& c, Draw& d, const Layout& lay) {
  if (kinds_of_role(KindRole::kClutter).empty()) return {};
  const FixtureKind& kind = d.kind(c.clutter_kinds, KindRole::kClutter);
  const FixtureSpec sizes = draw_sizes(kind, d, lay);
  const Extents e = extents_of(sizes, lay.door_width);
  YAML::Node n = fixture_node(kind);
  const double side = d.p(0.5) ? 1.0 : -1.0;
  // Beside the door, within a metre of it, where a robot in a corridor meets desks and cabinets.
  const Range y = wall_y_room(e, lay, 1.0);
  if (y.hi < y.lo) return {};
  if (mounts_on(kind, "floor")) {
    n["mount"] = "floor";
    n["y"] = num(side * d.u(y));
    n["x"] = num(d.u(0.0, 0.4));
  } else {
    const Range h = intersect({kind.min_height_m, kind.max_height_m}, -e.lo.z() + kMargin, lay.wall_height - e.hi.z() - kMargin);
    if (h.hi < h.lo) return {};
    if (kind.mounts.front() != Mount::kWall) n["mount"] = "wall";
    n["height"] = num(d.u(h));
    n["y"] = num(side * d.u(y));
  }
  const std::string material = d.pick({{"matte", 3}, {"painted", 3}, {"brushed", 1}});
  n["material"] = material;
  n["color"] = tinted(d, d.u(0.1, 0.9), 0.25);
  for (const ParamDef& p : kind.params)
    if (!(p.fallback == 0.0 && p.lo == 0.0)) n[p.name] = num(sizes.params.at(p.name));
  return {n, true};
}

std::string emit(const YAML::Node& root, const std::vector<YAML::Node>& fixtures, const std::string& header) {
  YAML::Node doc = YAML::Clone(root);
  if (!fixtures.empty()) {
    YAML::Node list;
    for (const auto& f : fixtures) list.push_back(f);
    doc["fixtures"] = list;
  }
  YAML::Emitter out;
  out << doc;
  return header + out.c_str() + "\n";
}

}  // namespace

std::string generated_scene_name(std::uint64_t seed) { return fmt::format("gen_{:07d}", seed); }

std::string fixtures_summary(const SceneSpec& spec) {
  std::string out;
  for (const auto& f : spec.fixtures) {
    const std::string where = to_string(f.mount) == "floor" ? "floor" : fmt::format("{:.2f}", f.height_m);
    out += fmt::format("{}{}/{}@{}", out.empty() ? "" : ";", f.kind, to_string(f.material), where);
  }
  return out;
}

GeneratedScene generate_scene(const GeneratorConfig& c, std::uint64_t seed) {
  GeneratedScene g;
  g.seed = seed;
  const std::string name = generated_scene_name(seed);
  const std::string label = fmt::format("{} (generated by {}, seed {})", name, c.source_file, seed);
  const std::string header =
      fmt::format("# doorsim scene generated by scenes/generators/{}.yaml, seed {}\n", c.name, seed);
  // Each part of the scene has its own sub-seed, and each redraw of it the next one.
  int attempt_counter = 0;
  const auto draw_for = [&](int part, int attempt) { return Draw(hash_of(seed, 0x9e4e, static_cast<std::uint64_t>(part), static_cast<std::uint64_t>(attempt))); };
  const auto fits = [&](const std::string& text, std::string* why) {
    try {
      build_scene(parse_scene_spec(text, label));
      return true;
    } catch (const InputError& e) {
      if (why) *why = e.what();
      return false;
    }
  };

  // The shell: wall, floor, opening, leaf, casing (always fits: ranges are the spec's own).
  Draw d = draw_for(0, 0);
  Layout lay;
  YAML::Node root;
  root["name"] = name;
  root["family"] = name;
  lay.door = !d.p(c.p_no_door);
  root["description"] = lay.door ? fmt::format("generated door, seed {}", seed) : fmt::format("generated wall, seed {}", seed);
  lay.wall_width = std::stod(num(d.u(c.wall_width_m)));
  lay.wall_height = std::stod(num(d.u(2.5, 2.9)));
  YAML::Node wall;
  wall["width"] = num(lay.wall_width);
  wall["height"] = num(lay.wall_height);
  wall["thickness"] = num(d.u(0.1, 0.2));
  wall["color"] = tinted(d, d.u(c.wall_grey), 0.08);
  wall["material"] = d.pick(c.wall_material);
  root["wall"] = wall;
  YAML::Node floor;
  floor["color"] = tinted(d, d.u(c.floor_grey), 0.15);
  root["floor"] = floor;
  if (lay.door) {
    lay.door_width = std::stod(num(d.u(c.door_width_m)));
    lay.door_height = std::stod(num(d.u(c.door_height_m)));
    lay.s = d.p(0.5) ? 1.0 : -1.0;
    YAML::Node door;
    door["width"] = num(lay.door_width);
    door["height"] = num(lay.door_height);
    door["thickness"] = num(d.u(c.door_thickness_m));
    door["recess"] = num(d.u(c.recess_m));
    if (d.p(c.p_ajar)) door["ajar_deg"] = num(d.u(c.ajar_deg));
    door["hinge_side"] = lay.s > 0 ? "left" : "right";
    door["color"] = tinted(d, d.u(c.door_grey), 0.3);
    door["material"] = d.pick(c.door_material);
    // A black door looks black: the colour image agrees with the IR albedo the sensor model uses.
    if (door["material"].as<std::string>() == "dark") door["color"] = colour(0.06, 0.06, 0.06);
    if (door["material"].as<std::string>() == "glass") door["color"] = colour(0.75, 0.85, 0.9);
    root["door"] = door;
    YAML::Node frame;
    lay.casing = d.p(c.p_casing) ? std::stod(num(d.u(c.casing_width_m))) : 0.0;
    frame["width"] = num(lay.casing);
    frame["depth"] = num(d.u(c.casing_depth_m));
    frame["color"] = tinted(d, d.u(0.2, 0.95), 0.15);
    root["frame"] = frame;
  }
  std::vector<YAML::Node> fixtures;
  std::string why;
  if (!fits(emit(root, fixtures, header), &why)) {
    throw InputError(c.source_file, "seed", std::to_string(seed), "the drawn door does not fit its wall: " + why);
  }

  // Each fixture: drawn inside the room it has; a draw that still does not fit is drawn again.
  const auto add = [&](int part, const auto& place) {
    for (int attempt = 0;; ++attempt) {
      if (attempt > c.max_redraws) {
        throw InputError(c.source_file, "seed", std::to_string(seed),
                         fmt::format("part {} did not fit in {} draws (last: {}): the config's ranges cannot fit", part,
                                     c.max_redraws, why.empty() ? "no room on its surface" : why));
      }
      Draw pd = draw_for(part, attempt);
      Placed p = place(pd);
      if (p.ok) {
        fixtures.push_back(p.node);
        if (fits(emit(root, fixtures, header), &why)) return;
        fixtures.pop_back();
      }
      ++attempt_counter;
    }
  };
  int part = 1;
  Draw counts = draw_for(100000, 0);
  if (lay.door && !counts.p(c.p_no_handle)) {
    add(part++, [&](Draw& pd) { return place_handle(c, pd, lay); });
    lay.has_handle = true;
  }
  const int n_look = counts.count(c.look_alikes), n_clutter = counts.count(c.clutter);
  for (int i = 0; i < n_look; ++i) add(part++, [&](Draw& pd) { return place_look_alike(c, pd, lay); });
  if (!kinds_of_role(KindRole::kClutter).empty())
    for (int i = 0; i < n_clutter; ++i) add(part++, [&](Draw& pd) { return place_clutter(c, pd, lay); });

  g.yaml = emit(root, fixtures, header);
  g.spec = parse_scene_spec(g.yaml, label);
  g.spec.name = name;
  g.redraws = attempt_counter;
  return g;
}

}  // namespace doorsim::scenes
