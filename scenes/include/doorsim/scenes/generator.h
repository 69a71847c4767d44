#pragma once
// The scene generator: a seeded design space of doors, walls, handles, look-alikes and clutter,
// drawn into ordinary scene specs (the catalogue's YAML format), so every generated door can be
// exported, rendered, put in a suite and shared like a catalogue one.
//
// A generated scene is a pure function of (config, seed): its name and family are
// `gen_<seed>` (seven digits), one design per seed, so splits by family stay disjoint and a seed
// range names a set of designs. Seed ranges are reserved project-wide, whatever the config
// (scenes/generators/README.md): the exam's range is used by nothing else.
//
// Every draw is checked by building the scene (scene_builder's fit checks); a draw that does not
// fit is redrawn from the next sub-seed, never dropped, and the redraws are counted.
#include <cstdint>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "doorsim/scenes/scene_spec.h"

namespace doorsim::scenes {

/// A closed interval [lo, hi] a value is drawn from uniformly (lo == hi: a constant).
struct Range {
  double lo = 0.0, hi = 0.0;
};

/// Probability of each choice, by name; weights need not sum to 1 (they are normalized).
using Weights = std::vector<std::pair<std::string, double>>;

struct GeneratorConfig {
  std::string source_file;  ///< for error messages
  std::string name;         ///< the config's stem ("default")

  // The wall and floor.
  double p_no_door = 0.1;  ///< a plain wall with no opening
  Range wall_width_m{3.0, 5.0};
  Range wall_grey{0.35, 0.95};  ///< base brightness of the wall colour; hue jitter ±0.08
  Weights wall_material{{"matte", 3}, {"painted", 2}};
  Range floor_grey{0.2, 0.6};

  // The opening and the leaf.
  Range door_width_m{0.7, 1.0};
  Range door_height_m{1.95, 2.15};
  Range door_thickness_m{0.035, 0.05};
  Range recess_m{0.0, 0.04};
  double p_casing = 0.6;
  Range casing_width_m{0.04, 0.1};
  Range casing_depth_m{0.008, 0.03};
  double p_ajar = 0.2;           ///< the leaf stands open by ajar_deg
  Range ajar_deg{3.0, 30.0};
  Weights door_material{{"painted", 3}, {"matte", 2}, {"brushed", 1}, {"glass", 0.25}, {"dark", 0.25}};
  Range door_grey{0.1, 0.95};

  // The handle.
  double p_no_handle = 0.3;     ///< doors with no handle (at least a quarter)
  Weights handle_kinds;          ///< empty: every handle kind, equally
  Weights handle_material{{"matte", 1}, {"painted", 1}, {"brushed", 1}, {"chrome", 1}, {"dark", 0.4}};
  Range handle_height_m{0.85, 1.10};
  Range backset_m{0.055, 0.075};       ///< knobs and levers (a grasp point)
  Range pull_backset_m{0.10, 0.30};  ///< handles with a graspable span (pull bars, D pulls)

  // Look-alikes (door- and wall-mounted Type 0 fixtures) and clutter (furniture, objects).
  std::pair<int, int> look_alikes{0, 5};  ///< count, drawn uniformly
  Weights look_alike_kinds;               ///< empty: every look-alike kind, equally
  double p_near_handle = 0.4;             ///< a look-alike placed at handle height beside the handle
  Weights look_alike_material{{"matte", 1}, {"painted", 1}, {"brushed", 1}, {"chrome", 1}, {"dark", 0.4}};
  std::pair<int, int> clutter{0, 3};
  Weights clutter_kinds;  ///< empty: every clutter kind, equally

  int max_redraws = 50;  ///< per scene; past it the config is an input error (it cannot fit)
};

/// Reads a generator config (scenes/generators/*.yaml); unknown keys, empty or inverted ranges,
/// probabilities outside [0, 1] and unknown kinds or materials are InputErrors naming the key.
GeneratorConfig load_generator_config(const std::filesystem::path& file);
/// A config name ("default") resolves to scenes/generators/NAME.yaml; anything else is a path.
GeneratorConfig resolve_generator_config(const std::string& name_or_file);
std::filesystem::path generators_dir();

struct GeneratedScene {
  std::uint64_t seed = 0;
  SceneSpec spec;    ///< as parsed back from `yaml` (so it is exactly what the file gives)
  std::string yaml;  ///< the scene spec file's text
  int redraws = 0;   ///< draws that did not fit and were drawn again
};

/// `gen_0001234`.
std::string generated_scene_name(std::uint64_t seed);

/// One scene from the seed; the same config and seed give the same bytes.
GeneratedScene generate_scene(const GeneratorConfig& config, std::uint64_t seed);

struct GenerateSummary {
  int scenes = 0, doors = 0, with_handle = 0, redraws = 0;
  std::vector<std::pair<std::string, int>> handles_by_kind;  ///< sorted by kind
};

/// Writes scenes first_seed … first_seed + count − 1 into `dir` as gen_NNNNNNN.yaml (atomically)
/// and `dir`/index.csv: scene, family, seed, door, handle, handle_material, fixtures, redraws.
GenerateSummary write_generated_scenes(const GeneratorConfig& config, std::uint64_t first_seed, int count,
                                       const std::filesystem::path& dir);

/// A one-line description of a scene's fixtures for index files: `kind/material@height_m;...`.
std::string fixtures_summary(const SceneSpec& spec);

}  // namespace doorsim::scenes
