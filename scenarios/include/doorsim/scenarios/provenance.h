#pragma once
// Where a scene stands with respect to the default ensemble's data (DESIGN.md, "Evaluation
// discipline"): `train`, `val` or `test` when the default dataset config draws from its design —
// catalogue families by name, generated scenes (`gen_NNNNNNN`) by seed range — and `unseen`
// otherwise. Reports split their figures by this tag; the headline figures are the unseen ones.
#include <cstdint>
#include <optional>
#include <string>

#include "doorsim/scenarios/dataset.h"
#include "doorsim/scenes/scene_spec.h"

namespace doorsim::scenarios {

/// The tag against `config`'s splits.
std::string provenance_of(const scenes::SceneSpec& scene, const DatasetConfig& config);
/// The tag against the default dataset config (read once).
std::string provenance_of(const scenes::SceneSpec& scene);

/// The seed of a generated scene's family (`gen_0001234` → 1234); none for any other family.
std::optional<std::uint64_t> generated_seed(const std::string& family);

}  // namespace doorsim::scenarios
