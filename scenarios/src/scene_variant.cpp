#include "doorsim/scenarios/scene_variant.h"

#include <algorithm>
#include <cmath>
#include <string>

#include <fmt/format.h>

#include "doorsim/core/hash.h"
#include "doorsim/core/input_error.h"

namespace doorsim::scenarios {

double uniform(std::mt19937_64& rng, double lo, double hi) {
  return lo + (hi - lo) * static_cast<double>(rng() >> 11) * 0x1.0p-53;
}

namespace {

// One draw of the jitter from `seed` (not yet built).
scenes::SceneSpec draw_variant(const scenes::SceneSpec& base, int variant, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  scenes::SceneSpec s = base;
  s.name = base.name + "_v" + std::to_string(variant);
  if (s.door.present) {
    s.door.width_m = std::clamp(s.door.width_m + uniform(rng, -0.03, 0.03), 0.7, 1.0);
    for (int c = 0; c < 3; ++c) s.door.rgba[c] = std::clamp(s.door.rgba[c] + uniform(rng, -0.05, 0.05), 0.0, 1.0);
    // The installation is not the door design: the leaf sits anywhere from flush to 4 cm deep in
    // its opening, and half the openings have no casing. With casings on two variants in three
    // and the leaf 0.5–3.5 cm deep, nearly every training knob had the casing's white strip beside
    // it, and the classifier learned the strip: knobs on the casing-less pine doors (a test
    // family) were answered Type 0 in 66 of 180 safety views (docs/ENSEMBLE.md, session 5).
    s.door.recess_m = uniform(rng, 0.0, 0.04);
    s.frame.width_m = rng() % 2 == 0 ? 0.0 : uniform(rng, 0.05, 0.09);
  }
  static const scenes::Material kFinishes[] = {scenes::Material::kMatte, scenes::Material::kPainted,
                                               scenes::Material::kBrushed, scenes::Material::kChrome};
  for (auto& f : s.fixtures) {
    const bool handle = scenes::is_handle_kind(f.kind);
    // The look-alikes varied here stay these four: the default dataset is made with this list.
    const bool look_alike = f.kind == "deadbolt_thumbturn" || f.kind == "key_cylinder" || f.kind == "coat_hook" ||
                            f.kind == "door_stop";
    if (!handle && !look_alike) continue;
    if (handle) {
      f.height_m = std::clamp(f.height_m + uniform(rng, -0.04, 0.04), 0.85, 1.10);
      if (!std::isnan(f.backset_m)) f.backset_m = std::max(0.05, f.backset_m + uniform(rng, -0.01, 0.01));
    }
    // A handle or look-alike design comes in several finishes and sizes: any material, sizes
    // within ±15% (so each material is seen on every handle type, and a reflective deadbolt —
    // which leaves a reflective knob's hole — is among the hard negatives).
    f.material = kFinishes[rng() % 4];
    for (auto& [name, value] : f.params) value *= uniform(rng, 0.85, 1.15);
  }
  return s;
}

}  // namespace

scenes::SceneBuild scene_variant(const scenes::SceneSpec& base, int variant, std::uint64_t seed, int* redraws,
                                 int max_draws) {
  if (redraws) *redraws = 0;
  if (variant == 0) return scenes::build_scene(base);
  std::string why;
  for (int draw = 0; draw < std::max(1, max_draws); ++draw) {
    // The first draw is the variant's seed itself (so variants that build are what they were);
    // a redraw's seed is a hash of it and the draw number: deterministic, whatever the threads.
    const std::uint64_t draw_seed = draw == 0 ? seed : hash_of(seed, static_cast<std::uint64_t>(draw), 0x7ed7a3);
    try {
      return scenes::build_scene(draw_variant(base, variant, draw_seed));
    } catch (const InputError& e) {
      why = e.what();
      if (redraws) ++*redraws;
    }
  }
  throw InputError(base.source_file, "variant", std::to_string(variant),
                   fmt::format("no jitter of {} builds in {} draws (last: {})", base.name, std::max(1, max_draws), why));
}

}  // namespace doorsim::scenarios
