#pragma once
// Synthetic training data (thesis 6.2, 7.1): render catalog scenes through the sensor model from
// poses over an approach envelope, run the detector, label every candidate from scene truth
// (Type 1 or 2 within 5 cm of a handle of that type, Type 0 otherwise; a candidate on a handle but
// more than 5 cm from its grasp point is left out) and write its shadow image
// into OUT/{train,val,test}/{type0,type1,type2}/, with a manifest row per image.
//
// Deterministic from the config's seed whatever the thread count (every view's draws come from
// a hash of seed, scene, variant and view), resumable (each finished view leaves a record; a
// rerun skips those made from the same inputs and redoes the others), and the manifest is assembled in view order at the end.
#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "doorsim/perception/detector_params.h"

namespace doorsim::scenarios {

struct DatasetConfig {
  std::string source_file;
  std::uint64_t seed = 2014;
  std::string sensor = "xtion";
  int variants_per_scene = 3;
  std::map<std::string, int> views_per_variant = {{"train", 8}, {"val", 4}, {"test", 4}};
  double distance_min_m = 0.7, distance_max_m = 1.5;
  double lateral_min_m = -0.3, lateral_max_m = 0.3;
  double yaw_min_deg = -40, yaw_max_deg = 40;
  double head_jitter_deg = 4;
  std::map<std::string, std::string> split_of_family;  ///< family → train / val / test
  std::vector<std::string> scenes;                     ///< empty: every catalog scene of a listed family
  /// Generated scenes (`generated: {config: default, train: [first, last], val: ..., test: ...}`,
  /// seeds inclusive, scenes/generators/README.md): each seed is one design, rendered as it is
  /// (one variant), with the views per variant of its split. The ranges never overlap.
  std::string generator = "default";
  /// `generated.train_config: NAME`: the generator config the train split's seeds are drawn with
  /// instead of `config` (hard negatives: more look-alikes for the members to learn from, while
  /// val, which sets the margins, and test keep the design space runs see). Empty: `config`.
  std::string train_generator;
  /// `generated.val_config: NAME`: the same for the val split's seeds (the split the margins are
  /// chosen on: with look-alikes as common as the hard ones of a suite, their errors show there).
  /// Empty: `config`.
  std::string val_generator;
  std::map<std::string, std::pair<std::uint64_t, std::uint64_t>> generated_seeds;  ///< split → [first, last]
  std::map<std::string, int> generated_views;  ///< split → views per generated scene (default: views_per_variant)
  /// `head: look_at_handle` (default: the handle, or the door centre, with ±head_jitter_deg) or
  /// `door_prior` (as suites aim by default: the door from its map, with the prior's error).
  bool head_door_prior = false;
  /// `extrinsics_error: {angle_deg, offset_m}`: the detector is given the nominal camera pose, as
  /// in a suite run (default: none, the exact pose).
  double extrinsics_angle_deg = 0.0, extrinsics_offset_m = 0.0;
  /// `max_type0_per_view: N`: at most N Type 0 candidates of a view are kept, a seeded subset
  /// (0: all). Generated scenes' clutter gives tens of candidates a view.
  int max_type0_per_view = 0;
  /// `type0_plausible_first: true`: that subset takes first the Type 0 candidates of a handle's
  /// size (those the handle-geometry check lets through as Type 1 or 2, which a run classifies),
  /// then the rest (which a run answers without the classifier), each group in seeded order.
  bool type0_plausible_first = false;
  /// `height_images: true`: each candidate's height image (DetectorParams::height_image) is written
  /// too, at OUT/height/ + its shadow image's path (ensemble::height_image_path), for members that
  /// read it (HOGH, COVH). The shadow images are the same either way.
  bool height_images = false;
  /// `detector: FILE` (a detector parameters file as for `detect --params` or a suite's
  /// `detector:`, relative to the config): the candidates are found with those parameters instead
  /// of the defaults, so an ensemble can be trained on what a run with them classifies. Its
  /// contents are part of every view record's fingerprint, and generate_dataset copies it to
  /// OUT/detector.yaml (dataset_detector_params). Empty: the defaults.
  std::string detector_file;
};

/// Reads a dataset config; unknown keys, bad ranges, a family in two splits or a scene of no
/// split are InputErrors naming the file and key.
DatasetConfig load_dataset_config(const std::filesystem::path& file);
std::filesystem::path default_dataset_config();

struct DatasetSummary {
  int views = 0;           ///< views in the dataset
  int views_resumed = 0;   ///< already done by an earlier run (a record of this run's fingerprint)
  int views_redone = 0;    ///< with a record of other inputs (config, scene, sensor profile, program): run again
  int variant_redraws = 0; ///< scene-variant jitters that did not build and were drawn again (this run's views)
  int images = 0;
  std::map<std::string, std::map<std::string, int>> counts;  ///< split → label → images
  double seconds = 0.0;
};

/// Progress: views done of views total.
using Progress = std::function<void(int done, int total)>;

/// Each view's record (OUT/.views/NNNNNN.csv) starts with `#fingerprint,HEX`: a hash of the
/// config file's contents and settings, the sensor profile file, the scene's file (or the
/// generator config), `program` (the CLI passes its version) and this executable. A rerun reuses
/// a record only with the same fingerprint; any other is redone (its images removed first) and
/// counted in views_redone.
DatasetSummary generate_dataset(const DatasetConfig& config, const std::filesystem::path& out, int jobs,
                                const Progress& progress = {}, const std::string& program = "");

/// The file in a dataset folder that holds the detector parameters its candidates were found
/// with: a copy of the config's `detector:` file, absent when the config had none.
inline constexpr const char* kDatasetDetectorFile = "detector.yaml";

/// The detector parameters a dataset's candidates were found with (DIR/detector.yaml, or the
/// defaults when it has none; a bad file is an InputError naming it). `ensemble` and `train`
/// apply this detector's geometry checks to the dataset's candidates, margins included, so that
/// they are those of a run with these parameters.
perception::DetectorParams dataset_detector_params(const std::filesystem::path& dataset);

}  // namespace doorsim::scenarios
