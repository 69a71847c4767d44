#include "doorsim/scenarios/suite.h"

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <functional>
#include <sstream>

#include "doorsim/core/hash.h"
#include "doorsim/core/input_error.h"
#include "doorsim/core/yaml_node.h"
#include "doorsim/scenarios/provenance.h"
#include "doorsim/scenarios/view_perturbation.h"
#include "doorsim/scenes/catalog.h"
#include "doorsim/scenes/fixture_kinds.h"
#include "doorsim/scenes/generator.h"

namespace doorsim::scenarios {
namespace fs = std::filesystem;

bool Gates::any() const {
  return max_fp_rate || min_recall || max_grasp_median_m || max_grasp_p95_m || max_wrong_type_rate || min_side_accuracy ||
         min_recall_lower_bound || !by_kind.empty() || !by_finish.empty();
}

std::string HeadSpec::text() const {
  switch (mode) {
    case Mode::kDoorPrior: return "door_prior";
    case Mode::kLookAtHandle: return "look_at_handle";
    case Mode::kLookAtDoor: return "look_at_door";
    case Mode::kJoints: break;
  }
  return fmt::format("[{}, {}]", pan_deg, tilt_deg);
}

namespace {

// by_kind / by_finish: {NAME: {min_recall: R, min_recall_lower_bound: R}}, NAME checked by `known`.
void parse_handle_gates(const YamlNode& n, std::map<std::string, HandleGates>& out,
                        const std::function<bool(const std::string&)>& known, const std::string& what) {
  if (!n.is_map()) n.fail("expected {" + what + ": {min_recall: R, min_recall_lower_bound: R}, ...}");
  for (const std::string& name : n.keys()) {
    if (!known(name)) n.fail_key(name, "not a " + what);
    const YamlNode g = n[name];
    if (!g.is_map()) g.fail("expected {min_recall: R, min_recall_lower_bound: R}");
    g.allow_only({"min_recall", "min_recall_lower_bound"});
    HandleGates& h = out[name];
    if (g.has("min_recall")) h.min_recall = g.number("min_recall", 0, 1);
    if (g.has("min_recall_lower_bound")) h.min_recall_lower_bound = g.number("min_recall_lower_bound", 0, 1);
  }
}

bool is_handle_kind(const std::string& name) {
  const scenes::FixtureKind* k = scenes::find_fixture_kind(name);
  return k && scenes::is_handle(k->cls);
}

bool is_finish(const std::string& name) { return scenes::material_from_string(name).has_value(); }

Gates parse_gates(const YamlNode& n, Gates g) {
  n.allow_only({"max_fp_rate", "min_recall", "min_recall_lower_bound", "max_grasp_error_m", "max_wrong_type_rate",
                "min_side_accuracy", "by_kind", "by_finish"});
  if (n.has("max_fp_rate")) g.max_fp_rate = n.number("max_fp_rate", 0, 1);
  if (n.has("min_recall")) g.min_recall = n.number("min_recall", 0, 1);
  if (n.has("min_recall_lower_bound")) g.min_recall_lower_bound = n.number("min_recall_lower_bound", 0, 1);
  if (n.has("by_kind")) parse_handle_gates(n["by_kind"], g.by_kind, is_handle_kind, "handle kind");
  if (n.has("by_finish")) parse_handle_gates(n["by_finish"], g.by_finish, is_finish, "finish (matte, painted, brushed, chrome)");
  if (n.has("max_wrong_type_rate")) g.max_wrong_type_rate = n.number("max_wrong_type_rate", 0, 1);
  if (n.has("min_side_accuracy")) g.min_side_accuracy = n.number("min_side_accuracy", 0, 1);
  if (n.has("max_grasp_error_m")) {
    const YamlNode e = n["max_grasp_error_m"];
    if (!e.is_map()) e.fail("expected {median: M, p95: M} in metres");
    e.allow_only({"median", "p95"});
    if (e.has("median")) g.max_grasp_median_m = e.number("median", 0, 1);
    if (e.has("p95")) g.max_grasp_p95_m = e.number("p95", 0, 1);
  }
  return g;
}

HeadSpec parse_head(const YamlNode& n) {
  static const char* kExpected = "expected door_prior, look_at_handle, look_at_door or [pan_deg, tilt_deg]";
  HeadSpec h;
  if (n.is_scalar()) {
    const std::string s = n.as_string();
    if (s == "door_prior") return h;
    if (s == "look_at_handle") {
      h.mode = HeadSpec::Mode::kLookAtHandle;
      return h;
    }
    if (s == "look_at_door") {
      h.mode = HeadSpec::Mode::kLookAtDoor;
      return h;
    }
    n.fail(kExpected);
  }
  if (!n.is_sequence() || n.size() != 2) n.fail(kExpected);
  h.mode = HeadSpec::Mode::kJoints;
  h.pan_deg = n.at(0).as_number(-180, 180);
  h.tilt_deg = n.at(1).as_number(-90, 90);
  return h;
}

// [from, to, count] → count values from `from` to `to` inclusive.
std::vector<double> parse_axis(const YamlNode& n, double lo, double hi) {
  if (!n.is_sequence() || (n.size() != 3 && n.size() != 1)) n.fail("expected [from, to, count] or [value]");
  const double from = n.at(0).as_number(lo, hi);
  if (n.size() == 1) return {from};
  const double to = n.at(1).as_number(lo, hi);
  const double count = n.at(2).as_number(1, 1000);
  if (std::floor(count) != count) n.at(2).fail("expected a whole number of steps");
  if (to < from) n.at(1).fail("the range's end is below its start");
  if (count == 1 && to != from) n.at(2).fail("one step cannot span a range: use [value] or a count of at least 2");
  std::vector<double> out;
  for (int i = 0; i < static_cast<int>(count); ++i) out.push_back(count == 1 ? from : from + (to - from) * i / (count - 1));
  return out;
}

// Poses drawn uniformly over an envelope, from the suite's seed and the scenario's name.
void parse_random_approach(const YamlNode& w, ScenarioSpec& s, std::uint64_t seed) {
  if (!w.is_map()) w.fail("expected {count: N, distance_m: [from, to], lateral_m: [from, to], yaw_deg: [from, to]}");
  w.allow_only({"count", "distance_m", "lateral_m", "yaw_deg"});
  const int count = w.integer_or("count", 0, 1, 100000);
  if (!w.has("count")) w.fail_key("count", "a random approach needs its count of poses");
  const auto range = [&](const char* key, double lo, double hi, std::pair<double, double> fallback) {
    const auto v = w.numbers_or(key, {fallback.first, fallback.second}, lo, hi);
    if (v[1] < v[0]) w.fail_key(key, "the range's end is below its start");
    return std::make_pair(v[0], v[1]);
  };
  const auto d = range("distance_m", 0.3, 5.0, {0.7, 1.5}), l = range("lateral_m", -2.0, 2.0, {0.0, 0.0}),
             y = range("yaw_deg", -80, 80, {0.0, 0.0});
  std::uint64_t name_hash = 0;
  for (char c : s.name) name_hash = mix64(name_hash ^ static_cast<unsigned char>(c));
  const auto draw = [&](int i, int axis, std::pair<double, double> r) {
    const double u = static_cast<double>(hash_of(seed, name_hash, static_cast<std::uint64_t>(i), 0xa9 + axis) >> 11) * 0x1.0p-53;
    return r.first + (r.second - r.first) * u;
  };
  for (int i = 0; i < count; ++i) {
    const double yaw_deg = std::round(draw(i, 2, y) * 100) / 100;
    s.poses.push_back({std::round(draw(i, 0, d) * 1e4) / 1e4, std::round(draw(i, 1, l) * 1e4) / 1e4, yaw_deg * M_PI / 180.0});
    s.pose_yaw_deg.push_back(yaw_deg);
  }
  s.is_sweep = false;
}

void parse_approach(const YamlNode& n, ScenarioSpec& s, std::uint64_t seed) {
  if (!n.is_map()) n.fail("expected {sweep: {...}}, {poses: [...]} or {random: {...}}");
  n.allow_only({"sweep", "poses", "random"});
  if (static_cast<int>(n.has("sweep")) + static_cast<int>(n.has("poses")) + static_cast<int>(n.has("random")) != 1) {
    n.fail("give exactly one of sweep, poses and random");
  }
  s.poses.clear();
  s.pose_yaw_deg.clear();
  if (n.has("random")) return parse_random_approach(n["random"], s, seed);
  if (n.has("poses")) {
    const YamlNode p = n["poses"];
    if (!p.is_sequence() || p.size() == 0) p.fail("expected a list of [distance_m, lateral_m, yaw_deg]");
    for (std::size_t i = 0; i < p.size(); ++i) {
      const YamlNode q = p.at(i);
      if (!q.is_sequence() || q.size() != 3) q.fail("expected [distance_m, lateral_m, yaw_deg]");
      const double yaw_deg = q.at(2).as_number(-80, 80);
      s.poses.push_back({q.at(0).as_number(0.3, 5.0), q.at(1).as_number(-2.0, 2.0), yaw_deg * M_PI / 180.0});
      s.pose_yaw_deg.push_back(yaw_deg);
    }
    s.is_sweep = false;
    return;
  }
  const YamlNode w = n["sweep"];
  if (!w.is_map()) w.fail("expected {distance_m: [from, to, count], lateral_m: [...], yaw_deg: [...]}");
  w.allow_only({"distance_m", "lateral_m", "yaw_deg"});
  const auto axis = [&](const char* key, double lo, double hi, double fallback) {
    return w.has(key) ? parse_axis(w[key], lo, hi) : std::vector<double>{fallback};
  };
  if (!w.has("distance_m")) w.fail_key("distance_m", "a sweep needs its distances");
  const auto d = axis("distance_m", 0.3, 5.0, 1.0), l = axis("lateral_m", -2.0, 2.0, 0.0), y = axis("yaw_deg", -80, 80, 0.0);
  for (double dv : d)
    for (double yv : y)
      for (double lv : l) {
        s.poses.push_back({dv, lv, yv * M_PI / 180.0});
        s.pose_yaw_deg.push_back(yv);
      }
  s.is_sweep = true;
  s.sweep_distances_m = d;
  s.sweep_yaws_deg = y;
}

struct Defaults {
  std::optional<YamlNode> approach, head;
  int repeats = 1;
  Gates gates;
};

ScenarioSpec parse_scenario(const YamlNode& n, const Defaults& d, const std::string& scene_name, const SuiteSpec& suite,
                            const scenes::GeneratedScene* generated = nullptr) {
  ScenarioSpec s;
  if (generated) {
    s.scene = generated->spec;
    s.scene_yaml = generated->yaml;
    s.scene_ref = generated->spec.name;
  } else if (n.has("spec")) {
    const YamlNode spec = n["spec"];
    if (!spec.is_map()) spec.fail("expected an inline scene spec (a map, as in scenes/catalog/*.yaml)");
    std::stringstream text;
    text << spec.raw();
    s.scene = scenes::parse_scene_spec(text.str(), suite.file + ": " + spec.path());
    s.scene_yaml = text.str();
    s.scene_ref = "<inline>";
  } else {
    s.scene_ref = scene_name;
    try {
      s.scene = scenes::resolve_scene(scene_name);
    } catch (const InputError& e) {
      n.fail_key(n.has("scene") ? "scene" : "scenes", std::string("'") + scene_name + "': " + e.what());
    }
  }
  s.name = n.has("name") && !n.has("scenes") && !generated ? n.string("name") : s.scene.name;
  s.provenance = provenance_of(s.scene);
  if (n.has("approach")) {
    parse_approach(n["approach"], s, suite.seed);
  } else if (d.approach) {
    parse_approach(*d.approach, s, suite.seed);
  } else {
    s.poses = {{1.0, 0.0, 0.0}};
    s.pose_yaw_deg = {0.0};
  }
  s.head = n.has("head") ? parse_head(n["head"]) : (d.head ? parse_head(*d.head) : HeadSpec{});
  s.repeats = n.integer_or("repeats", d.repeats, 1, 10000);
  s.gates = n.has("gates") ? parse_gates(n["gates"], d.gates) : d.gates;
  return s;
}

}  // namespace

SuiteSpec load_suite(const fs::path& file) {
  const YamlNode root = YamlNode::load_file(file);
  SuiteSpec suite;
  suite.file = file.string();
  suite.hash = fmt::format("{:016x}", file_fingerprint(file));
  if (!root.is_map()) root.fail("expected a suite (a map with suite, seed, scenarios, ...)");
  root.allow_only({"suite", "seed", "sensor", "model", "detector", "defaults", "gates", "scenarios", "description",
                   "head_prior", "extrinsics_error"});
  if (root.has("detector")) {
    const std::string name = root.string_or("detector", "");
    const fs::path params = file.parent_path() / name;
    if (name.empty() || !fs::is_regular_file(params)) root["detector"].fail("no such detector parameters file: " + params.string());
    suite.detector_file = params.string();
    suite.detector = perception::load_detector_params(params);
    // The parameters decide the results: resumed records and shards of other parameters never mix.
    suite.hash = fmt::format("{:016x}", hash_of(file_fingerprint(file), file_fingerprint(params)));
  }
  suite.name = root.string_or("suite", file.stem().string());
  suite.seed = static_cast<std::uint64_t>(root.number_or("seed", 1, 0, 9e15));
  suite.sensor = root.string_or("sensor", suite.sensor);
  suite.model = root.string_or("model", suite.model);
  if (root.has("gates")) suite.gates = parse_gates(root["gates"], {});
  if (root.has("head_prior")) {
    const YamlNode h = root["head_prior"];
    if (!h.is_map()) h.fail("expected {along_m: M, height_m: M}");
    h.allow_only({"along_m", "height_m"});
    suite.head_prior.along_m = h.number_or("along_m", suite.head_prior.along_m, 0, 0.5);
    suite.head_prior.height_m = h.number_or("height_m", suite.head_prior.height_m, 0, 0.5);
  }
  if (root.has("extrinsics_error")) suite.extrinsics_error = read_extrinsics_error(root["extrinsics_error"], suite.extrinsics_error);
  Defaults d;
  if (root.has("defaults")) {
    const YamlNode dn = root["defaults"];
    dn.allow_only({"approach", "head", "repeats", "gates"});
    if (dn.has("approach")) {
      ScenarioSpec probe;
      parse_approach(dn["approach"], probe, suite.seed);  // validated once, here
      d.approach = dn["approach"];
    }
    if (dn.has("head")) {
      parse_head(dn["head"]);
      d.head = dn["head"];
    }
    d.repeats = dn.integer_or("repeats", 1, 1, 10000);
    if (dn.has("gates")) d.gates = parse_gates(dn["gates"], {});
  }
  const YamlNode list = root["scenarios"];
  if (!list.is_sequence() || list.size() == 0) list.fail("expected a list of scenarios");
  for (std::size_t i = 0; i < list.size(); ++i) {
    const YamlNode n = list.at(i);
    if (!n.is_map()) n.fail("expected a scenario (a map with scene, approach, head, repeats, gates)");
    n.allow_only({"name", "scene", "scenes", "spec", "generated", "approach", "head", "repeats", "gates"});
    const int given = static_cast<int>(n.has("scene")) + static_cast<int>(n.has("scenes")) + static_cast<int>(n.has("spec")) +
                      static_cast<int>(n.has("generated"));
    if (given != 1) n.fail("give exactly one of scene, scenes, spec and generated");
    if (n.has("generated")) {
      const YamlNode g = n["generated"];
      if (!g.is_map()) g.fail("expected {config: NAME, seeds: [first, last]}");
      g.allow_only({"config", "seeds"});
      scenes::GeneratorConfig config;
      try {
        config = scenes::resolve_generator_config(g.string_or("config", "default"));
      } catch (const InputError& e) {
        g.fail_key("config", e.what());
      }
      const std::vector<double> seeds = g.numbers_or("seeds", {-1, -1}, 0, 9e12);
      if (!g.has("seeds")) g.fail_key("seeds", "missing required key ([first, last])");
      if (seeds[1] < seeds[0] || std::floor(seeds[0]) != seeds[0] || std::floor(seeds[1]) != seeds[1]) {
        g.fail_key("seeds", "expected whole numbers [first, last] with last >= first");
      }
      if (seeds[1] - seeds[0] >= 100000) g.fail_key("seeds", "at most 100,000 scenes in one range");
      const auto first = static_cast<std::uint64_t>(seeds[0]), last = static_cast<std::uint64_t>(seeds[1]);
      suite.generated_seeds.emplace_back(first, last);
      // The scenes are the config's: its text decides the results as much as the suite's does.
      suite.hash = fmt::format("{:016x}", hash_of(std::stoull(suite.hash, nullptr, 16), file_fingerprint(config.source_file)));
      for (std::uint64_t seed = first; seed <= last; ++seed) {
        const scenes::GeneratedScene scene = scenes::generate_scene(config, seed);
        suite.scenarios.push_back(parse_scenario(n, d, "", suite, &scene));
      }
    } else if (n.has("scenes")) {
      const YamlNode names = n["scenes"];
      if (!names.is_sequence() || names.size() == 0) names.fail("expected a list of scene names");
      for (std::size_t k = 0; k < names.size(); ++k) {
        if (!names.at(k).is_scalar()) names.at(k).fail("expected a scene name");
        suite.scenarios.push_back(parse_scenario(n, d, names.at(k).as_string(), suite));
      }
    } else {
      suite.scenarios.push_back(parse_scenario(n, d, n.has("scene") ? n.string("scene") : "", suite));
    }
  }
  for (std::size_t i = 0; i < suite.scenarios.size(); ++i)
    for (std::size_t j = 0; j < i; ++j)
      if (suite.scenarios[i].name == suite.scenarios[j].name) {
        list.fail("two scenarios are named '" + suite.scenarios[i].name + "': give them distinct names");
      }
  return suite;
}

std::vector<ViewSpec> expand_views(const SuiteSpec& suite) {
  std::vector<ViewSpec> out;
  for (std::size_t s = 0; s < suite.scenarios.size(); ++s) {
    const ScenarioSpec& sc = suite.scenarios[s];
    std::uint64_t name_hash = 0;
    for (char c : sc.name) name_hash = mix64(name_hash ^ static_cast<unsigned char>(c));
    for (std::size_t p = 0; p < sc.poses.size(); ++p)
      for (int r = 0; r < sc.repeats; ++r) {
        ViewSpec v;
        v.index = static_cast<int>(out.size());
        v.scenario = static_cast<int>(s);
        v.pose = static_cast<int>(p);
        v.repeat = r;
        // A view's seed depends on its scenario's name, pose and repeat, not on what else the
        // suite holds: adding a scenario leaves the others' views unchanged.
        v.sensor_seed = hash_of(suite.seed, name_hash, p, static_cast<std::uint64_t>(r));
        out.push_back(v);
      }
  }
  return out;
}

std::vector<ViewSpec> shard_views(const std::vector<ViewSpec>& views, int shard, int count) {
  std::vector<ViewSpec> out;
  for (const auto& v : views)
    if (v.index % count == shard) out.push_back(v);
  return out;
}

bool name_matches(const std::string& name, const std::string& pattern) {
  if (pattern.empty()) return true;
  // Iterative glob with backtracking on the last '*'.
  std::size_t n = 0, p = 0, star = std::string::npos, mark = 0;
  while (n < name.size()) {
    if (p < pattern.size() && (pattern[p] == '?' || pattern[p] == name[n])) {
      ++n, ++p;
    } else if (p < pattern.size() && pattern[p] == '*') {
      star = p++;
      mark = n;
    } else if (star != std::string::npos) {
      p = star + 1;
      n = ++mark;
    } else {
      return false;
    }
  }
  while (p < pattern.size() && pattern[p] == '*') ++p;
  return p == pattern.size();
}

}  // namespace doorsim::scenarios
