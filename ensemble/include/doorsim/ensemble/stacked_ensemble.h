#pragma once
// The stacked ensemble (thesis 6.2.5, 7.4, 8.4, 9.4): binary one-vs-rest members (feature,
// normalization + PCA, cv::ml classifier; reductions shared between members that use the same
// feature and PCA), the stacking MLPs over their scores (one per fold of the ensemble-training
// split; the run-time output is their average), and the safety operating point: per handle type,
// a minimum margin of the winning output over the runner-up, below which a Type 1/2 answer is
// reported as "unsure" and never as a handle. One file (cv::FileStorage YAML, gzip, base64
// matrices) holds all of it with a format version; loading validates every part.
#include <array>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "doorsim/ensemble/classifier.h"
#include "doorsim/ensemble/features.h"
#include "doorsim/ensemble/pca_reduction.h"
#include "doorsim/ensemble/stacking.h"

namespace doorsim::ensemble {

/// 1: one MLP trained on all of `val` (its margins from other, out-of-fold MLPs); 2: the fold MLPs
/// themselves, averaged; 3: may hold margins per candidate kind (`kind_margins`). Versions 1 and
/// 2 are still read.
constexpr int kEnsembleFormatVersion = 3;

/// Whether each handle type's margin also depends on the candidate's kind (a solid cluster or a
/// reflective hole): the two kinds' wrong answers differ (on the default dataset's val split,
/// Type 1's confident errors are holes, card readers and deadbolts; Type 2's are solid towel bars
/// and handrails), so one margin for both either lets one kind's errors through or holds the other
/// back.
///  - kNone: one margin per type (choose_reject_margins).
///  - kSeparate: each kind's answers hold the precision on their own (choose_reject_margins on
///    each kind's rows): stricter than one margin wherever one kind is the dirtier.
///  - kShared: a margin per kind, chosen together: the most answers accepted whose precision,
///    both kinds together, holds (the one worst scene variant left out as in
///    choose_reject_margins).
///  - kStricter: per kind, the larger of the one margin and the kind's own (kSeparate's): a kind
///    whose answers cannot hold the precision on their own is held back; none is let further.
///  - kSignificant: kStricter only for a kind whose answers at the one margin are significantly
///    less precise than asked (one-sided exact binomial test at 5%: so few right answers would be
///    that unlikely at the precision asked); every other kind keeps the one margin.
enum class KindMargins { kNone, kSeparate, kShared, kStricter, kSignificant };
std::string to_string(KindMargins k);
std::optional<KindMargins> kind_margins_from_string(const std::string& s);

struct MemberSpec {
  int type = 0;  ///< the type it recognizes against the rest
  FeatureKind feature = FeatureKind::kHog;
  double retained_variance = 1.0;
  ClassifierSpec classifier;
  std::string id() const;  ///< "T1-HOG-75-SVM-RBF"
  bool operator==(const MemberSpec& o) const;
};
/// The members' ids joined by commas ("T0-HOG-75-SVM-LIN,T1-…"), for messages.
std::string member_ids(const std::vector<MemberSpec>& specs);

struct LabelledSet {
  /// CV_8UC1 candidate (shadow) images, or CV_8UC2 shadow and height (candidate_channels) for
  /// members that read the height image.
  std::vector<cv::Mat> images;
  std::vector<int> types;       ///< 0, 1, 2
  /// Per image: whether a Type t answer for it is turned "unsure" by a check outside the
  /// ensemble (the handle-geometry check on the candidate's extents). Empty: never.
  std::vector<std::array<bool, 3>> vetoed;
  /// Per image, its scene variant (a group id): folds keep a group whole. Empty: each image its own.
  std::vector<int> groups;
  /// Per image: a candidate on a handle but off its grasp point (labelled Type 0). Empty: none.
  std::vector<bool> off_grasp;
  /// N×kSizeInputs CV_32F: each candidate's measured size (size_inputs_row). Empty: not recorded.
  cv::Mat sizes;
  /// Per image, the door it competes for in its view (a dense id of scene variant, view and door
  /// plane) and its grasp point's distance to that door's edge (+inf: no edge found): what
  /// `one_handle_per_door` decides on (with_one_handle_vetoes). Empty: not recorded (manifests
  /// before session 22 have no plane column).
  std::vector<int> doors;
  std::vector<double> edge_m;
};

/// `set.vetoed` (may be empty) with the run's `one_handle_per_door` check added, on `outputs`
/// (N×3) as `run` applies it with `one_handle_counts_unsure`: per door, of the Type 1/2 answers
/// (argmax) that no other check vetoes, the one nearest the door's edge (ties: the larger margin,
/// then the lower index) claims the door, and every other Type 1/2 answer for it is turned
/// "unsure". Only the images recorded: a view's candidates left out of the dataset do not compete,
/// so this vetoes no more than a run would. `set.vetoed` itself when `set.doors` is empty.
std::vector<std::array<bool, 3>> with_one_handle_vetoes(const cv::Mat& outputs, const LabelledSet& set);

/// The candidate's measured size as extra inputs of the stacking MLP (an ensemble built with
/// `size_inputs`): its kind (+1 a hole, specular; −1 solid) and its extents along the door plane
/// (width, height) and off it (depth), in tenths of a metre, at most 5 (50 cm). The images alone
/// do not say how large a thing is; a towel bar's shadow image looks like a pull bar's.
/// The fifth column, which only an ensemble built with `edge_input` reads: the grasp point's
/// distance to its door's edge (Candidate::edge_distance_m), in tenths of a metre, 5 when no edge
/// was found (NaN). A lever's grip starts at its backset; a towel bar's or handrail's fragment is
/// anywhere along the leaf.
constexpr int kSizeInputs = 5;
/// The columns the stacking MLPs read: the first four, or all five with `edge_input`.
constexpr int stacking_size_columns(bool edge_input) { return edge_input ? kSizeInputs : kSizeInputs - 1; }
void size_inputs_row(bool specular, double width_m, double height_m, double depth_m, double edge_m, float* row);

/// Trained binary members with their shared reductions.
class MemberBank {
 public:
  /// Trains every member on all of `train`; parallel over members, deterministic from `seed`.
  static MemberBank train(const std::vector<MemberSpec>& specs, const LabelledSet& train, std::uint64_t seed,
                          PcaSolver pca_solver = PcaSolver::kExact);
  /// N×M CV_32F scores in [−1, 1] (positive: the member's type), one column per member. With
  /// needs_height(), every image is a candidate's two channels (candidate_channels).
  cv::Mat scores(const std::vector<cv::Mat>& images) const;
  /// Whether a member reads the height image (HOGH, COVH): the images must then have both channels.
  bool needs_height() const;
  /// The members at `which`, in that order (sharing the trained models).
  MemberBank subset(const std::vector<int>& which) const;
  const std::vector<MemberSpec>& specs() const { return specs_; }
  /// How the members' PCAs were fitted (stored in the file only when not exact).
  PcaSolver pca_solver() const { return pca_solver_; }
  std::size_t memory_bytes() const;

  void write(cv::FileStorage& fs) const;
  /// Throws std::runtime_error naming the inconsistent part.
  static MemberBank read(const cv::FileNode& root);

 private:
  std::vector<MemberSpec> specs_;
  std::vector<FeatureReduction> reductions_;
  std::vector<int> reduction_of_;  ///< per member, an index into reductions_
  std::vector<cv::Ptr<cv::ml::StatModel>> models_;
  std::vector<int> training_rows_;
  PcaSolver pca_solver_ = PcaSolver::kExact;
};

struct Decision {
  int type = 0;          ///< the MLP's argmax
  bool accepted = true;  ///< false: a Type 1/2 answer below its margin ("unsure")
  float margin = 0;      ///< winning output minus the runner-up
  std::array<float, 3> outputs{};
  /// Set when a check outside the ensemble (the candidate's measured geometry) turned a Type 1/2
  /// answer into "unsure": the reason. Empty otherwise.
  std::string veto;
  /// True when the veto is one of the door-context checks' (no door edge near the candidate, or
  /// another handle on its door nearer the edge), not the geometry's: the miss cause "door context".
  bool door_context = false;
  /// Set when the candidate lies outside the detector's operating envelope (too far, or outside
  /// the handle height band): the reason. Never accepted, whatever the outputs say.
  std::string out_of_envelope;
  /// "type0", "type1", "type2", "unsure" or "out_of_envelope".
  std::string label() const;
  /// A handle the robot may act on: an accepted Type 1 or 2.
  bool is_handle() const { return accepted && type != 0; }
};

/// Per type, the smallest margin at and above which the precision of accepted answers of that
/// type is at least `min_precision` (Type 0 keeps 0: it is never rejected). A type that cannot
/// reach it gets an infinite margin (always "unsure"). `outputs` N×3, `types` the truth.
/// `vetoed` (per row, per type; may be empty): answers a check outside the ensemble turns
/// "unsure" anyway — they neither need nor constrain a margin (the operating point is the
/// pipeline's: margins and that check together).
/// `groups` (per row, may be empty: each row its own): the scene variant of each row. The
/// precision at a threshold is the accepted answers' without the one group that lowers it most,
/// so one look-alike seen in several views (or one image) does not decide the margin.
std::array<float, 3> choose_reject_margins(const cv::Mat& outputs, const std::vector<int>& types, double min_precision,
                                           const std::vector<std::array<bool, 3>>& vetoed = {},
                                           const std::vector<int>& groups = {});

/// Per kind (index 0 solid, 1 specular), per type, the margins of `rule` (kSeparate or kShared;
/// kNone gives choose_reject_margins' margins for both kinds). `specular` per row.
std::array<std::array<float, 3>, 2> choose_kind_margins(const cv::Mat& outputs, const std::vector<int>& types,
                                                        const std::vector<bool>& specular, double min_precision,
                                                        KindMargins rule,
                                                        const std::vector<std::array<bool, 3>>& vetoed = {},
                                                        const std::vector<int>& groups = {});

/// Decisions for rows of MLP outputs at the given margins.
std::vector<Decision> decide(const cv::Mat& outputs, const std::array<float, 3>& margins);
/// The same with a margin per kind: row i takes kind_margins[specular[i]].
std::vector<Decision> decide(const cv::Mat& outputs, const std::array<std::array<float, 3>, 2>& kind_margins,
                             const std::vector<bool>& specular);

class StackedEnsemble {
 public:
  struct Options {
    bool size_inputs = false;  ///< the MLPs also take the candidates' sizes (LabelledSet::sizes)
    bool edge_input = false;   ///< … and the door-edge distance (the sizes' fifth column; needs size_inputs)
    /// Margins per candidate kind (KindMargins); the kind from LabelledSet::sizes' first column.
    KindMargins kind_margins = KindMargins::kNone;
    /// Margins chosen on what the shipped model does, an average of fold MLPs: each image's
    /// output is the average of k − 1 MLPs none of which saw it (each trained on the folds other
    /// than the image's and one more), not the output of one fold MLP. One MLP's outputs spread
    /// wider than an average's, so margins chosen on them ask more of the average than the
    /// precision needs. Costs k(k − 1) more MLP fits.
    bool nested_margins = false;
    /// Margins chosen on what `run` accepts: an answer another answer nearer its door's edge
    /// takes the door from (`one_handle_per_door`, with_one_handle_vetoes on the out-of-fold
    /// outputs) neither needs nor constrains a margin, as a geometry veto does not. Needs
    /// LabelledSet::doors (else ignored).
    bool one_handle_margins = false;
    /// The cross-fitting repeated on `repeats` partitions of `stack` into folds (each by scene
    /// variant, from its own seed; the first is the one a single cross-fitting uses): the file
    /// ships repeats × k MLPs, their outputs averaged, and the margins are chosen on each image's
    /// outputs averaged over the `repeats` MLPs (one per partition) that never saw it. Averages
    /// away what one partition and one set of initial weights put into the margins.
    int repeats = 1;
    int hidden_layers = 4;
    int folds = 10;               ///< the MLPs: one per fold of `stack`, by scene variant
    double min_precision = 0.995;
    std::uint64_t seed = 1;
  };
  /// What the margins were chosen on (for tests and reports): each stacking image's outputs from
  /// the fold MLP that did not train on it, and the fold of each image.
  struct MarginBasis {
    cv::Mat out_of_fold;     ///< N×3 (nested_margins: the average of the k − 1 inner MLPs)
    std::vector<int> folds;  ///< per image, 0 … k−1: mlps()[folds[i]] scored it (the first partition's)
    std::vector<std::array<bool, 3>> vetoed;  ///< the vetoes the margins left out (one_handle_margins: with the door check's)
  };
  /// Cross-fits the stacking MLP on the members' scores of `stack` (images the members never
  /// saw): k folds by scene variant (grouped_stratified_folds on stack.groups), one MLP per fold
  /// trained on the other k − 1, the margins chosen on each image's output from the MLP that did
  /// not train on it. The shipped model is those k MLPs, their outputs averaged: the margins
  /// describe the models that classify, each measured where it was not fitted (an MLP retrained
  /// on all of `stack` would be a model the margins were never measured on, and its outputs on
  /// `stack` itself in-sample). Throws std::invalid_argument when `stack` has fewer groups than
  /// folds.
  static StackedEnsemble assemble(MemberBank members, const LabelledSet& stack, const cv::Mat& stack_scores,
                                  const Options& options, const std::string& manifest_hash,
                                  MarginBasis* basis = nullptr);

  /// `sizes`: N×kSizeInputs (size_inputs_row), needed when needs_sizes(); an ensemble without
  /// ignores it. Missing when needed: std::invalid_argument.
  std::vector<Decision> classify(const std::vector<cv::Mat>& images, const cv::Mat& sizes = {}) const;
  std::vector<Decision> classify_scores(const cv::Mat& member_scores, const cv::Mat& sizes = {}) const;
  /// N×3: the mean of the fold MLPs' outputs (what classify_scores decides on).
  cv::Mat outputs(const cv::Mat& member_scores, const cv::Mat& sizes = {}) const;
  /// Whether classify needs each candidate's height image too (MemberBank::needs_height).
  bool needs_height() const { return members_.needs_height(); }
  /// Whether the MLPs take the candidates' sizes besides the member scores.
  bool size_inputs() const { return size_inputs_; }
  /// Whether they also take the candidate's distance to its door edge (the sizes' fifth column).
  bool edge_input() const { return edge_input_; }
  /// Whether classify needs the candidates' sizes: for the MLPs' inputs, or the kind for margins.
  bool needs_sizes() const { return size_inputs_ || kind_rule_ != KindMargins::kNone; }

  void save(const std::filesystem::path& file) const;
  /// Any problem (missing, truncated, corrupted, newer format, another feature configuration,
  /// parts that do not fit together) is an InputError naming the file and the key. With
  /// `manifest` (the dataset's manifest.csv, where the dataset is at hand): verify_dataset too.
  static StackedEnsemble load(const std::filesystem::path& file,
                              const std::optional<std::filesystem::path>& manifest = std::nullopt);
  /// Whether this ensemble was built from the dataset whose manifest is `manifest`: an InputError
  /// naming the ensemble file and both hashes when the manifest's hash is not the one stored (or
  /// the manifest is unreadable).
  void verify_dataset(const std::filesystem::path& manifest) const;

  const MemberBank& members() const { return members_; }
  /// The fold MLPs (version 1 files: the one MLP).
  const std::vector<StackingMlp>& mlps() const { return mlps_; }
  /// One margin per type (with kind margins: per type, the larger of the two kinds').
  const std::array<float, 3>& margins() const { return margins_; }
  KindMargins kind_rule() const { return kind_rule_; }
  /// Per kind (0 solid, 1 specular), per type; both margins() without a kind rule.
  const std::array<std::array<float, 3>, 2>& kind_margins() const { return kind_margins_; }
  double min_precision() const { return min_precision_; }
  const std::string& manifest_hash() const { return manifest_hash_; }
  std::uint64_t seed() const { return seed_; }
  /// The hash of the configuration it was built from (ensemble_config_hash; "" in files written
  /// before session 32, which did not record it). `doorsim ensemble --if-missing` and the default
  /// ensemble's loader compare it with the configuration's.
  const std::string& config_hash() const { return config_hash_; }
  void set_config_hash(std::string hash) { config_hash_ = std::move(hash); }
  std::size_t memory_bytes() const;

 private:
  MemberBank members_;
  std::vector<StackingMlp> mlps_;
  std::string source_;  ///< the file it was loaded from ("" when built in memory)
  std::array<float, 3> margins_{};
  KindMargins kind_rule_ = KindMargins::kNone;
  std::array<std::array<float, 3>, 2> kind_margins_{};
  double min_precision_ = 0.995;
  std::string manifest_hash_;
  std::uint64_t seed_ = 1;
  std::string config_hash_;
  bool size_inputs_ = false;
  bool edge_input_ = false;
  cv::Mat stacking_inputs(const cv::Mat& member_scores, const cv::Mat& sizes) const;
};

}  // namespace doorsim::ensemble
