// Reading a generator config (scenes/generators/*.yaml) strictly: every range within what a scene
// spec accepts, every probability in [0, 1], every kind and material known.
#include <fmt/format.h>

#include "doorsim/core/data_dir.h"
#include "doorsim/core/input_error.h"
#include "doorsim/core/yaml_node.h"
#include "doorsim/scenes/fixture_kinds.h"
#include "doorsim/scenes/generator.h"
#include "generator_kinds.h"

namespace doorsim::scenes {
namespace {

Range read_range(const YamlNode& n, const std::string& key, Range fallback, double lo, double hi) {
  if (!n.has(key)) return fallback;
  const YamlNode r = n[key];
  if (!r.is_sequence() || r.size() != 2) r.fail("expected [from, to]");
  Range out{r.at(0).as_number(lo, hi), r.at(1).as_number(lo, hi)};
  if (out.hi < out.lo) r.fail("the range is inverted (its end is below its start)");
  return out;
}

std::pair<int, int> read_count(const YamlNode& n, const std::string& key, std::pair<int, int> fallback, int hi) {
  if (!n.has(key)) return fallback;
  const Range r = read_range(n, key, {0, 0}, 0, hi);
  if (r.lo != static_cast<int>(r.lo) || r.hi != static_cast<int>(r.hi)) n[key].fail("expected whole numbers");
  return {static_cast<int>(r.lo), static_cast<int>(r.hi)};
}

double read_p(const YamlNode& n, const std::string& key, double fallback) { return n.number_or(key, fallback, 0.0, 1.0); }

// {name: weight, ...}: names from `allowed`; weights >= 0, at least one positive.
Weights read_weights(const YamlNode& n, const std::string& key, Weights fallback, const std::vector<std::string>& allowed,
                     const std::string& what) {
  if (!n.has(key)) return fallback;
  const YamlNode w = n[key];
  if (!w.is_map()) w.fail("expected {" + what + ": weight, ...}");
  Weights out;
  double sum = 0;
  for (const std::string& name : w.keys()) {
    if (std::find(allowed.begin(), allowed.end(), name) == allowed.end()) {
      std::string list;
      for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
      w.fail_key(name, "unknown " + what + " (expected one of " + list + ")");
    }
    const double v = w.number(name, 0.0, 1e6);
    out.emplace_back(name, v);
    sum += v;
  }
  if (out.empty() || sum <= 0) w.fail("needs at least one " + what + " with a positive weight");
  return out;
}

std::vector<std::string> kind_names(KindRole role) {
  std::vector<std::string> out;
  for (const FixtureKind* k : kinds_of_role(role)) out.push_back(k->name);
  return out;
}

}  // namespace

std::filesystem::path generators_dir() { return data_dir() / "scenes" / "generators"; }

GeneratorConfig load_generator_config(const std::filesystem::path& file) {
  const YamlNode root = YamlNode::load_file(file);
  if (!root.is_map()) root.fail("a generator config must be a YAML map");
  root.allow_only({"description", "wall", "floor", "door", "casing", "handle", "look_alikes", "clutter", "max_redraws"});
  GeneratorConfig c;
  c.source_file = file.string();
  c.name = file.stem().string();
  const std::vector<std::string>& materials = material_names();
  if (root.has("wall")) {
    const YamlNode w = root["wall"];
    w.allow_only({"p_no_door", "width_m", "grey", "material"});
    c.p_no_door = read_p(w, "p_no_door", c.p_no_door);
    c.wall_width_m = read_range(w, "width_m", c.wall_width_m, 2.6, 10.0);
    c.wall_grey = read_range(w, "grey", c.wall_grey, 0.0, 1.0);
    c.wall_material = read_weights(w, "material", c.wall_material, materials, "material");
  }
  if (root.has("floor")) {
    const YamlNode f = root["floor"];
    f.allow_only({"grey"});
    c.floor_grey = read_range(f, "grey", c.floor_grey, 0.0, 1.0);
  }
  if (root.has("door")) {
    const YamlNode d = root["door"];
    d.allow_only({"width_m", "height_m", "thickness_m", "recess_m", "p_ajar", "ajar_deg", "material", "grey"});
    c.door_width_m = read_range(d, "width_m", c.door_width_m, 0.7, 1.0);
    c.door_height_m = read_range(d, "height_m", c.door_height_m, 1.9, 2.2);
    c.door_thickness_m = read_range(d, "thickness_m", c.door_thickness_m, 0.02, 0.08);
    c.recess_m = read_range(d, "recess_m", c.recess_m, 0.0, 0.1);
    c.p_ajar = read_p(d, "p_ajar", c.p_ajar);
    c.ajar_deg = read_range(d, "ajar_deg", c.ajar_deg, 0.0, 90.0);
    c.door_material = read_weights(d, "material", c.door_material, materials, "material");
    c.door_grey = read_range(d, "grey", c.door_grey, 0.0, 1.0);
  }
  if (root.has("casing")) {
    const YamlNode f = root["casing"];
    f.allow_only({"p", "width_m", "depth_m"});
    c.p_casing = read_p(f, "p", c.p_casing);
    c.casing_width_m = read_range(f, "width_m", c.casing_width_m, 0.0, 0.2);
    c.casing_depth_m = read_range(f, "depth_m", c.casing_depth_m, 0.002, 0.05);
  }
  if (root.has("handle")) {
    const YamlNode h = root["handle"];
    h.allow_only({"p_none", "kinds", "material", "height_m", "backset_m", "pull_backset_m"});
    c.p_no_handle = read_p(h, "p_none", c.p_no_handle);
    c.handle_kinds = read_weights(h, "kinds", c.handle_kinds, kind_names(KindRole::kHandle), "handle kind");
    c.handle_material = read_weights(h, "material", c.handle_material, materials, "material");
    c.handle_height_m = read_range(h, "height_m", c.handle_height_m, 0.85, 1.10);
    c.backset_m = read_range(h, "backset_m", c.backset_m, 0.03, 0.5);
    c.pull_backset_m = read_range(h, "pull_backset_m", c.pull_backset_m, 0.03, 0.5);
  }
  if (root.has("look_alikes")) {
    const YamlNode l = root["look_alikes"];
    l.allow_only({"count", "kinds", "p_near_handle", "material"});
    c.look_alikes = read_count(l, "count", c.look_alikes, 20);
    c.look_alike_kinds = read_weights(l, "kinds", c.look_alike_kinds, kind_names(KindRole::kLookAlike), "look-alike kind");
    c.p_near_handle = read_p(l, "p_near_handle", c.p_near_handle);
    c.look_alike_material = read_weights(l, "material", c.look_alike_material, materials, "material");
  }
  if (root.has("clutter")) {
    const YamlNode l = root["clutter"];
    l.allow_only({"count", "kinds"});
    c.clutter = read_count(l, "count", c.clutter, 10);
    const std::vector<std::string> names = kind_names(KindRole::kClutter);
    if (l.has("kinds") && names.empty()) l["kinds"].fail("this build has no clutter kinds");
    c.clutter_kinds = read_weights(l, "kinds", c.clutter_kinds, names, "clutter kind");
  }
  c.max_redraws = root.integer_or("max_redraws", c.max_redraws, 1, 10000);
  return c;
}

GeneratorConfig resolve_generator_config(const std::string& name_or_file) {
  const std::filesystem::path p(name_or_file);
  const bool looks_like_file =
      p.extension() == ".yaml" || p.extension() == ".yml" || name_or_file.find('/') != std::string::npos;
  if (looks_like_file) return load_generator_config(p);
  const std::filesystem::path file = generators_dir() / (name_or_file + ".yaml");
  std::error_code ec;  // a name too long for a file name is no such config, not a filesystem_error
  if (name_or_file.empty() || !std::filesystem::exists(file, ec)) {
    throw InputError(generators_dir().string(), "config", "'" + name_or_file + "'",
                     "no such generator config (a name in scenes/generators/, or a path to a .yaml file)");
  }
  return load_generator_config(file);
}

}  // namespace doorsim::scenes
