#include "doorsim/ensemble/ensemble_protocol.h"

#include <fmt/format.h>
#include <tbb/parallel_for.h>
#include <yaml-cpp/yaml.h>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <sstream>

#include "doorsim/core/atomic_write.h"
#include "doorsim/core/data_dir.h"
#include "doorsim/core/fingerprint.h"
#include "doorsim/core/hash.h"
#include "doorsim/core/input_error.h"
#include "doorsim/core/yaml_node.h"
#include "doorsim/ensemble/cross_validation.h"
#include "doorsim/ensemble/model_file.h"

namespace doorsim::ensemble {
namespace fs = std::filesystem;

fs::path default_ensemble_path() {
  if (const char* env = std::getenv("DOORSIM_ENSEMBLE"); env && *env) return env;
  return data_dir() / "out" / "models" / "default.ensemble.yml.gz";
}

fs::path default_ensemble_config() { return data_dir() / "ensemble" / "configs" / "default.yaml"; }

std::optional<MemberSpec> member_from_id(const std::string& id) {
  // T<type>-<feature>-<pca>-<classifier, which may hold dashes>
  const auto d1 = id.find('-'), d2 = id.find('-', d1 + 1), d3 = id.find('-', d2 + 1);
  if (id.size() < 4 || id[0] != 'T' || d1 != 2 || d2 == std::string::npos || d3 == std::string::npos) return std::nullopt;
  MemberSpec m;
  if (id[1] < '0' || id[1] > '2') return std::nullopt;
  m.type = id[1] - '0';
  const auto feature = feature_from_string(id.substr(d1 + 1, d2 - d1 - 1));
  const auto clf = classifier_from_name(id.substr(d3 + 1));
  const std::string pca = id.substr(d2 + 1, d3 - d2 - 1);
  if (!feature || !clf || pca.empty() || pca.find_first_not_of("0123456789") != std::string::npos) return std::nullopt;
  const int percent = std::stoi(pca);
  if (percent < 5 || percent > 100) return std::nullopt;
  m.feature = *feature;
  m.classifier = *clf;
  m.retained_variance = percent / 100.0;
  return m;
}

EnsembleConfig load_ensemble_config(const fs::path& file) {
  const YamlNode root = YamlNode::load_file(file);
  root.allow_only({"members", "hidden_layers", "folds", "min_precision", "seed", "size_inputs", "edge_input", "nested_margins", "kind_margins",
                   "one_handle_margins", "repeats", "pca_solver", "mirror_handles", "mirror_shift_px", "note"});
  EnsembleConfig c;
  const YamlNode members = root["members"];
  if (!members.is_sequence() || members.size() == 0) members.fail("expected a list of member ids like T1-HOG-75-SVM-RBF");
  bool has_type[3] = {false, false, false};
  for (std::size_t i = 0; i < members.size(); ++i) {
    const YamlNode m = members.at(i);
    const auto spec = m.is_scalar() ? member_from_id(m.raw().as<std::string>()) : std::nullopt;
    if (!spec) m.fail("not a member id like T1-HOG-75-SVM-RBF (type, feature, PCA %, classifier)");
    has_type[spec->type] = true;
    c.members.push_back(*spec);
  }
  for (int t = 0; t < 3; ++t)
    if (!has_type[t]) members.fail(fmt::format("no member recognizes Type {}", t));
  c.hidden_layers = root.integer_or("hidden_layers", c.hidden_layers, 1, 11);
  c.folds = root.integer_or("folds", c.folds, 2, 50);
  c.min_precision = root.number_or("min_precision", c.min_precision, 0.5, 1.0);
  c.seed = static_cast<std::uint64_t>(root.number_or("seed", 1, 0, 9e15));
  c.size_inputs = root.boolean_or("size_inputs", c.size_inputs);
  c.edge_input = root.boolean_or("edge_input", c.edge_input);
  if (c.edge_input && !c.size_inputs) root.fail_key("edge_input", "an input beside the sizes: needs size_inputs: true");
  c.nested_margins = root.boolean_or("nested_margins", c.nested_margins);
  c.one_handle_margins = root.boolean_or("one_handle_margins", c.one_handle_margins);
  c.kind_margins = *kind_margins_from_string(root.choice_or("kind_margins", to_string(c.kind_margins), {"none", "separate", "shared", "stricter", "significant"}));
  c.repeats = root.integer_or("repeats", c.repeats, 1, 10);
  c.mirror_handles = root.boolean_or("mirror_handles", c.mirror_handles);
  c.mirror_shift_px = root.integer_or("mirror_shift_px", c.mirror_shift_px, 0, 20);
  if (c.mirror_shift_px > 0 && !c.mirror_handles) root.fail_key("mirror_shift_px", "shifts the mirrored copies: needs mirror_handles: true");
  c.pca_solver = *pca_solver_from_string(root.choice_or("pca_solver", to_string(c.pca_solver), {"exact", "leading"}));
  c.note = root.string_or("note", "");
  return c;
}

std::string ensemble_config_yaml(const EnsembleConfig& config) {
  YAML::Emitter y;
  y << YAML::BeginMap;
  if (!config.note.empty()) y << YAML::Key << "note" << YAML::Value << config.note;
  y << YAML::Key << "members" << YAML::Value << YAML::BeginSeq;
  for (const auto& m : config.members) y << m.id();
  y << YAML::EndSeq;
  y << YAML::Key << "hidden_layers" << YAML::Value << config.hidden_layers;
  y << YAML::Key << "folds" << YAML::Value << config.folds;
  y << YAML::Key << "min_precision" << YAML::Value << config.min_precision;
  y << YAML::Key << "seed" << YAML::Value << config.seed;
  if (config.size_inputs) y << YAML::Key << "size_inputs" << YAML::Value << true;
  if (config.edge_input) y << YAML::Key << "edge_input" << YAML::Value << true;
  if (config.nested_margins) y << YAML::Key << "nested_margins" << YAML::Value << true;
  if (config.one_handle_margins) y << YAML::Key << "one_handle_margins" << YAML::Value << true;
  if (config.kind_margins != KindMargins::kNone) y << YAML::Key << "kind_margins" << YAML::Value << to_string(config.kind_margins);
  if (config.repeats > 1) y << YAML::Key << "repeats" << YAML::Value << config.repeats;
  if (config.mirror_handles) y << YAML::Key << "mirror_handles" << YAML::Value << true;
  if (config.mirror_shift_px > 0) y << YAML::Key << "mirror_shift_px" << YAML::Value << config.mirror_shift_px;
  if (config.pca_solver == PcaSolver::kLeading) y << YAML::Key << "pca_solver" << YAML::Value << to_string(config.pca_solver);
  y << YAML::EndMap;
  return std::string(y.c_str()) + "\n";
}

std::string ensemble_config_hash(const EnsembleConfig& config) {
  EnsembleConfig settings = config;
  settings.note.clear();  // words about the configuration, not part of it
  return Fingerprint().text("ensemble configuration", ensemble_config_yaml(settings)).hex();
}

DatasetSplits load_splits(const fs::path& dataset, const HandleVeto& veto, bool height) {
  DatasetSplits s;
  const auto load = [&](const std::string& split, LabelledSet& set, std::vector<std::string>* names) {
    const LabelledImages li = read_split(dataset, split);
    if (li.files.empty()) throw InputError((dataset / "manifest.csv").string(), split, "0 images", "the split is empty");
    set.types = li.types;
    set.groups = li.groups;
    set.off_grasp = li.off_grasp;
    if (li.doors.size() == li.files.size() && li.geometry.size() == li.files.size()) {
      set.doors = li.doors;
      for (const CandidateGeometry& g : li.geometry)
        set.edge_m.push_back(std::isfinite(g.edge_distance_m) ? g.edge_distance_m : std::numeric_limits<double>::infinity());
    }
    if (veto && li.geometry.size() == li.files.size()) {
      set.vetoed.resize(li.files.size());
      for (std::size_t i = 0; i < li.files.size(); ++i)
        for (int t = 1; t < 3; ++t) set.vetoed[i][t] = veto(li.geometry[i], t);
    }
    if (li.geometry.size() == li.files.size()) {
      set.sizes = cv::Mat(static_cast<int>(li.files.size()), kSizeInputs, CV_32F);
      for (std::size_t i = 0; i < li.files.size(); ++i) {
        const CandidateGeometry& g = li.geometry[i];
        size_inputs_row(g.specular, g.extent_x_m, g.extent_y_m, g.extent_z_m, g.edge_distance_m, set.sizes.ptr<float>(static_cast<int>(i)));
      }
    }
    set.images = height ? read_images_with_height(dataset, li.files) : read_images(dataset, li.files);
    if (names) *names = li.files;
  };
  load("train", s.train, nullptr);
  load("val", s.stack, &s.stack_files);
  load("test", s.test, &s.test_files);
  s.manifest = dataset / "manifest.csv";
  s.manifest_hash = file_hash(s.manifest);
  return s;
}

EnsembleEvaluation evaluate_ensemble(const StackedEnsemble& ensemble, const cv::Mat& test_scores, const LabelledSet& test,
                                     const std::string& name, bool one_handle) {
  EnsembleEvaluation ev;
  ev.members = ensemble.members().specs();
  for (std::size_t m = 0; m < ev.members.size(); ++m) {
    Confusion c;
    for (int i = 0; i < test_scores.rows; ++i)
      c.add(test.types[i] == ev.members[m].type, test_scores.at<float>(i, static_cast<int>(m)) > 0.0f);
    ev.member_metrics.push_back(compute_metrics(c));
  }
  const std::vector<Decision> d = ensemble.classify_scores(test_scores, test.sizes);
  // The operating point is the pipeline's: the margins, then the geometry check where known (and
  // with one_handle, the door check on the test split's own answers).
  const std::vector<std::array<bool, 3>> vetoed =
      one_handle ? with_one_handle_vetoes(ensemble.outputs(test_scores, test.sizes), test) : test.vetoed;
  std::vector<int> argmax, operating;
  for (std::size_t i = 0; i < d.size(); ++i) {
    argmax.push_back(d[i].type);
    const bool accepted = d[i].accepted && (vetoed.empty() || !vetoed[i][d[i].type]);
    operating.push_back(accepted ? d[i].type : 0);
    if (!accepted) ev.rejected[test.types[i]]++;
    if (d[i].accepted && !accepted) ev.geometry_vetoes++;
    if (i < test.off_grasp.size() && test.off_grasp[i]) ev.off_grasp++, ev.off_grasp_accepted[operating.back()]++;
  }
  ev.argmax = evaluate_types(test.types, argmax);
  ev.operating = evaluate_types(test.types, operating);
  std::ostringstream md;
  md << fmt::format("## Test split ({} images: {} Type 0, {} Type 1, {} Type 2), like thesis table 9.1\n\n",
                    test.types.size(), ev.argmax.confusion[0][0] + ev.argmax.confusion[0][1] + ev.argmax.confusion[0][2],
                    ev.argmax.confusion[1][0] + ev.argmax.confusion[1][1] + ev.argmax.confusion[1][2],
                    ev.argmax.confusion[2][0] + ev.argmax.confusion[2][1] + ev.argmax.confusion[2][2]);
  md << "| name | F0.5 | F | ACC | PPV | TPR | TP | FP | TN | FN |\n|---|---|---|---|---|---|---|---|---|---|\n";
  for (std::size_t m = 0; m < ev.members.size(); ++m) {
    const Metrics& x = ev.member_metrics[m];
    // The confusion again, for the row.
    Confusion c;
    for (int i = 0; i < test_scores.rows; ++i)
      c.add(test.types[i] == ev.members[m].type, test_scores.at<float>(i, static_cast<int>(m)) > 0.0f);
    md << fmt::format("| {} | {:.3f} | {:.3f} | {:.3f} | {:.3f} | {:.3f} | {} | {} | {} | {} |\n", ev.members[m].id(), x.f05,
                      x.f1, x.acc, x.ppv, x.tpr, c.tp, c.fp, c.tn, c.fn);
  }
  const auto row = [&](const std::string& label, const MultiClassResult& r) {
    md << fmt::format("| {} | {:.3f} | {:.3f} | {:.3f} | {:.3f} | {:.3f} | | | | |\n", label, r.macro.f05, r.macro.f1,
                      r.macro.acc, r.macro.ppv, r.macro.tpr);
  };
  row("Ensemble " + name + " (argmax)", ev.argmax);
  row("Ensemble " + name + " (safety operating point)", ev.operating);
  md << "\nEnsemble rows: the mean over the three types of the one-vs-rest measures.\n\n";
  for (const auto* r : {&ev.argmax, &ev.operating}) {
    md << (r == &ev.argmax ? "Confusion matrix, argmax (rows truth, columns answer):\n\n"
                           : "Confusion matrix at the safety operating point (\"unsure\" answered as Type 0):\n\n");
    md << "| truth \\ answer | Type 0 | Type 1 | Type 2 |\n|---|---|---|---|\n";
    for (int t = 0; t < 3; ++t)
      md << fmt::format("| Type {} | {} | {} | {} |\n", t, r->confusion[t][0], r->confusion[t][1], r->confusion[t][2]);
    md << "\n";
  }
  md << fmt::format("Safety operating point (margins chosen on the ensemble-training split for precision ≥ {:.3f}{}):\n\n",
                    ensemble.min_precision(),
                    vetoed.empty()  ? ""
                    : one_handle    ? ", with the handle-geometry check on the candidates' extents and one handle per door, as `run` applies them"
                                    : ", with the handle-geometry check on the candidates' extents, as `run` and `detect` apply it");
  md << "| type | margin | precision | recall | recall at argmax | unsure (by true type 0/1/2) |\n|---|---|---|---|---|---|\n";
  for (int t = 1; t < 3; ++t) {
    md << fmt::format("| Type {} | {:.3f} | {:.4f} | {:.3f} | {:.3f} | |\n", t, ensemble.margins()[t],
                      ev.operating.per_type_metrics[t].ppv, ev.operating.per_type_metrics[t].tpr,
                      ev.argmax.per_type_metrics[t].tpr);
  }
  if (ensemble.kind_rule() != KindMargins::kNone) {
    const auto& k = ensemble.kind_margins();
    md << fmt::format("\nMargins per candidate kind (`kind_margins: {}`; the table's margin is the larger): Type 1 solid {:.3f}, "
                      "reflective hole {:.3f}; Type 2 solid {:.3f}, reflective hole {:.3f}.\n",
                      to_string(ensemble.kind_rule()), k[0][1], k[1][1], k[0][2], k[1][2]);
  }
  md << fmt::format("\n\"Unsure\" answers on the test split: {} Type 0, {} Type 1, {} Type 2 images ({} of them by {}).\n",
                    ev.rejected[0], ev.rejected[1], ev.rejected[2], ev.geometry_vetoes,
                    one_handle ? "the geometry check or one handle per door" : "the geometry check");
  md << fmt::format("\nOff-grasp candidates (on a handle, grasp point more than 5 cm from the handle's: Type 0, the false "
                    "positives they would be in a run): {} test images; at the operating point {} answered Type 1, {} Type 2.\n",
                    ev.off_grasp, ev.off_grasp_accepted[1], ev.off_grasp_accepted[2]);
  ev.markdown = md.str();
  return ev;
}

namespace {
// The stacking folds keep scene variants whole: the split needs at least as many as folds.
void require_stack_groups(const DatasetSplits& splits, int folds) {
  std::vector<int> g(splits.stack.groups);
  std::sort(g.begin(), g.end());
  const auto n = std::unique(g.begin(), g.end()) - g.begin();
  if (n < folds) {
    throw InputError(splits.manifest.string(), "val", fmt::format("{} scene variants", n),
                     fmt::format("too few for {}-fold cross-validation by scene variant (the stacking MLPs and margins)", folds));
  }
}
}  // namespace

std::string margin_basis_markdown(const StackedEnsemble& ensemble, const StackedEnsemble::MarginBasis& basis,
                                  const LabelledSet& stack, const std::vector<std::string>& files, int shown) {
  std::string md = fmt::format(
      "\n## What set the margins\n\nPer handle type, on the ensemble-training split's out-of-fold outputs (each image "
      "scored by the fold MLP that did not train on it; answers a check outside the ensemble vetoes left out, as the "
      "margins leave them): the answers of that type at or above the margin, and the wrong answers ranked highest — a "
      "wrong answer above many right ones holds the margin up (precision {:.3f} asked for, measured without the one scene "
      "variant that lowers it most: one scene's look-alike, seen in several views, does not decide).\n",
      ensemble.min_precision());
  for (int t = 1; t < 3; ++t) {
    struct Answer {
      float margin;
      int index;
    };
    std::vector<Answer> answers;
    for (int i = 0; i < basis.out_of_fold.rows; ++i) {
      float m = 0;
      if (argmax_type(basis.out_of_fold.ptr<float>(i), &m) != t) continue;
      const auto& vetoed = basis.vetoed.empty() ? stack.vetoed : basis.vetoed;
      if (!vetoed.empty() && vetoed[static_cast<std::size_t>(i)][t]) continue;
      answers.push_back({m, i});
    }
    std::sort(answers.begin(), answers.end(), [](const Answer& a, const Answer& b) {
      return a.margin != b.margin ? a.margin > b.margin : a.index < b.index;
    });
    // With kind margins, each answer against its own kind's margin (the kind from stack.sizes).
    const bool by_kind = ensemble.kind_rule() != KindMargins::kNone && stack.sizes.rows == basis.out_of_fold.rows;
    const auto margin_of = [&](int i) {
      return by_kind ? ensemble.kind_margins()[stack.sizes.at<float>(i, 0) > 0.0f ? 1 : 0][t] : ensemble.margins()[t];
    };
    int above = 0, above_right = 0;
    for (const Answer& a : answers) {
      if (a.margin < margin_of(a.index)) continue;
      ++above;
      above_right += stack.types[a.index] == t;
    }
    const std::string margin_text =
        by_kind ? fmt::format("margins {:.3f} (solid) and {:.3f} (reflective hole)", ensemble.kind_margins()[0][t],
                              ensemble.kind_margins()[1][t])
                : fmt::format("margin {:.3f}", ensemble.margins()[t]);
    md += fmt::format("\nType {}: {}; {} of {} answers at or above it, {} right.\n\n", t, margin_text, above, answers.size(),
                      above_right);
    md += "| rank | margin | right above it | image | true type |\n|---|---|---|---|---|\n";
    int right = 0, listed = 0;
    for (std::size_t r = 0; r < answers.size() && listed < shown; ++r) {
      const int i = answers[r].index;
      if (stack.types[i] == t) {
        ++right;
        continue;
      }
      md += fmt::format("| {} | {:.3f} | {} | {} | {} |\n", r + 1, answers[r].margin, right,
                        static_cast<std::size_t>(i) < files.size() ? files[static_cast<std::size_t>(i)] : std::to_string(i),
                        stack.types[i]);
      ++listed;
    }
  }
  return md;
}

LabelledSet with_mirrored_handles(const LabelledSet& set, int shift_px, std::uint64_t seed) {
  LabelledSet out = set;
  out.sizes = set.sizes.clone();  // its own rows to append to (a cv::Mat copy shares them)
  const auto copy_row = [](auto& column, std::size_t i) {
    if (column.size() > i) column.push_back(column[i]);
  };
  for (std::size_t i = 0; i < set.images.size(); ++i) {
    if (set.types.at(i) == 0) continue;
    cv::Mat mirrored;
    cv::flip(set.images[i], mirrored, 1);
    if (shift_px > 0) {
      const auto offset = [&](std::uint64_t axis) {
        return static_cast<int>(hash_of(seed, i, axis) % static_cast<std::uint64_t>(2 * shift_px + 1)) - shift_px;
      };
      const int dx = offset(1), dy = offset(2);
      const cv::Mat move = (cv::Mat_<double>(2, 3) << 1, 0, dx, 0, 1, dy);
      cv::warpAffine(mirrored.clone(), mirrored, move, mirrored.size(), cv::INTER_NEAREST, cv::BORDER_REPLICATE);
    }
    out.images.push_back(mirrored);
    out.types.push_back(set.types[i]);
    copy_row(out.vetoed, i);
    copy_row(out.groups, i);
    copy_row(out.off_grasp, i);
    copy_row(out.doors, i);
    copy_row(out.edge_m, i);
    if (!set.sizes.empty()) out.sizes.push_back(set.sizes.row(static_cast<int>(i)));
  }
  return out;
}

StackedEnsemble build_ensemble(const DatasetSplits& splits, const EnsembleConfig& config, EnsembleEvaluation* evaluation,
                               const MemberBank* trained) {
  require_stack_groups(splits, config.folds);
  if (trained && trained->specs() != config.members) throw std::invalid_argument("the trained members are not the configuration's");
  if (trained && trained->pca_solver() != config.pca_solver) {
    throw std::invalid_argument("the trained members' PCAs were fitted by another pca_solver than the configuration's");
  }
  const auto training_rows = [&] {
    return config.mirror_handles ? with_mirrored_handles(splits.train, config.mirror_shift_px, config.seed) : splits.train;
  };
  MemberBank bank = trained ? *trained : MemberBank::train(config.members, training_rows(), config.seed, config.pca_solver);
  const cv::Mat stack_scores = bank.scores(splits.stack.images);
  StackedEnsemble::Options o;
  o.hidden_layers = config.hidden_layers;
  o.folds = config.folds;
  o.min_precision = config.min_precision;
  o.seed = config.seed;
  o.size_inputs = config.size_inputs;
  o.edge_input = config.edge_input;
  o.nested_margins = config.nested_margins;
  o.one_handle_margins = config.one_handle_margins;
  o.kind_margins = config.kind_margins;
  o.repeats = config.repeats;
  StackedEnsemble::MarginBasis basis;
  StackedEnsemble e = StackedEnsemble::assemble(std::move(bank), splits.stack, stack_scores, o, splits.manifest_hash, &basis);
  e.set_config_hash(ensemble_config_hash(config));
  if (evaluation) {
    *evaluation = evaluate_ensemble(e, e.members().scores(splits.test.images), splits.test,
                                    fmt::format("ANN-{}", config.hidden_layers), config.one_handle_margins);
    evaluation->markdown += margin_basis_markdown(e, basis, splits.stack, splits.stack_files);
  }
  return e;
}

std::string StackingCandidate::id() const { return fmt::format("C{}-ANN-{}", set_size, hidden_layers); }

ProtocolResult run_ensemble_protocol(const DatasetSplits& splits, const std::vector<ConfigResult>& grid,
                                     const ProtocolOptions& options, const fs::path& out, const ProtocolProgress& progress) {
  const auto say = [&](const std::string& s) {
    if (progress) progress(s);
  };
  ProtocolResult r;
  require_stack_groups(splits, options.folds);
  say("selection: Tukey's HSD on the top configurations, complementary sets");
  r.selection = select_classifiers(grid, options.selection);
  // Every member of every set, trained once on the training split.
  std::vector<MemberSpec> all;
  const auto index_of = [&](const ConfigResult& c, int type) {
    const MemberSpec m{type, c.feature, c.retained_variance, c.classifier};
    for (std::size_t i = 0; i < all.size(); ++i)
      if (all[i] == m) return static_cast<int>(i);
    all.push_back(m);
    return static_cast<int>(all.size() - 1);
  };
  const int max_set = static_cast<int>(r.selection[0].sets.size());
  std::vector<std::vector<int>> set_columns(max_set);
  for (int s = 0; s < max_set; ++s)
    for (const auto& ts : r.selection)
      for (const auto& c : ts.sets.at(std::min<std::size_t>(s, ts.sets.size() - 1))) set_columns[s].push_back(index_of(c, ts.type));
  say(fmt::format("training the {} members of C-1 … C-{} on the training split ({} images)", all.size(), max_set,
                  splits.train.images.size()));
  const MemberBank bank = MemberBank::train(all, splits.train, options.seed);
  const cv::Mat stack_scores = bank.scores(splits.stack.images);
  // Stacking candidates: each set × 1 … max hidden layers, cross-validated on the stacking split.
  cv::Mat labels(static_cast<int>(splits.stack.types.size()), 1, CV_32S);
  for (std::size_t i = 0; i < splits.stack.types.size(); ++i) labels.at<int>(static_cast<int>(i)) = splits.stack.types[i];
  // The same folds (by scene variant) as StackedEnsemble::assemble uses for its MLPs and margins.
  const std::vector<int> fold = grouped_stratified_folds(labels, splits.stack.groups, options.folds, options.seed);
  for (int s = 1; s <= max_set; ++s)
    for (int l = 1; l <= options.max_hidden_layers; ++l) r.candidates.push_back({s, l, std::vector<double>(options.folds, 0.0)});
  say(fmt::format("stacking: {} MLPs × {} folds on the ensemble-training split ({} images)", r.candidates.size(),
                  options.folds, splits.stack.images.size()));
  tbb::parallel_for(std::size_t{0}, r.candidates.size() * options.folds, [&](std::size_t job) {
    StackingCandidate& c = r.candidates[job / options.folds];
    const int f = static_cast<int>(job % options.folds);
    const std::vector<int>& cols = set_columns[c.set_size - 1];
    std::vector<int> tr, va, ytr, yva;
    for (int i = 0; i < stack_scores.rows; ++i) (fold[i] == f ? va : tr).push_back(i);
    const auto take = [&](const std::vector<int>& rows, std::vector<int>& y) {
      cv::Mat X(static_cast<int>(rows.size()), static_cast<int>(cols.size()), CV_32F);
      for (std::size_t i = 0; i < rows.size(); ++i) {
        for (std::size_t j = 0; j < cols.size(); ++j) X.at<float>(static_cast<int>(i), static_cast<int>(j)) = stack_scores.at<float>(rows[i], cols[j]);
        y.push_back(splits.stack.types[rows[i]]);
      }
      return X;
    };
    const cv::Mat Xtr = take(tr, ytr), Xva = take(va, yva);
    const cv::Mat o = StackingMlp::train(Xtr, ytr, c.hidden_layers, options.seed + f + 1).outputs(Xva);
    std::vector<int> pred;
    for (int i = 0; i < o.rows; ++i) pred.push_back(argmax_type(o.ptr<float>(i)));
    c.fold_f05[f] = evaluate_types(yva, pred).macro.f05;
  });
  std::vector<std::vector<double>> groups;
  for (auto& c : r.candidates) {
    double s = 0, s2 = 0;
    for (double v : c.fold_f05) s += v, s2 += v * v;
    const double n = static_cast<double>(c.fold_f05.size());
    c.mean_f05 = s / n;
    c.std_f05 = std::sqrt(std::max(0.0, (s2 - n * c.mean_f05 * c.mean_f05) / std::max(1.0, n - 1)));
    groups.push_back(c.fold_f05);
  }
  // Every candidate was scored on the same folds: Tukey's test blocked by fold.
  r.stacking_tukey = tukey_hsd_blocked(groups, options.selection.alpha);
  r.not_worse = not_significantly_worse(r.stacking_tukey);
  // Among those not significantly worse than the best: the fewest binary classifiers, then the
  // best mean, then the fewest layers.
  r.chosen = r.not_worse.front();
  for (int i : r.not_worse) {
    const auto& a = r.candidates[i];
    const auto& b = r.candidates[r.chosen];
    if (std::tie(a.set_size, b.mean_f05, a.hidden_layers) < std::tie(b.set_size, a.mean_f05, b.hidden_layers)) r.chosen = i;
  }
  const StackingCandidate& chosen = r.candidates[r.chosen];
  r.config.hidden_layers = chosen.hidden_layers;
  r.config.folds = options.folds;
  r.config.min_precision = options.min_precision;
  r.config.seed = options.seed;
  for (int col : set_columns[chosen.set_size - 1]) r.config.members.push_back(all[col]);
  r.config.note = fmt::format("chosen by the ensemble protocol: {} (stacking F0.5 {:.3f} ± {:.3f} on the ensemble-training split)",
                              chosen.id(), chosen.mean_f05, chosen.std_f05);
  say(fmt::format("chosen {}: the final MLP, the safety margins, the test split", chosen.id()));
  StackedEnsemble::Options o;
  o.hidden_layers = chosen.hidden_layers;
  o.folds = options.folds;
  o.min_precision = options.min_precision;
  o.seed = options.seed;
  const MemberBank members = bank.subset(set_columns[chosen.set_size - 1]);
  cv::Mat chosen_scores(stack_scores.rows, static_cast<int>(set_columns[chosen.set_size - 1].size()), CV_32F);
  for (std::size_t j = 0; j < set_columns[chosen.set_size - 1].size(); ++j)
    stack_scores.col(set_columns[chosen.set_size - 1][j]).copyTo(chosen_scores.col(static_cast<int>(j)));
  StackedEnsemble ensemble = StackedEnsemble::assemble(members, splits.stack, chosen_scores, o, splits.manifest_hash);
  ensemble.set_config_hash(ensemble_config_hash(r.config));  // the file ensemble.yaml rebuilds
  r.evaluation = evaluate_ensemble(ensemble, ensemble.members().scores(splits.test.images), splits.test, chosen.id());

  // Reports.
  std::ostringstream st;
  st << "## Stacking ensembles: macro F0.5 on the ensemble-training split, " << options.folds
     << "-fold (rows the set, columns hidden layers), like thesis table 8.10\n\n| set |";
  for (int l = 1; l <= options.max_hidden_layers; ++l) st << " " << l << " |";
  st << "\n|---|";
  for (int l = 1; l <= options.max_hidden_layers; ++l) st << "---|";
  st << "\n";
  for (int s = 1; s <= max_set; ++s) {
    st << "| C-" << s << " |";
    for (const auto& c : r.candidates)
      if (c.set_size == s) st << fmt::format(" {:.3f}{} |", c.mean_f05, &c == &chosen ? " **(chosen)**" : "");
    st << "\n";
  }
  const int best = best_group(r.stacking_tukey);
  const int conf = static_cast<int>(std::lround(100 * (1 - r.stacking_tukey.alpha)));
  st << fmt::format("\nTukey's HSD over the {} candidates, folds as blocks (every candidate saw the same folds of the "
                    "ensemble-training split, by scene variant: residual mean square after the fold effect {:.3g}, df "
                    "(g − 1)(k − 1) = {:.0f}, q({:.2f}) = {:.3f}), like thesis table B.4: {} are not significantly worse "
                    "than the best ({}) — not \"equivalent\": the interval says how much worse each may be; among them the "
                    "fewest binary classifiers, then the best mean, then the fewest layers: **{}**.\n\n"
                    "| candidate | F0.5 mean ± std | difference to the best, Tukey {}% simultaneous interval | p vs best | not "
                    "significantly worse |\n|---|---|---|---|---|\n",
                    r.candidates.size(), r.stacking_tukey.mse, r.stacking_tukey.df, 1 - r.stacking_tukey.alpha,
                    r.stacking_tukey.q_critical, r.not_worse.size(), r.candidates[best].id(), chosen.id(), conf);
  for (std::size_t i = 0; i < r.candidates.size(); ++i) {
    const int ii = static_cast<int>(i);
    const bool nw = std::find(r.not_worse.begin(), r.not_worse.end(), ii) != r.not_worse.end();
    st << fmt::format("| {} | {:.3f} ± {:.3f} | {} | {:.3f} | {} |\n", r.candidates[i].id(), r.candidates[i].mean_f05,
                      r.candidates[i].std_f05,
                      ii == best ? std::string("(the best)")
                                 : fmt::format("{:+.3f} [{:+.3f}, {:+.3f}]", r.stacking_tukey.means[ii] - r.stacking_tukey.means[best],
                                               r.stacking_tukey.lower(ii, best), r.stacking_tukey.upper(ii, best)),
                      r.stacking_tukey.p[best][i], nw ? "yes" : "no");
  }
  write_text_atomically(out / "selection.md", "# Binary classifier selection\n\n" + selection_markdown(r.selection));
  write_text_atomically(out / "stacking.md", "# Stacking\n\n" + st.str());
  write_text_atomically(out / "evaluation.md", "# Evaluation\n\n" + r.evaluation.markdown);
  write_text_atomically(out / "ensemble.yaml", ensemble_config_yaml(r.config));
  ensemble.save(out / "ensemble.yml.gz");
  return r;
}

}  // namespace doorsim::ensemble
