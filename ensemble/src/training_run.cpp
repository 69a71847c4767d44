#include "doorsim/ensemble/training_run.h"

#include <fmt/format.h>
#include <tbb/global_control.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <fstream>
#include <map>
#include <mutex>
#include <opencv2/imgcodecs.hpp>
#include <sstream>
#include <stdexcept>

#include "doorsim/core/atomic_write.h"
#include "doorsim/core/input_error.h"
#include "doorsim/core/yaml_node.h"
#include "doorsim/ensemble/cross_validation.h"
#include "doorsim/ensemble/model_file.h"

namespace doorsim::ensemble {
namespace fs = std::filesystem;

std::string ConfigResult::id() const {
  return fmt::format("{}-{}-{}", to_string(feature), static_cast<int>(std::lround(retained_variance * 100)), classifier.name());
}

namespace {
std::vector<std::string> split_csv(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  std::string cell;
  while (std::getline(ss, cell, ',')) out.push_back(cell);
  if (!line.empty() && line.back() == ',') out.emplace_back();  // a last cell left empty is a cell
  return out;
}
std::string key_of(const std::vector<std::string>& cells) {
  return cells[0] + "," + cells[1] + "," + cells[2] + "," + cells[3];
}
}  // namespace

std::vector<ConfigResult> read_grid_results(const fs::path& dir) {
  const fs::path summary_file = dir / "summary.csv", results_file = dir / "results.csv", mis_file = dir / "misclassified.csv";
  std::ifstream sum(summary_file), res(results_file), mis(mis_file);
  for (const auto* f : {&summary_file, &results_file, &mis_file}) {
    if (!std::ifstream(*f)) throw InputError(f->string(), "", "", "missing: is this a `doorsim train` output folder?");
  }
  std::string line;
  std::getline(sum, line);
  if (line.rfind("type,feature,pca,classifier,f05_mean", 0) != 0 || split_csv(line).size() != 14) {
    throw InputError(summary_file.string(), "header", "", "not a grid summary of this doorsim version");
  }
  std::vector<ConfigResult> out;
  std::map<std::string, std::size_t> index;
  int row = 1;
  while (std::getline(sum, line)) {
    ++row;
    const auto c = split_csv(line);
    const auto bad = [&](const std::string& what) {
      return InputError(summary_file.string(), "row " + std::to_string(row), "'" + line + "'", what);
    };
    if (c.size() != 14) throw bad("expected 14 columns");
    ConfigResult r;
    try {
      r.type = std::stoi(c[0]);
      const auto f = feature_from_string(c[1]);
      const auto clf = classifier_from_name(c[3]);
      if (!f || !clf || r.type < 0 || r.type > 2) throw bad("unknown type, feature or classifier");
      r.feature = *f;
      r.retained_variance = std::stoi(c[2]) / 100.0;
      r.classifier = *clf;
      r.mean_f05 = std::stod(c[4]), r.std_f05 = std::stod(c[5]), r.mean_ppv = std::stod(c[6]);
      r.mean_tpr = std::stod(c[7]), r.mean_acc = std::stod(c[8]), r.single_class = c[9] == "1";
      r.dims = std::stoi(c[10]), r.model_bytes = std::stoull(c[11]), r.reduction_bytes = std::stoull(c[12]);
      r.seconds = std::stod(c[13]);
    } catch (const std::logic_error&) {
      throw bad("a number does not parse");
    }
    index[key_of(c)] = out.size();
    out.push_back(std::move(r));
  }
  std::getline(res, line);
  row = 1;
  while (std::getline(res, line)) {
    ++row;
    const auto c = split_csv(line);
    if (c.size() != 16) throw InputError(results_file.string(), "row " + std::to_string(row), "'" + line + "'", "expected 16 columns");
    const auto it = index.find(key_of(c));
    if (it == index.end()) throw InputError(results_file.string(), "row " + std::to_string(row), key_of(c), "configuration not in summary.csv");
    if (c[5] == "validation") out[it->second].fold_f05.push_back(std::atof(c[14].c_str()));
  }
  // Every row names a configuration of summary.csv and an image: a row that does not is a damaged
  // or foreign file, and the complementary sets chosen from it would be wrong, so it is refused.
  std::getline(mis, line);
  row = 1;
  while (std::getline(mis, line)) {
    ++row;
    const auto c = split_csv(line);
    const auto bad = [&](const std::string& what) {
      return InputError(mis_file.string(), "row " + std::to_string(row), "'" + line + "'", what);
    };
    if (c.size() != 5 || c[4].empty()) throw bad("expected 5 columns (type,feature,pca,classifier,image)");
    const auto it = index.find(key_of(c));
    if (it == index.end()) throw bad("configuration not in summary.csv");
    out[it->second].misclassified.push_back(c[4]);
  }
  return out;
}

namespace {
const char* kGridFolds = "grouped by scene variant, stratified by type";
}  // namespace

void verify_grid_dataset(const fs::path& dir, const fs::path& manifest) {
  const fs::path record = dir / "dataset.yaml";
  if (!fs::exists(record)) {
    throw InputError(record.string(), "", "",
                     "missing: a grid from before the folds were grouped by scene variant (or not a `doorsim train` "
                     "folder); run the grid again");
  }
  const YamlNode root = YamlNode::load_file(record);
  root.allow_only({"manifest", "manifest_hash", "folds"});
  const std::string stored = root.string_or("manifest_hash", ""), folds = root.string_or("folds", "");
  if (folds != kGridFolds) {
    throw InputError(record.string(), "folds", "'" + folds + "'", std::string("not folds ") + kGridFolds + "; run the grid again");
  }
  const std::string actual = file_hash(manifest);
  if (actual != stored) {
    throw InputError(record.string(), "manifest_hash", stored,
                     fmt::format("the grid was run on another dataset: {} hashes to {} (stored {})", manifest.string(),
                                 actual.empty() ? "nothing (unreadable)" : actual, stored.empty() ? "none" : stored));
  }
}

Grid load_grid(const std::string& name) {
  Grid g;
  if (name == "quick") {
    // Covariance features only: their PCA is the cheap one (1296 values, not 8100 or 10,000).
    g.features = {FeatureKind::kCovariance};
    g.retained_variance = {0.85};
    g.classifiers = {*classifier_from_name("KNN-7"), *classifier_from_name("RT-7"), *classifier_from_name("ADA-REAL-2")};
    return g;
  }
  if (name == "thesis") {
    g.features = {FeatureKind::kCovariance, FeatureKind::kCannyPixels, FeatureKind::kHog};
    g.retained_variance = {0.75, 0.85, 0.99, 1.0};
    g.classifiers = thesis_classifiers();
    return g;
  }
  const YamlNode root = YamlNode::load_file(name);
  root.allow_only({"features", "pca", "classifiers", "types", "folds", "seed"});
  const YamlNode f = root["features"];
  for (std::size_t i = 0; i < f.size(); ++i) {
    const auto k = feature_from_string(f.at(i).as_string());
    if (!k) f.at(i).fail("unknown feature (HOG, COV, PIX)");
    g.features.push_back(*k);
  }
  const YamlNode p = root["pca"];
  for (std::size_t i = 0; i < p.size(); ++i) g.retained_variance.push_back(p.at(i).as_number(0.05, 1.0));
  const YamlNode c = root["classifiers"];
  for (std::size_t i = 0; i < c.size(); ++i) {
    const auto s = classifier_from_name(c.at(i).as_string());
    if (!s) c.at(i).fail("unknown classifier (KNN-3/7/11/21, SVM-LIN, SVM-RBF, ADA-DSC-2/5, ADA-REAL-2/5, RT-3/7/19)");
    g.classifiers.push_back(*s);
  }
  if (root.has("types")) {
    g.types.clear();
    const YamlNode t = root["types"];
    for (std::size_t i = 0; i < t.size(); ++i) g.types.push_back(static_cast<int>(t.at(i).as_number(0, 2)));
  }
  g.folds = root.integer_or("folds", g.folds, 2, 50);
  g.seed = static_cast<std::uint64_t>(root.number_or("seed", 1, 0, 9e15));
  return g;
}

LabelledImages read_split(const fs::path& dataset, const std::string& split) {
  const fs::path manifest = dataset / "manifest.csv";
  std::ifstream in(manifest);
  if (!in) throw InputError(manifest.string(), "", "", "no manifest: is this a `doorsim dataset` folder?");
  std::string line;
  std::getline(in, line);
  if (line.rfind("image,split,label", 0) != 0) throw InputError(manifest.string(), "header", "", "not a doorsim manifest");
  // Manifests from before the extents were recorded have 14 columns (17 since): no geometry then.
  const std::vector<std::string> header = split_csv(line);
  const bool has_geometry = header.size() >= 17 && header[8] == "kind" && header[14] == "extent_x_m" &&
                            header[15] == "extent_y_m" && header[16] == "extent_z_m";
  if (header.size() < 6 || header[3] != "scene" || header[5] != "variant") {
    throw InputError(manifest.string(), "header", line, "no scene and variant columns: the folds cannot keep scene variants whole");
  }
  int off_grasp_column = -1, edge_column = -1, opening_column = -1, top_column = -1, plane_column = -1, glint_column = -1;
  for (std::size_t i = 0; i < header.size(); ++i) {
    if (header[i] == "off_grasp") off_grasp_column = static_cast<int>(i);
    if (header[i] == "edge_distance_m") edge_column = static_cast<int>(i);
    if (header[i] == "beyond_opening_m") opening_column = static_cast<int>(i);
    if (header[i] == "top_width_m") top_column = static_cast<int>(i);
    if (header[i] == "plane") plane_column = static_cast<int>(i);
    if (header[i] == "glint_px") glint_column = static_cast<int>(i);
  }
  std::map<std::string, int> group_ids, door_ids;
  LabelledImages out;
  int row = 1;
  while (std::getline(in, line)) {
    ++row;
    const std::vector<std::string> f = split_csv(line);
    const std::string label = f.size() > 2 ? f[2] : "";
    if (label.size() != 5 || label.rfind("type", 0) != 0 || label[4] < '0' || label[4] > '2') {
      throw InputError(manifest.string(), "row " + std::to_string(row), "'" + label + "'", "bad label");
    }
    if (f[1] != split) continue;
    if (f.size() < 6) throw InputError(manifest.string(), "row " + std::to_string(row), line, "too few columns");
    out.files.push_back(f[0]);
    out.types.push_back(label[4] - '0');
    const std::string group = f[3] + "/" + f[5];
    const auto id = group_ids.emplace(group, static_cast<int>(out.group_names.size())).first;
    if (id->second == static_cast<int>(out.group_names.size())) out.group_names.push_back(group);
    out.groups.push_back(id->second);
    out.off_grasp.push_back(off_grasp_column >= 0 && static_cast<int>(f.size()) > off_grasp_column && f[off_grasp_column] == "1");
    if (plane_column >= 0) {
      const std::string plane = static_cast<int>(f.size()) > plane_column ? f[plane_column] : "";
      if (f.size() < 7 || plane.empty() || plane.find_first_not_of("0123456789") != std::string::npos) {
        throw InputError(manifest.string(), "row " + std::to_string(row) + ", plane", "'" + plane + "'",
                         "expected the candidate's door plane index (0, 1, …)");
      }
      const auto door = door_ids.emplace(group + "/" + f[6] + "/" + plane, static_cast<int>(door_ids.size())).first;
      out.doors.push_back(door->second);
    }
    if (!has_geometry) continue;
    CandidateGeometry g;
    try {
      if (f.size() < 17) throw std::invalid_argument("too few columns");
      g.specular = f[8] == "specular";
      g.extent_x_m = std::stod(f[14]);
      g.extent_y_m = std::stod(f[15]);
      g.extent_z_m = std::stod(f[16]);
      if (edge_column >= 0) {
        if (static_cast<int>(f.size()) <= edge_column) throw std::invalid_argument("too few columns");
        g.edge_recorded = true;
        if (!f[edge_column].empty()) g.edge_distance_m = std::stod(f[edge_column]);
      }
      if (opening_column >= 0) {
        if (static_cast<int>(f.size()) <= opening_column) throw std::invalid_argument("too few columns");
        if (!f[opening_column].empty()) g.beyond_opening_m = std::stod(f[opening_column]);
      }
      if (top_column >= 0) {
        if (static_cast<int>(f.size()) <= top_column) throw std::invalid_argument("too few columns");
        if (!f[top_column].empty()) g.top_width_m = std::stod(f[top_column]);
      }
      if (glint_column >= 0) {
        if (static_cast<int>(f.size()) <= glint_column) throw std::invalid_argument("too few columns");
        const std::string& glint = f[glint_column];
        if (!glint.empty()) {
          if (glint.find_first_not_of("0123456789") != std::string::npos) throw std::invalid_argument("bad glint_px");
          g.glint_px = std::stoi(glint);
        }
      }
    } catch (const std::exception&) {
      throw InputError(manifest.string(), "row " + std::to_string(row), line,
                       "bad extent_x_m/extent_y_m/extent_z_m/edge_distance_m/beyond_opening_m/top_width_m/glint_px");
    }
    out.geometry.push_back(g);
  }
  return out;
}

std::vector<cv::Mat> read_images(const fs::path& dataset, const std::vector<std::string>& files) {
  std::vector<cv::Mat> images(files.size());
  tbb::parallel_for(std::size_t{0}, files.size(), [&](std::size_t i) {
    images[i] = cv::imread((dataset / files[i]).string(), cv::IMREAD_GRAYSCALE);
  });
  for (std::size_t i = 0; i < files.size(); ++i) {
    if (images[i].empty()) {
      throw InputError((dataset / "manifest.csv").string(), "image", "'" + files[i] + "'",
                       "unreadable image " + (dataset / files[i]).string());
    }
  }
  return images;
}

fs::path height_image_path(const std::string& file) { return fs::path("height") / file; }

std::vector<cv::Mat> read_images_with_height(const fs::path& dataset, const std::vector<std::string>& files) {
  std::vector<cv::Mat> images = read_images(dataset, files);
  std::vector<cv::Mat> heights(files.size());
  tbb::parallel_for(std::size_t{0}, files.size(), [&](std::size_t i) {
    const fs::path file = dataset / height_image_path(files[i]);
    if (fs::exists(file)) heights[i] = cv::imread(file.string(), cv::IMREAD_GRAYSCALE);  // else: no decoder warning
  });
  for (std::size_t i = 0; i < files.size(); ++i) {
    if (heights[i].empty() || heights[i].size() != images[i].size()) {
      throw InputError((dataset / "manifest.csv").string(), "image", "'" + files[i] + "'",
                       "no height image " + (dataset / height_image_path(files[i])).string() +
                           " of its size: members that read the height image need a dataset made with `height_images: true`");
    }
    images[i] = candidate_channels(images[i], heights[i]);
  }
  return images;
}

std::vector<ConfigResult> run_grid(const fs::path& dataset, const Grid& grid, const fs::path& out, int jobs,
                                   const TrainProgress& progress) {
  const LabelledImages train = read_split(dataset, "train");
  if (train.files.size() < static_cast<std::size_t>(2 * grid.folds)) {
    throw InputError((dataset / "manifest.csv").string(), "train", std::to_string(train.files.size()) + " images",
                     "too few training images for " + std::to_string(grid.folds) + "-fold cross-validation");
  }
  tbb::global_control limit(tbb::global_control::max_allowed_parallelism, std::max(1, jobs));
  // Features once per kind, for every training image.
  const bool height = std::any_of(grid.features.begin(), grid.features.end(), uses_height);
  const std::vector<cv::Mat> images = height ? read_images_with_height(dataset, train.files) : read_images(dataset, train.files);
  std::map<FeatureKind, cv::Mat> features;
  for (FeatureKind k : grid.features) features[k] = feature_matrix(images, k);
  // One fold assignment for every problem, whole scene variants to folds (their views are
  // near-copies: split between folds they would inflate every estimate), stratified by type as
  // far as the variants allow; per feature, the reductions of each fold are fitted once (all
  // components) and shared by every type and classifier.
  cv::Mat types(static_cast<int>(train.types.size()), 1, CV_32S);
  for (std::size_t i = 0; i < train.types.size(); ++i) types.at<int>(static_cast<int>(i)) = train.types[i];
  if (train.group_names.size() < static_cast<std::size_t>(grid.folds)) {
    throw InputError((dataset / "manifest.csv").string(), "train", std::to_string(train.group_names.size()) + " scene variants",
                     "too few scene variants for " + std::to_string(grid.folds) + "-fold cross-validation by variant");
  }
  const std::vector<int> fold = grouped_stratified_folds(types, train.groups, grid.folds, grid.seed);
  struct Job {
    int type;
    FeatureKind feature;
    double pca;
    std::size_t pca_index;
    ClassifierSpec clf;
  };
  std::vector<Job> work;
  for (int t : grid.types)
    for (FeatureKind f : grid.features)
      for (std::size_t p = 0; p < grid.retained_variance.size(); ++p)
        for (const auto& c : grid.classifiers) work.push_back({t, f, grid.retained_variance[p], p, c});
  std::vector<CvResult> results(work.size());
  std::vector<double> seconds(work.size(), 0.0);
  std::mutex finished_mutex;
  std::ostringstream finished;
  finished << "type,feature,pca,classifier,f05_mean,f05_std,seconds\n";
  write_text_atomically(out / "finished.csv", finished.str());
  std::atomic<int> done{0};
  for (FeatureKind f : grid.features) {
    const auto reduced = reduce_folds(features.at(f), fold, grid.folds, grid.retained_variance);
    std::vector<std::size_t> mine;
    for (std::size_t j = 0; j < work.size(); ++j)
      if (work[j].feature == f) mine.push_back(j);
    tbb::parallel_for(std::size_t{0}, mine.size(), [&](std::size_t m) {
      const Job& w = work[mine[m]];
      cv::Mat y(types.rows, 1, CV_32S);
      for (int i = 0; i < types.rows; ++i) y.at<int>(i) = types.at<int>(i) == w.type ? 1 : 0;
      const auto t0 = std::chrono::steady_clock::now();
      results[mine[m]] = cross_validate(reduced[w.pca_index], y, w.clf, grid.seed, train.groups);
      seconds[mine[m]] = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      {
        // What has finished so far, rewritten (atomically) as each configuration ends: an
        // interrupted grid still shows its results and what each configuration cost.
        std::lock_guard<std::mutex> lock(finished_mutex);
        finished << fmt::format("{},{},{},{},{:.4f},{:.4f},{:.2f}\n", w.type, to_string(w.feature),
                                static_cast<int>(w.pca * 100), w.clf.name(), results[mine[m]].mean.f05,
                                results[mine[m]].stddev.f05, seconds[mine[m]]);
        write_text_atomically(out / "finished.csv", finished.str());
      }
      if (progress) progress(++done, static_cast<int>(work.size()));
    });
  }

  std::vector<ConfigResult> summary;
  std::ostringstream csv, sum, mis;
  csv << "type,feature,pca,classifier,fold,part,tp,fp,tn,fn,ppv,tpr,acc,f1,f05,single_class\n";
  sum << "type,feature,pca,classifier,f05_mean,f05_std,ppv_mean,tpr_mean,acc_mean,single_class,dims,model_bytes,"
         "reduction_bytes,seconds\n";
  mis << "type,feature,pca,classifier,image\n";
  for (std::size_t j = 0; j < work.size(); ++j) {
    const Job& w = work[j];
    const CvResult& r = results[j];
    const std::string id = fmt::format("{},{},{},{}", w.type, to_string(w.feature), static_cast<int>(w.pca * 100), w.clf.name());
    for (std::size_t f = 0; f < r.folds.size(); ++f) {
      for (int part = 0; part < 2; ++part) {
        const Confusion& c = part ? r.folds[f].validation : r.folds[f].train;
        const Metrics& m = part ? r.folds[f].validation_metrics : r.folds[f].train_metrics;
        csv << fmt::format("{},{},{},{},{},{},{},{:.4f},{:.4f},{:.4f},{:.4f},{:.4f},{}\n", id, f, part ? "validation" : "train",
                           c.tp, c.fp, c.tn, c.fn, m.ppv, m.tpr, m.acc, m.f1, m.f05, m.single_class ? 1 : 0);
      }
    }
    ConfigResult c{w.type, w.feature, w.pca, w.clf, r.mean.f05, r.stddev.f05, r.mean.ppv, r.mean.tpr, r.mean.acc,
                   r.any_single_class};
    for (const auto& f : r.folds) c.fold_f05.push_back(f.validation_metrics.f05);
    for (int i : r.misclassified) c.misclassified.push_back(train.files[i]);
    c.dims = r.dims;
    c.model_bytes = r.model_bytes;
    const std::size_t d = static_cast<std::size_t>(feature_length(w.feature));
    c.reduction_bytes = 2 * d * sizeof(float) + (r.dims != static_cast<int>(d) ? static_cast<std::size_t>(r.dims) * d * sizeof(float) : 0);
    c.seconds = seconds[j];
    sum << fmt::format("{},{:.4f},{:.4f},{:.4f},{:.4f},{:.4f},{},{},{},{},{:.2f}\n", id, r.mean.f05, r.stddev.f05, r.mean.ppv,
                       r.mean.tpr, r.mean.acc, r.any_single_class ? 1 : 0, c.dims, c.model_bytes, c.reduction_bytes,
                       c.seconds);
    for (const auto& f : c.misclassified) mis << id << "," << f << "\n";
    summary.push_back(std::move(c));
  }
  // Tables like the thesis's 8.5–8.7: one per type, rows classifiers, columns feature × PCA,
  // cells the mean validation F0.5 (± std; * = a fold predicted one class only).
  std::ostringstream md;
  for (int t : grid.types) {
    md << fmt::format("## Type {} against the rest: mean validation F0.5 ({}-fold)\n\n| classifier |", t, grid.folds);
    for (FeatureKind f : grid.features)
      for (double p : grid.retained_variance) md << fmt::format(" {}-{} |", to_string(f), static_cast<int>(p * 100));
    md << "\n|---|";
    for (std::size_t i = 0; i < grid.features.size() * grid.retained_variance.size(); ++i) md << "---|";
    md << "\n";
    for (const auto& c : grid.classifiers) {
      md << "| " << c.name() << " |";
      for (FeatureKind f : grid.features)
        for (double p : grid.retained_variance)
          for (const auto& s : summary)
            if (s.type == t && s.feature == f && s.retained_variance == p && s.classifier.name() == c.name())
              md << fmt::format(" {:.3f} ± {:.3f}{} |", s.mean_f05, s.std_f05, s.single_class ? "*" : "");
      md << "\n";
    }
    md << "\n";
  }
  write_text_atomically(out / "results.csv", csv.str());
  write_text_atomically(out / "summary.csv", sum.str());
  write_text_atomically(out / "misclassified.csv", mis.str());
  write_text_atomically(out / "tables.md", md.str());
  write_text_atomically(out / "dataset.yaml", fmt::format("manifest: \"{}\"\nmanifest_hash: \"{}\"\nfolds: {}\n",
                                                          (dataset / "manifest.csv").string(),
                                                          file_hash(dataset / "manifest.csv"), kGridFolds));
  return summary;
}

}  // namespace doorsim::ensemble
