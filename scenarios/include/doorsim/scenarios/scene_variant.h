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
/// (±15%) and the finishes of handles and look-alikes. A jitter that does not build is drawn
/// again (from a hash of the seed and the draw number), up to `max_draws` draws; `redraws`
/// (when given) counts the draws that did not build, for the caller to report. When none builds
/// the variant is an InputError naming the base scene's file, "variant" and its number: a
/// variant is never silently the catalog scene under another number. The same (base, variant,
/// seed) gives the same scene.
constexpr int kVariantDraws = 16;
scenes::SceneBuild scene_variant(const scenes::SceneSpec& base, int variant, std::uint64_t seed, int* redraws = nullptr,
                                 int max_draws = kVariantDraws);

}  // namespace doorsim::scenarios
