#include "doorsim/scenes/catalog.h"

#include <algorithm>

#include "doorsim/core/data_dir.h"
#include "doorsim/core/input_error.h"

namespace doorsim::scenes {

std::filesystem::path catalog_dir() { return data_dir() / "scenes" / "catalog"; }

std::vector<std::string> catalog_names() {
  std::vector<std::string> names;
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(catalog_dir(), ec)) {
    if (entry.path().extension() == ".yaml") names.push_back(entry.path().stem().string());
  }
  if (ec) throw InputError(catalog_dir().string(), "", "", "cannot read the scene catalog: " + ec.message());
  std::sort(names.begin(), names.end());
  return names;
}

SceneSpec load_catalog_scene(const std::string& name) {
  const auto file = catalog_dir() / (name + ".yaml");
  std::error_code ec;  // a name too long for a file name is no such scene, not a filesystem_error
  if (name.empty() || name.find('/') != std::string::npos || !std::filesystem::exists(file, ec)) {
    throw InputError(catalog_dir().string(), "scene", "'" + name + "'",
                     "no such catalog scene (see `doorsim scenes list`)");
  }
  SceneSpec spec = load_scene_spec(file);
  if (spec.name != name) {
    throw InputError(file.string(), "name", "'" + spec.name + "'", "catalog scene name must match its file name");
  }
  return spec;
}

SceneSpec resolve_scene(const std::string& name_or_file) {
  const std::filesystem::path p(name_or_file);
  const bool looks_like_file = p.extension() == ".yaml" || p.extension() == ".yml" ||
                               name_or_file.find('/') != std::string::npos;
  if (looks_like_file) return load_scene_spec(p);
  return load_catalog_scene(name_or_file);
}

}  // namespace doorsim::scenes
