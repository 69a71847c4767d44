#pragma once
// The thesis's training protocol over a grid of configurations (feature × PCA × classifier, per
// type one-vs-all, k-fold cross-validation on the training split), reading a dataset folder
// written by `doorsim dataset` and writing results.csv, summary.csv, tables.md and
// misclassified.csv.
#include <cstdint>
#include <filesystem>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "doorsim/ensemble/classifier.h"
#include "doorsim/ensemble/features.h"

namespace doorsim::ensemble {

struct Grid {
  std::vector<FeatureKind> features;
  std::vector<double> retained_variance;  ///< 0.75, 0.85, 0.99, 1.0 (= no PCA)
  std::vector<ClassifierSpec> classifiers;
  std::vector<int> types = {0, 1, 2};
  int folds = 10;
  std::uint64_t seed = 1;
};

/// "quick" (a handful of configurations), "thesis" (3 × 4 × 13 per type) or a YAML file.
Grid load_grid(const std::string& name_or_file);

/// A candidate's measured geometry, from the manifest: what a check outside the ensemble (the
/// handle-geometry check) decides on.
struct CandidateGeometry {
  bool specular = false;                               ///< a hole, not a solid cluster
  double extent_x_m = 0, extent_y_m = 0, extent_z_m = 0;  ///< width, height, depth off the door
  /// Along the door from the grasp point to the door edge the side estimator found (NaN: none
  /// within its reach). Recorded since session 10: manifests without the column leave
  /// edge_recorded false, and the door-context check is not applied to them.
  double edge_distance_m = std::numeric_limits<double>::quiet_NaN();
  bool edge_recorded = false;
  /// How far the grasp point lies beyond the map's door opening, across the wall (negative
  /// inside; NaN: no door, or a view not aimed from the map). Recorded since session 17; NaN in
  /// older manifests, where the door-opening check is not applied.
  double beyond_opening_m = std::numeric_limits<double>::quiet_NaN();
  /// A solid candidate's outermost layer, its smaller in-plane side (Candidate::top_extent_m).
  /// Recorded since session 19; NaN where not measured or in older manifests (no check then).
  double top_width_m = std::numeric_limits<double>::quiet_NaN();
  /// A hole's returns in front of its door (Candidate::glint_px). Recorded since session 23; -1
  /// for solid candidates and in older manifests (no glint check then).
  int glint_px = -1;
};

struct LabelledImages {
  std::vector<std::string> files;  ///< relative to the dataset folder
  std::vector<int> types;          ///< 0, 1, 2
  std::vector<CandidateGeometry> geometry;  ///< per image; empty when the manifest has no extents
  /// Per image, its scene variant (the manifest's scene and variant) as a dense id 0, 1, … in
  /// order of first appearance in the split: the unit every fold keeps whole (its views are
  /// near-copies of each other).
  std::vector<int> groups;
  std::vector<std::string> group_names;  ///< "scene/variant" of each id
  /// Per image: a candidate on a handle but more than 5 cm from its grasp point (labelled Type 0;
  /// only the test split has them). All false for a manifest without the column.
  std::vector<bool> off_grasp;
  /// Per image, the door it competes for in its view: a dense id of scene, variant, view and the
  /// manifest's door plane (`plane`, recorded since session 22). Empty for a manifest without it.
  std::vector<int> doors;
};

/// Images of one split from DIR/manifest.csv; a missing or malformed manifest is an InputError.
LabelledImages read_split(const std::filesystem::path& dataset, const std::string& split);

/// The images (grayscale) of `files`, relative to `dataset`, read in parallel; an unreadable one
/// is an InputError naming it.
std::vector<cv::Mat> read_images(const std::filesystem::path& dataset, const std::vector<std::string>& files);
/// Where a dataset keeps a candidate's height image (a `height_images: true` dataset): under
/// `height/`, at the shadow image's path ("height/train/type1/….png").
std::filesystem::path height_image_path(const std::string& file);
/// read_images with each shadow image's height image as its second channel (candidate_channels);
/// a missing one is an InputError naming it and saying how to make it.
std::vector<cv::Mat> read_images_with_height(const std::filesystem::path& dataset, const std::vector<std::string>& files);

struct ConfigResult {
  int type = 0;
  FeatureKind feature = FeatureKind::kHog;
  double retained_variance = 1.0;
  ClassifierSpec classifier;
  double mean_f05 = 0, std_f05 = 0, mean_ppv = 0, mean_tpr = 0, mean_acc = 0;
  bool single_class = false;
  std::vector<double> fold_f05;            ///< validation F0.5 of each fold
  std::vector<std::string> misclassified;  ///< images (relative to the dataset) any fold got wrong
  int dims = 0;                            ///< values per sample after normalization and PCA
  std::size_t model_bytes = 0;             ///< the classifier's parameters in memory
  std::size_t reduction_bytes = 0;         ///< normalization and PCA axes in memory
  double seconds = 0;                      ///< wall time of the configuration's cross-validation
  /// "HOG-75-KNN-3", the thesis's naming.
  std::string id() const;
};

/// Reads a grid's summary.csv, results.csv and misclassified.csv back (to run the ensemble
/// protocol on a finished grid); a missing or malformed file is an InputError.
std::vector<ConfigResult> read_grid_results(const std::filesystem::path& dir);

/// Whether the grid in `dir` was run on the dataset whose manifest is `manifest`, with folds by
/// scene variant: its dataset.yaml (written by run_grid: the manifest's hash and the fold
/// method) against the manifest's hash. A mismatch is an InputError naming dir/dataset.yaml and
/// both hashes; a grid without the record (from before the folds were grouped) is one too.
void verify_grid_dataset(const std::filesystem::path& dir, const std::filesystem::path& manifest);

using TrainProgress = std::function<void(int done, int total)>;

/// Runs the grid on the dataset's training split and writes the reports into `out`, and
/// out/dataset.yaml (the manifest's hash, the fold method: what verify_grid_dataset checks).
std::vector<ConfigResult> run_grid(const std::filesystem::path& dataset, const Grid& grid,
                                   const std::filesystem::path& out, int jobs, const TrainProgress& progress = {});

}  // namespace doorsim::ensemble
