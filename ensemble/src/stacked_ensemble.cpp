#include "doorsim/ensemble/stacked_ensemble.h"

#include <fmt/format.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <map>

#include "doorsim/core/atomic_write.h"
#include "doorsim/core/hash.h"
#include "doorsim/core/input_error.h"
#include "storage_text.h"
#include "doorsim/ensemble/cross_validation.h"
#include "doorsim/ensemble/model_file.h"

namespace doorsim::ensemble {
std::string member_ids(const std::vector<MemberSpec>& specs) {
  std::string ids;
  for (const MemberSpec& m : specs) ids += (ids.empty() ? "" : ",") + m.id();
  return ids;
}

std::string MemberSpec::id() const {
  return fmt::format("T{}-{}-{}-{}", type, to_string(feature), static_cast<int>(std::lround(retained_variance * 100)),
                     classifier.name());
}

bool MemberSpec::operator==(const MemberSpec& o) const {
  return type == o.type && feature == o.feature && retained_variance == o.retained_variance &&
         classifier.name() == o.classifier.name();
}

MemberBank MemberBank::train(const std::vector<MemberSpec>& specs, const LabelledSet& train, std::uint64_t seed,
                             PcaSolver pca_solver) {
  MemberBank bank;
  bank.specs_ = specs;
  bank.pca_solver_ = pca_solver;
  std::map<FeatureKind, cv::Mat> features;
  std::map<std::pair<FeatureKind, double>, int> reduction_index;
  for (const auto& s : specs) {
    if (!features.count(s.feature)) features[s.feature] = feature_matrix(train.images, s.feature);
    const auto key = std::make_pair(s.feature, s.retained_variance);
    if (!reduction_index.count(key)) {
      reduction_index[key] = static_cast<int>(bank.reductions_.size());
      bank.reductions_.emplace_back();
    }
    bank.reduction_of_.push_back(reduction_index[key]);
  }
  // One PCA per feature and variance, each on its own core: a fit runs on one thread (Eigen's
  // products without OpenMP, OpenBLAS set to one thread), so two 8,100-value fits (HOG and HOGH)
  // otherwise take turns. Each fit's arithmetic is the same on any thread: the file is too.
  const std::vector<std::pair<std::pair<FeatureKind, double>, int>> fits(reduction_index.begin(), reduction_index.end());
  std::vector<cv::Mat> reduced(bank.reductions_.size());
  tbb::parallel_for(std::size_t{0}, fits.size(), [&](std::size_t i) {
    const auto& [key, index] = fits[i];
    bank.reductions_[index] = FeatureReduction::fit(features.at(key.first), key.second, pca_solver);
    reduced[index] = bank.reductions_[index].apply(features.at(key.first));
  });
  bank.models_.resize(specs.size());
  bank.training_rows_.assign(specs.size(), static_cast<int>(train.images.size()));
  tbb::parallel_for(std::size_t{0}, specs.size(), [&](std::size_t m) {
    cv::Mat y(static_cast<int>(train.types.size()), 1, CV_32S);
    for (std::size_t i = 0; i < train.types.size(); ++i) y.at<int>(static_cast<int>(i)) = train.types[i] == specs[m].type;
    // The member's seed depends on what it is, not where it sits: the same member trains the same
    // model in any set (the protocol's bank and a rebuild from its configuration agree).
    std::uint64_t h = 0;
    for (char ch : specs[m].id()) h = mix64(h ^ static_cast<unsigned char>(ch));
    bank.models_[m] =
        BinaryClassifier::train(specs[m].classifier, reduced[bank.reduction_of_[m]], y, hash_of(seed, h), train.groups)
            .for_storage()
            .model();
  });
  return bank;
}

cv::Mat MemberBank::scores(const std::vector<cv::Mat>& images) const {
  cv::Mat out(static_cast<int>(images.size()), static_cast<int>(specs_.size()), CV_32F);
  std::map<FeatureKind, cv::Mat> features;
  for (const auto& s : specs_)
    if (!features.count(s.feature)) features[s.feature] = feature_matrix(images, s.feature);
  std::vector<cv::Mat> reduced(reductions_.size());
  for (std::size_t m = 0; m < specs_.size(); ++m) {
    const int r = reduction_of_[m];
    if (reduced[r].empty()) reduced[r] = reductions_[r].apply(features.at(specs_[m].feature));
    classifier_scores(specs_[m].classifier.family, *models_[m], reduced[r]).copyTo(out.col(static_cast<int>(m)));
  }
  return out;
}

bool MemberBank::needs_height() const {
  return std::any_of(specs_.begin(), specs_.end(), [](const MemberSpec& s) { return uses_height(s.feature); });
}

MemberBank MemberBank::subset(const std::vector<int>& which) const {
  MemberBank b;
  b.pca_solver_ = pca_solver_;
  std::map<int, int> remap;
  for (int m : which) {
    b.specs_.push_back(specs_.at(m));
    b.models_.push_back(models_.at(m));
    b.training_rows_.push_back(training_rows_.at(m));
    const int r = reduction_of_[m];
    if (!remap.count(r)) {
      remap[r] = static_cast<int>(b.reductions_.size());
      b.reductions_.push_back(reductions_[r]);
    }
    b.reduction_of_.push_back(remap[r]);
  }
  return b;
}

std::size_t MemberBank::memory_bytes() const {
  std::size_t bytes = 0;
  for (const auto& r : reductions_) {
    bytes += 2 * static_cast<std::size_t>(r.input_dim()) * sizeof(float);
    if (r.output_dim() != r.input_dim()) bytes += static_cast<std::size_t>(r.output_dim()) * r.input_dim() * sizeof(float);
  }
  for (std::size_t m = 0; m < specs_.size(); ++m)
    bytes += classifier_memory_bytes(specs_[m].classifier.family, *models_[m], training_rows_[m]);
  return bytes;
}

void MemberBank::write(cv::FileStorage& fs) const {
  // Only when not exact: the files of exact fits are what they were before the key existed.
  if (pca_solver_ != PcaSolver::kExact) fs << "pca_solver" << to_string(pca_solver_);
  fs << "reductions" << "[";
  for (const auto& r : reductions_) {
    fs << "{";
    r.write(fs, "reduction");
    fs << "}";
  }
  fs << "]" << "members" << "[";
  for (std::size_t m = 0; m < specs_.size(); ++m) {
    const MemberSpec& s = specs_[m];
    fs << "{" << "type" << s.type << "feature" << to_string(s.feature) << "feature_length" << feature_length(s.feature)
       << "retained_variance" << s.retained_variance << "classifier" << s.classifier.name() << "reduction"
       << reduction_of_[m] << "training_rows" << training_rows_[m] << "model" << "{";
    models_[m]->write(fs);
    fs << "}" << "}";
  }
  fs << "]";
}

MemberBank MemberBank::read(const cv::FileNode& root) {
  MemberBank b;
  const cv::FileNode reductions = root["reductions"], members = root["members"];
  if (!reductions.isSeq() || !members.isSeq() || members.size() == 0) throw std::runtime_error("members: missing");
  if (!root["pca_solver"].empty()) {
    const std::string solver = root["pca_solver"].isString() ? static_cast<std::string>(root["pca_solver"]) : "";
    const auto parsed = pca_solver_from_string(solver);
    // Written only when not exact: "exact" in a file is not what doorsim writes either.
    if (parsed != PcaSolver::kLeading) throw std::runtime_error("pca_solver: '" + solver + "', expected leading (or no key: exact)");
    b.pca_solver_ = *parsed;
  }
  for (const auto& r : reductions) b.reductions_.push_back(FeatureReduction::read(r["reduction"]));
  int index = 0;
  for (const auto& n : members) {
    const std::string where = fmt::format("members[{}]", index++);
    MemberSpec s;
    n["type"] >> s.type;
    const auto feature = feature_from_string(static_cast<std::string>(n["feature"]));
    const auto clf = classifier_from_name(static_cast<std::string>(n["classifier"]));
    if (s.type < 0 || s.type > 2) throw std::runtime_error(where + ".type: not 0, 1 or 2");
    if (!feature) throw std::runtime_error(where + ".feature: unknown feature");
    if (!clf) throw std::runtime_error(where + ".classifier: unknown classifier");
    s.feature = *feature;
    s.classifier = *clf;
    n["retained_variance"] >> s.retained_variance;
    const int length = static_cast<int>(n["feature_length"]);
    if (length != feature_length(s.feature)) {
      throw std::runtime_error(fmt::format("{}.feature_length: {} — a model from another feature configuration (this "
                                           "build's {} has {} values)",
                                           where, length, to_string(s.feature), feature_length(s.feature)));
    }
    const int r = static_cast<int>(n["reduction"]);
    if (r < 0 || r >= static_cast<int>(b.reductions_.size()) || b.reductions_[r].input_dim() != length) {
      throw std::runtime_error(where + ".reduction: missing or does not fit the feature");
    }
    auto model = empty_classifier(s.classifier.family);
    model->read(n["model"]);
    if (!model->isTrained() || model->getVarCount() != b.reductions_[r].output_dim()) {
      throw std::runtime_error(where + ".model: classifier missing, incomplete or of the wrong size");
    }
    b.specs_.push_back(s);
    b.reduction_of_.push_back(r);
    b.models_.push_back(model);
    b.training_rows_.push_back(static_cast<int>(n["training_rows"]));
  }
  return b;
}

void size_inputs_row(bool specular, double width_m, double height_m, double depth_m, double edge_m, float* row) {
  const auto tenths = [](double m) { return std::isnan(m) ? 5.0f : static_cast<float>(std::clamp(m / 0.1, 0.0, 5.0)); };
  row[0] = specular ? 1.0f : -1.0f;
  row[1] = tenths(width_m);
  row[2] = tenths(height_m);
  row[3] = tenths(depth_m);
  row[4] = tenths(edge_m);  // NaN (no edge found): 5, farther than any edge is looked for
}

std::string Decision::label() const {
  if (!out_of_envelope.empty()) return "out_of_envelope";
  return accepted ? fmt::format("type{}", type) : "unsure";
}

namespace {
// Per row of sizes (size_inputs_row): whether the candidate is a reflective hole.
std::vector<bool> kinds_of(const cv::Mat& sizes) {
  std::vector<bool> specular(static_cast<std::size_t>(sizes.rows));
  for (int i = 0; i < sizes.rows; ++i) specular[static_cast<std::size_t>(i)] = sizes.at<float>(i, 0) > 0.0f;
  return specular;
}
}  // namespace

StackedEnsemble StackedEnsemble::assemble(MemberBank members, const LabelledSet& stack, const cv::Mat& stack_scores,
                                          const Options& options, const std::string& manifest_hash, MarginBasis* basis) {
  StackedEnsemble e;
  e.members_ = std::move(members);
  e.min_precision_ = options.min_precision;
  e.manifest_hash_ = manifest_hash;
  e.seed_ = options.seed;
  e.size_inputs_ = options.size_inputs;
  e.edge_input_ = options.edge_input;
  if (options.edge_input && !options.size_inputs) throw std::invalid_argument("edge_input: needs size_inputs");
  if (options.size_inputs && (stack.sizes.rows != stack_scores.rows || stack.sizes.cols != kSizeInputs)) {
    throw std::invalid_argument("size_inputs: the ensemble-training split has no candidate sizes (a manifest without extents?)");
  }
  const cv::Mat inputs = e.stacking_inputs(stack_scores, stack.sizes);
  // Cross-fitting by scene variant: each fold's MLP trains on the other folds, and scores the
  // images of its own, which it never saw. The margins are chosen on those out-of-fold outputs,
  // and the shipped model is the same k MLPs (their outputs averaged at run time), so the margins
  // are measured on the models that classify, never in-sample. (Retraining one MLP on all of
  // `stack` instead would ship a model whose margins were measured on other models.)
  if (options.repeats < 1) throw std::invalid_argument("repeats: at least 1 cross-fitting");
  cv::Mat oof(inputs.rows, 3, CV_32F, cv::Scalar(0));
  std::vector<int> first_fold;
  e.mlps_.resize(static_cast<std::size_t>(options.folds) * options.repeats);
  for (int r = 0; r < options.repeats; ++r) {
    // Repetition 0 draws as a single cross-fitting always has (files built before `repeats` are
    // rebuilt bit for bit); each further one its own partition and initial weights.
    const std::uint64_t seed = options.seed + 7919ULL * static_cast<std::uint64_t>(r);
    const std::vector<int> fold = grouped_stratified_folds(stack.types, stack.groups, options.folds, seed);
    if (r == 0) first_fold = fold;
    // An MLP trained on the rows whose fold is in none of `left_out`.
    const auto train_without = [&](const std::vector<int>& left_out, std::uint64_t mlp_seed) {
      std::vector<int> tr;
      for (int i = 0; i < inputs.rows; ++i)
        if (std::find(left_out.begin(), left_out.end(), fold[i]) == left_out.end()) tr.push_back(i);
      cv::Mat X(static_cast<int>(tr.size()), inputs.cols, CV_32F);
      std::vector<int> y;
      for (std::size_t i = 0; i < tr.size(); ++i) inputs.row(tr[i]).copyTo(X.row(static_cast<int>(i))), y.push_back(stack.types[tr[i]]);
      return StackingMlp::train(X, y, options.hidden_layers, mlp_seed);
    };
    cv::Mat oof_r(inputs.rows, 3, CV_32F, cv::Scalar(0));
    tbb::parallel_for(0, options.folds, [&](int f) {
      std::vector<int> va;
      for (int i = 0; i < inputs.rows; ++i)
        if (fold[i] == f) va.push_back(i);
      cv::Mat V(static_cast<int>(va.size()), inputs.cols, CV_32F);
      for (std::size_t i = 0; i < va.size(); ++i) inputs.row(va[i]).copyTo(V.row(static_cast<int>(i)));
      StackingMlp& mlp = e.mlps_[static_cast<std::size_t>(r) * options.folds + f];
      mlp = train_without({f}, seed + f + 1);
      cv::Mat o = mlp.outputs(V);
      if (options.nested_margins) {  // the average of k − 1 MLPs that never saw fold f, in fold order
        o = cv::Mat(o.rows, 3, CV_32F, cv::Scalar(0));
        for (int g = 0; g < options.folds; ++g) {
          if (g == f) continue;
          o += train_without({f, g}, seed + 1000003ULL * (f + 1) + g + 1).outputs(V);
        }
        o /= static_cast<double>(options.folds - 1);
      }
      for (std::size_t i = 0; i < va.size(); ++i) o.row(static_cast<int>(i)).copyTo(oof_r.row(va[i]));
    });
    oof += oof_r;  // in repetition order: deterministic
  }
  oof /= static_cast<double>(options.repeats);  // exact for one repetition
  const std::vector<int>& fold = first_fold;
  const std::vector<std::array<bool, 3>> vetoed = options.one_handle_margins ? with_one_handle_vetoes(oof, stack) : stack.vetoed;
  e.margins_ = choose_reject_margins(oof, stack.types, options.min_precision, vetoed, stack.groups);
  e.kind_margins_ = {e.margins_, e.margins_};
  e.kind_rule_ = options.kind_margins;
  if (options.kind_margins != KindMargins::kNone) {
    if (stack.sizes.rows != stack_scores.rows || stack.sizes.cols != kSizeInputs) {
      throw std::invalid_argument("kind_margins: the ensemble-training split has no candidate kinds (a manifest without extents?)");
    }
    e.kind_margins_ = choose_kind_margins(oof, stack.types, kinds_of(stack.sizes), options.min_precision, options.kind_margins,
                                          vetoed, stack.groups);
    for (int t = 0; t < 3; ++t) e.margins_[t] = std::max(e.kind_margins_[0][t], e.kind_margins_[1][t]);
  }
  if (basis) basis->out_of_fold = oof, basis->folds = fold, basis->vetoed = vetoed;
  return e;
}

cv::Mat StackedEnsemble::stacking_inputs(const cv::Mat& member_scores, const cv::Mat& sizes) const {
  if (!size_inputs_) return member_scores;
  if (sizes.rows != member_scores.rows || sizes.cols != kSizeInputs || sizes.type() != CV_32F) {
    throw std::invalid_argument(fmt::format("this ensemble also takes the candidates' sizes: {} rows of {} needed, {}×{} given",
                                            member_scores.rows, kSizeInputs, sizes.rows, sizes.cols));
  }
  cv::Mat inputs;
  cv::hconcat(member_scores, sizes.colRange(0, stacking_size_columns(edge_input_)), inputs);
  return inputs;
}

cv::Mat StackedEnsemble::outputs(const cv::Mat& member_scores, const cv::Mat& sizes) const {
  const cv::Mat inputs = stacking_inputs(member_scores, sizes);
  cv::Mat sum(inputs.rows, 3, CV_32F, cv::Scalar(0));
  for (const StackingMlp& m : mlps_) sum += m.outputs(inputs);  // in fold order: deterministic
  return sum / static_cast<double>(mlps_.size());
}

std::vector<Decision> StackedEnsemble::classify_scores(const cv::Mat& member_scores, const cv::Mat& sizes) const {
  if (kind_rule_ == KindMargins::kNone) return decide(outputs(member_scores, sizes), margins_);
  if (sizes.rows != member_scores.rows || sizes.cols != kSizeInputs || sizes.type() != CV_32F) {
    throw std::invalid_argument(fmt::format("this ensemble's margins depend on the candidate's kind: {} rows of {} sizes needed, {}×{} given",
                                            member_scores.rows, kSizeInputs, sizes.rows, sizes.cols));
  }
  return decide(outputs(member_scores, sizes), kind_margins_, kinds_of(sizes));
}

std::vector<Decision> StackedEnsemble::classify(const std::vector<cv::Mat>& images, const cv::Mat& sizes) const {
  if (images.empty()) return {};
  return classify_scores(members_.scores(images), sizes);
}

std::size_t StackedEnsemble::memory_bytes() const {
  std::size_t mlp = 0;
  for (const StackingMlp& m : mlps_) {
    const cv::Mat layers = m.model()->getLayerSizes();
    for (int l = 0; l <= static_cast<int>(layers.total()); ++l) {
      const cv::Mat w = m.model()->getWeights(l);
      mlp += w.total() * w.elemSize();
    }
  }
  return members_.memory_bytes() + mlp;
}

void StackedEnsemble::verify_dataset(const std::filesystem::path& manifest) const {
  const std::string actual = file_hash(manifest);
  const std::string name = source_.empty() ? std::string("ensemble (in memory)") : source_;
  if (actual.empty()) {
    throw InputError(name, "manifest_hash", manifest_hash_, "cannot read the dataset manifest " + manifest.string() + " to verify it");
  }
  if (actual != manifest_hash_) {
    throw InputError(name, "manifest_hash", manifest_hash_,
                     fmt::format("built from another dataset: {} hashes to {} (stored {})", manifest.string(), actual,
                                 manifest_hash_.empty() ? "none" : manifest_hash_));
  }
}

void StackedEnsemble::save(const std::filesystem::path& file) const {
  write_atomically(file, [&](const std::filesystem::path& tmp) {
    cv::FileStorage fs(tmp.string(), cv::FileStorage::WRITE | cv::FileStorage::BASE64);
    if (!fs.isOpened()) throw std::runtime_error("cannot open for writing");
    // Version 3 only for what version 2 cannot say: a file without kind margins stays what it was,
    // byte for byte, and older builds still read it.
    const bool by_kind = kind_rule_ != KindMargins::kNone;
    fs << "format" << "doorsim.ensemble" << "format_version" << (by_kind ? kEnsembleFormatVersion : 2) << "manifest_hash"
       << manifest_hash_ << "seed" << static_cast<double>(seed_) << "min_precision" << min_precision_ << "margins"
       << std::vector<float>(margins_.begin(), margins_.end()) << "size_inputs" << (size_inputs_ ? (edge_input_ ? 2 : 1) : 0);
    if (!config_hash_.empty()) fs << "config_hash" << config_hash_;  // files before session 32: none
    if (by_kind) {
      std::vector<float> k(kind_margins_[0].begin(), kind_margins_[0].end());
      k.insert(k.end(), kind_margins_[1].begin(), kind_margins_[1].end());
      fs << "kind_margins_rule" << to_string(kind_rule_) << "kind_margins" << k;
    }
    members_.write(fs);
    fs << "stacking_folds" << "[";
    for (const StackingMlp& m : mlps_) {
      fs << "{";
      m.write(fs, "stacking");
      fs << "}";
    }
    fs << "]";
    fs.release();
  });
}

StackedEnsemble StackedEnsemble::load(const std::filesystem::path& file, const std::optional<std::filesystem::path>& manifest) {
  const std::string name = file.string();
  if (!std::filesystem::is_regular_file(file)) throw InputError(name, "", "", "no such ensemble file");
  cv::FileStorage fs;
  const std::string text = read_storage_text(file, "ensemble");
  try {
    if (!fs.open(text, cv::FileStorage::READ | cv::FileStorage::MEMORY)) throw InputError(name, "", "", "not a readable ensemble file");
  } catch (const cv::Exception& e) {
    throw InputError(name, "", "", "corrupted or truncated ensemble file (" + e.err + ")");
  } catch (const std::exception& e) {  // OpenCV's parser lets std::length_error and std::bad_alloc out
    throw InputError(name, "", "", std::string("corrupted ensemble file (") + e.what() + ")");
  }
  StackedEnsemble e;
  std::string part = "format";
  try {
    const std::string format = fs["format"].empty() ? "" : static_cast<std::string>(fs["format"]);
    if (format != "doorsim.ensemble") throw InputError(name, "format", "'" + format + "'", "not a doorsim ensemble file");
    const int version = static_cast<int>(fs["format_version"]);
    if (version < 1 || version > kEnsembleFormatVersion) {
      throw InputError(name, "format_version", std::to_string(version),
                       "not readable by this doorsim (it reads 1 to " + std::to_string(kEnsembleFormatVersion) + ")");
    }
    e.manifest_hash_ = static_cast<std::string>(fs["manifest_hash"]);
    if (!fs["config_hash"].empty()) {
      part = "config_hash";
      if (!fs["config_hash"].isString()) throw InputError(name, part, "", "expected the configuration's hash as text");
      e.config_hash_ = static_cast<std::string>(fs["config_hash"]);
    }
    // Stored as a real (FileStorage has no 64-bit integers); a value no uint64 holds is damage, and
    // converting it would be undefined behaviour.
    const double seed = static_cast<double>(fs["seed"]);
    if (!(seed >= 0 && seed < 0x1p64)) throw InputError(name, "seed", fmt::format("{}", seed), "expected a whole number >= 0");
    e.seed_ = static_cast<std::uint64_t>(seed);
    fs["min_precision"] >> e.min_precision_;
    std::vector<float> margins;
    fs["margins"] >> margins;
    if (margins.size() != 3) throw InputError(name, "margins", std::to_string(margins.size()) + " values", "expected 3");
    std::copy(margins.begin(), margins.end(), e.margins_.begin());
    e.kind_margins_ = {e.margins_, e.margins_};
    if (!fs["kind_margins_rule"].empty()) {  // version 3 files with margins per candidate kind
      part = "kind_margins_rule";
      const std::string rule = fs["kind_margins_rule"].isString() ? static_cast<std::string>(fs["kind_margins_rule"]) : "";
      const auto k = kind_margins_from_string(rule);
      if (!k || *k == KindMargins::kNone) throw InputError(name, part, "'" + rule + "'", "expected separate, shared, stricter or significant");
      e.kind_rule_ = *k;
      part = "kind_margins";
      std::vector<float> km;
      fs["kind_margins"] >> km;
      if (km.size() != 6) throw InputError(name, part, std::to_string(km.size()) + " values", "expected 6 (solid, then specular, Types 0-2)");
      for (float v : km)
        if (std::isnan(v) || v < 0.0f) throw InputError(name, part, fmt::format("{}", v), "expected margins >= 0");
      std::copy(km.begin(), km.begin() + 3, e.kind_margins_[0].begin());
      std::copy(km.begin() + 3, km.end(), e.kind_margins_[1].begin());
    }
    part = "size_inputs";
    if (!fs["size_inputs"].empty()) {  // absent in files from before session 10: no sizes
      const int size_inputs = static_cast<int>(fs["size_inputs"]);
      if (size_inputs < 0 || size_inputs > 2) {
        throw InputError(name, part, std::to_string(size_inputs), "expected 0, 1 (sizes) or 2 (sizes and the door-edge distance)");
      }
      e.size_inputs_ = size_inputs >= 1;
      e.edge_input_ = size_inputs == 2;
    }
    part = "members";
    e.members_ = MemberBank::read(fs.root());
    if (version == 1) {
      part = "stacking";
      e.mlps_.push_back(StackingMlp::read(fs["stacking"]));
    } else {
      part = "stacking_folds";
      const cv::FileNode folds = fs["stacking_folds"];
      if (!folds.isSeq() || folds.size() == 0) throw InputError(name, part, "", "missing: no stacking MLPs");
      int index = 0;
      for (const auto& n : folds) {
        part = fmt::format("stacking_folds[{}]", index++);
        e.mlps_.push_back(StackingMlp::read(n["stacking"]));
      }
    }
    const int inputs = static_cast<int>(e.members_.specs().size()) + (e.size_inputs_ ? stacking_size_columns(e.edge_input_) : 0);
    for (const StackingMlp& m : e.mlps_) {
      if (m.inputs() != inputs) {
        throw InputError(name, part + ".inputs", std::to_string(m.inputs()),
                         fmt::format("the MLP takes another number of inputs than the file's {} members{} give ({})",
                                     e.members_.specs().size(), e.size_inputs_ ? (e.edge_input_ ? " and the candidate's size and edge distance" : " and the candidate's size") : "", inputs));
      }
    }
  } catch (const InputError&) {
    throw;
  } catch (const cv::Exception& ex) {
    throw InputError(name, part, "", "corrupted ensemble file (" + ex.err + ")");
  } catch (const std::exception& ex) {
    throw InputError(name, part, "", ex.what());
  }
  e.source_ = name;
  if (manifest) e.verify_dataset(*manifest);
  return e;
}

}  // namespace doorsim::ensemble
