#pragma once
// The scene catalog: named door scenes in scenes/catalog/<name>.yaml, each in a family.
#include <filesystem>
#include <string>
#include <vector>

#include "doorsim/scenes/scene_spec.h"

namespace doorsim::scenes {

std::filesystem::path catalog_dir();
/// Names of every catalog scene, sorted.
std::vector<std::string> catalog_names();
/// Loads a catalog scene by name; an unknown name is an InputError listing where it looked.
SceneSpec load_catalog_scene(const std::string& name);
/// A catalog name, or a path to a spec file (anything ending in .yaml/.yml or containing '/').
SceneSpec resolve_scene(const std::string& name_or_file);

}  // namespace doorsim::scenes
