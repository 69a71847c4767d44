#pragma once
// The whole ensemble protocol on a dataset folder (thesis 7.4, 8.3–8.4, 9.4): selection from a
// finished grid, complementary sets, stacking MLPs with 1 … 11 hidden layers cross-validated on
// the ensemble-training split (`val`, families the members never saw) and chosen by Tukey's HSD,
// the safety operating point, and the evaluation on the test split like thesis table 9.1. Also
// building an ensemble from a fixed configuration (what the protocol chose), which is how the
// default ensemble is made.
#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "doorsim/ensemble/selection.h"
#include "doorsim/ensemble/stacked_ensemble.h"
#include "doorsim/ensemble/training_run.h"

namespace doorsim::ensemble {

/// The default ensemble: $DOORSIM_ENSEMBLE if set, else <data dir>/out/models/default.ensemble.yml.gz
/// (built by `doorsim ensemble`), and the configuration it is built from
/// (<data dir>/ensemble/configs/default.yaml: what the protocol chose).
std::filesystem::path default_ensemble_path();
std::filesystem::path default_ensemble_config();

/// "T1-HOG-75-SVM-RBF" → its MemberSpec (nullopt when malformed).
std::optional<MemberSpec> member_from_id(const std::string& id);

/// What an ensemble is built from: written by the protocol (OUT/ensemble.yaml), read to rebuild.
struct EnsembleConfig {
  std::vector<MemberSpec> members;
  int hidden_layers = 4;
  int folds = 10;
  double min_precision = 0.995;
  std::uint64_t seed = 1;
  bool size_inputs = false;  ///< the stacking MLPs also take the candidates' sizes (size_inputs_row)
  bool edge_input = false;   ///< … and their door-edge distance (`edge_input: true`; needs size_inputs)
  bool nested_margins = false;  ///< StackedEnsemble::Options::nested_margins
  bool one_handle_margins = false;  ///< StackedEnsemble::Options::one_handle_margins (and the test split's operating point)
  KindMargins kind_margins = KindMargins::kNone;  ///< `kind_margins: none | separate | shared`
  int repeats = 1;              ///< StackedEnsemble::Options::repeats (1–10)
  /// `mirror_handles: true`: the members also train on every Type 1/2 training image mirrored
  /// left to right (with_mirrored_handles) — a door of the other hand, seen from the mirrored
  /// approach. The stacking split and the margins see only the images as rendered.
  bool mirror_handles = false;
  /// `mirror_shift_px: S` (0–20, default 0; needs mirror_handles): each mirrored copy is also
  /// moved by a whole-pixel offset drawn uniformly from [−S, S] in x and y (deterministic from the
  /// seed and the row), the border replicated: the candidate's grasp point, which centres the
  /// image, is found a few pixels off in a run.
  int mirror_shift_px = 0;
  /// `pca_solver: leading` (default `exact`): the members' PCAs by subspace iteration
  /// (PcaSolver; about 4 minutes less per build of the default configuration).
  PcaSolver pca_solver = PcaSolver::kExact;
  std::string note;  ///< where the choice came from
};
EnsembleConfig load_ensemble_config(const std::filesystem::path& file);
/// `set` with a left-right mirrored copy of each Type 1/2 image appended (same type, group and
/// door, the other fields as the original's): what `mirror_handles` trains the members on. The
/// dataset has both door hands and approaches from both sides (lateral ±, yaw ±), so a mirrored
/// handle is one the design space holds; Type 0 are left as they are (the rows that cost most).
/// `shift_px` > 0: each copy also shifted as `mirror_shift_px` says, offsets from `seed`.
LabelledSet with_mirrored_handles(const LabelledSet& set, int shift_px = 0, std::uint64_t seed = 1);
std::string ensemble_config_yaml(const EnsembleConfig& config);
/// The configuration's settings hashed (ensemble_config_yaml without the note; 16 hex digits):
/// what an ensemble file records of the configuration it was built from (config_hash).
std::string ensemble_config_hash(const EnsembleConfig& config);

/// The three splits of a `doorsim dataset` folder, images loaded.
struct DatasetSplits {
  LabelledSet train, stack, test;
  std::vector<std::string> test_files;
  std::vector<std::string> stack_files;  ///< the ensemble-training split's images, as in the manifest
  std::string manifest_hash;
  std::filesystem::path manifest;  ///< DIR/manifest.csv
};
/// Whether a check outside the ensemble turns a Type `type` answer for a candidate of this
/// geometry "unsure" (the handle-geometry check; the ensemble library does not know it).
using HandleVeto = std::function<bool(const CandidateGeometry& geometry, int type)>;
/// With `veto`, each split's LabelledSet::vetoed is filled from the manifest's extents (a
/// manifest without them: none), so that the safety margins are chosen, and the operating point
/// evaluated, for the pipeline as it runs: margins and geometry check together.
/// `height`: each image with its height image as a second channel (read_images_with_height), for
/// members that read it.
DatasetSplits load_splits(const std::filesystem::path& dataset, const HandleVeto& veto = {}, bool height = false);

/// The test-split evaluation, laid out like thesis table 9.1, plus the safety operating point.
struct EnsembleEvaluation {
  std::vector<MemberSpec> members;
  std::vector<Metrics> member_metrics;  ///< each member one-vs-rest on the test split (score > 0)
  MultiClassResult argmax;              ///< the MLP's argmax, no rejection
  MultiClassResult operating;           ///< at the safety margins ("unsure" counts as Type 0)
  int rejected[3] = {};                 ///< "unsure" answers by true type
  int geometry_vetoes = 0;              ///< of them: above the margin, turned "unsure" by the geometry check
  int off_grasp = 0;                    ///< Type 0 test images on a handle but off its grasp point
  int off_grasp_accepted[3] = {};       ///< of them, answered Type t at the operating point (1, 2: false positives)
  std::string markdown;
};
/// `one_handle`: the operating point also applies one handle per door (with_one_handle_vetoes).
EnsembleEvaluation evaluate_ensemble(const StackedEnsemble& ensemble, const cv::Mat& test_scores,
                                     const LabelledSet& test, const std::string& name, bool one_handle = false);

/// Markdown: per handle type, what held its margin where it is — the `shown` highest-margin wrong
/// answers on the ensemble-training split's out-of-fold outputs (not vetoed), with the number of
/// right answers above each. `files` names the images (may be empty: their indices).
std::string margin_basis_markdown(const StackedEnsemble& ensemble, const StackedEnsemble::MarginBasis& basis,
                                  const LabelledSet& stack, const std::vector<std::string>& files, int shown = 8);

/// Trains the configured members on `train`, the MLPs and margins on `stack`, evaluates on `test`.
/// A `stack` split with fewer scene variants than the configuration's folds is an InputError.
/// `trained`: members already trained on `splits.train` with `config.members` and `config.seed`
/// (those of an ensemble built from the same dataset, configuration members and seed): used as
/// they are instead of training them again — the same ensemble, bit for bit, without the
/// members' training. Throws std::invalid_argument when their ids are not the configuration's.
StackedEnsemble build_ensemble(const DatasetSplits& splits, const EnsembleConfig& config, EnsembleEvaluation* evaluation,
                               const MemberBank* trained = nullptr);

struct ProtocolOptions {
  SelectionOptions selection;
  int max_hidden_layers = 11;
  int folds = 10;
  double min_precision = 0.995;
  std::uint64_t seed = 1;
};

struct StackingCandidate {
  int set_size = 1;  ///< C-r
  int hidden_layers = 1;
  std::vector<double> fold_f05;  ///< macro F0.5 of each fold of the ensemble-training split
  double mean_f05 = 0, std_f05 = 0;
  std::string id() const;  ///< "C1-ANN-4"
};

struct ProtocolResult {
  std::vector<TypeSelection> selection;
  std::vector<StackingCandidate> candidates;
  TukeyResult stacking_tukey;   ///< blocked by fold: every candidate saw the same folds
  std::vector<int> not_worse;   ///< candidates not significantly worse than the best
  int chosen = 0;               ///< index into candidates
  EnsembleConfig config;
  EnsembleEvaluation evaluation;
};

using ProtocolProgress = std::function<void(const std::string& stage)>;

/// Runs the protocol and writes OUT/selection.md, stacking.md, evaluation.md, ensemble.yaml and
/// ensemble.yml.gz.
ProtocolResult run_ensemble_protocol(const DatasetSplits& splits, const std::vector<ConfigResult>& grid,
                                     const ProtocolOptions& options, const std::filesystem::path& out,
                                     const ProtocolProgress& progress = {});

}  // namespace doorsim::ensemble
