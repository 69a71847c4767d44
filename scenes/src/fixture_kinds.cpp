// The fixture library's registry: every family of shape in fixtures/ appends its kinds, each
// with its own geometry builder, so adding a kind touches only its family's file.
#include "doorsim/scenes/fixture_kinds.h"

#include "fixtures/primitives.h"

namespace doorsim::scenes {
namespace {

std::vector<FixtureKind> make_kinds() {
  std::vector<FixtureKind> k;
  fixtures::append_handle_kinds(k);
  fixtures::append_look_alike_kinds(k);
  fixtures::append_clutter_kinds(k);
  return k;
}

}  // namespace

const std::vector<FixtureKind>& fixture_kinds() {
  static const std::vector<FixtureKind> kinds = make_kinds();
  return kinds;
}

const FixtureKind* find_fixture_kind(const std::string& name) {
  for (const auto& k : fixture_kinds()) {
    if (k.name == name) return &k;
  }
  return nullptr;
}

bool is_handle_kind(const std::string& kind) {
  const FixtureKind* k = find_fixture_kind(kind);
  return k != nullptr && is_handle(k->cls);
}

FixtureGeometry build_fixture_geometry(const FixtureSpec& f, double door_width_m) {
  const FixtureKind* k = find_fixture_kind(f.kind);
  if (k == nullptr || k->build == nullptr) return {};
  return k->build(f, door_width_m);
}

Eigen::Vector4d default_rgba(Material material) {
  switch (material) {
    case Material::kMatte: return {0.12, 0.12, 0.12, 1.0};
    case Material::kPainted: return {0.92, 0.92, 0.90, 1.0};
    case Material::kBrushed: return {0.62, 0.62, 0.60, 1.0};
    case Material::kChrome: return {0.85, 0.86, 0.88, 1.0};
  }
  return {0.5, 0.5, 0.5, 1.0};
}

}  // namespace doorsim::scenes
