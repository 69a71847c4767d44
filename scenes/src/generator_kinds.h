#pragma once
// Which fixture kinds the generator draws in which role, from their semantic class's label value
// (semantic_class.h): 10–19 handles, 20–39 look-alikes mounted on doors and walls, 40 and up
// clutter (furniture and objects). New kinds join the design space by their class alone.
#include <vector>

#include "doorsim/scenes/fixture_kinds.h"

namespace doorsim::scenes {

enum class KindRole { kHandle, kLookAlike, kClutter };

inline KindRole role_of(const FixtureKind& k) {
  if (is_handle(k.cls)) return KindRole::kHandle;
  return is_clutter(k.cls) ? KindRole::kClutter : KindRole::kLookAlike;
}

/// Every kind of the role, in fixture_kinds() order.
inline std::vector<const FixtureKind*> kinds_of_role(KindRole role) {
  std::vector<const FixtureKind*> out;
  for (const FixtureKind& k : fixture_kinds())
    if (role_of(k) == role) out.push_back(&k);
  return out;
}

}  // namespace doorsim::scenes
