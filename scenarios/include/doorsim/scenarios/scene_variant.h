#pragma once
// The training dataset's scene variants (doorsim dataset): a catalog scene with its door, its
// installation and its handles jittered within the family, from one seed.
#include <cstdint>
#include <random>

#include "doorsim/scenes/scene_builder.h"
#include "doorsim/scenes/scene_spec.h"

namespace doorsim::scenarios {

/// Uniform in [lo, hi) from a 64-bit engine, independent of the standard library's distributions
/// (so a dataset is the same with every standard library).
double uniform(std::mt19937_64& rng, double lo, double hi);

/// Variant `variant` of `base`: variant 0 is the catalog scene itself; the others jitter the door
/// width and colour, the installation (the leaf 0–4 cm deep in its opening, a 5–9 cm casing on
/// half of them and none on the rest), handle heights (0.85–1.10 m), backsets (±1 cm), sizes
/// (±15%) and the finishes of handles and look-alikes. A jitter that no longer builds falls back
/// to the catalog scene. The same (base, variant, seed) gives the same scene.
scenes::SceneBuild scene_variant(const scenes::SceneSpec& base, int variant, std::uint64_t seed);

}  // namespace doorsim::scenarios
