#include "doorsim/scenarios/candidate_sizes.h"

#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>

#include "doorsim/core/input_error.h"
#include "doorsim/ensemble/stacked_ensemble.h"
#include "doorsim/ensemble/training_run.h"

namespace doorsim::scenarios {
namespace fs = std::filesystem;
namespace {

using Size = ensemble::CandidateGeometry;

// From a `doorsim detect` (or triage) folder: the candidate whose shadow_image is the file.
std::optional<Size> from_candidates_json(const fs::path& image) {
  const fs::path json_file = image.parent_path() / "candidates.json";
  if (!fs::exists(json_file)) return std::nullopt;
  std::ifstream in(json_file);
  const nlohmann::json j = nlohmann::json::parse(in, nullptr, false);
  if (j.is_discarded() || !j.contains("candidates") || !j["candidates"].is_array()) {
    throw InputError(json_file.string(), "candidates", "", "not a readable candidates.json (for the size of " + image.string() + ")");
  }
  for (const auto& c : j["candidates"]) {
    if (!c.is_object() || c.value("shadow_image", "") != image.filename().string()) continue;
    const auto& e = c.value("extent_m", nlohmann::json::array());
    if (!e.is_array() || e.size() != 3 || !e[0].is_number() || !e[1].is_number() || !e[2].is_number()) {
      throw InputError(json_file.string(), "extent_m", e.dump(), "expected three numbers (for " + image.string() + ")");
    }
    Size s;
    s.specular = c.value("kind", "") == "specular";
    s.extent_x_m = e[0].get<double>();
    s.extent_y_m = e[1].get<double>();
    s.extent_z_m = e[2].get<double>();
    const auto& edge = c.value("edge_distance_m", nlohmann::json());  // null: no door edge found
    if (!edge.is_null() && !edge.is_number()) {
      throw InputError(json_file.string(), "edge_distance_m", edge.dump(), "expected a number or null (for " + image.string() + ")");
    }
    if (edge.is_number()) s.edge_distance_m = edge.get<double>();
    return s;
  }
  return std::nullopt;
}

// From a `doorsim dataset` folder: the manifest.csv up to three folders above the image
// (DATASET/split/typeN/file.png), its row for the image. Manifests are read once each.
std::optional<Size> from_manifest(const fs::path& image, std::map<fs::path, std::map<std::string, Size>>& cache) {
  fs::path dir = fs::absolute(image).parent_path();
  for (int up = 0; up < 3 && !dir.empty(); ++up, dir = dir.parent_path()) {
    if (!fs::exists(dir / "manifest.csv")) continue;
    auto it = cache.find(dir);
    if (it == cache.end()) {
      std::map<std::string, Size> rows;
      for (const char* split : {"train", "val", "test"}) {
        const ensemble::LabelledImages li = ensemble::read_split(dir, split);
        for (std::size_t i = 0; i < li.files.size() && i < li.geometry.size(); ++i) rows[li.files[i]] = li.geometry[i];
      }
      it = cache.emplace(dir, std::move(rows)).first;
    }
    const auto row = it->second.find(fs::relative(fs::absolute(image), dir).generic_string());
    if (row != it->second.end()) return row->second;
  }
  return std::nullopt;
}

}  // namespace

cv::Mat candidate_sizes(const std::vector<std::string>& images) {
  cv::Mat sizes(static_cast<int>(images.size()), ensemble::kSizeInputs, CV_32F);
  std::map<fs::path, std::map<std::string, Size>> manifests;
  for (std::size_t i = 0; i < images.size(); ++i) {
    std::optional<Size> s = from_candidates_json(images[i]);
    if (!s) s = from_manifest(images[i], manifests);
    if (!s) {
      throw InputError(images[i], "size", "",
                       "this ensemble also takes the candidate's size: classify images in a `doorsim detect` output folder "
                       "(candidates.json) or a `doorsim dataset` folder (manifest.csv)");
    }
    ensemble::size_inputs_row(s->specular, s->extent_x_m, s->extent_y_m, s->extent_z_m, s->edge_distance_m, sizes.ptr<float>(static_cast<int>(i)));
  }
  return sizes;
}

}  // namespace doorsim::scenarios
