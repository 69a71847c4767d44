#include "doorsim/scenarios/provenance.h"

#include <cctype>

namespace doorsim::scenarios {

std::optional<std::uint64_t> generated_seed(const std::string& family) {
  if (family.size() < 5 || family.rfind("gen_", 0) != 0) return std::nullopt;
  std::uint64_t seed = 0;
  for (std::size_t i = 4; i < family.size(); ++i) {
    if (!std::isdigit(static_cast<unsigned char>(family[i])) || i > 19) return std::nullopt;
    seed = seed * 10 + static_cast<std::uint64_t>(family[i] - '0');
  }
  return seed;
}

std::string provenance_of(const scenes::SceneSpec& scene, const DatasetConfig& config) {
  if (const auto seed = generated_seed(scene.family)) {
    for (const auto& [split, range] : config.generated_seeds)
      if (*seed >= range.first && *seed <= range.second) return split;
    return "unseen";
  }
  const auto it = config.split_of_family.find(scene.family);
  return it == config.split_of_family.end() ? "unseen" : it->second;
}

std::string provenance_of(const scenes::SceneSpec& scene) {
  static const DatasetConfig config = load_dataset_config(default_dataset_config());
  return provenance_of(scene, config);
}

}  // namespace doorsim::scenarios
