#pragma once
// Where doorsim's shipped data lives (robot_model/reem.urdf, scenes/catalog/, sim/profiles/):
// the DOORSIM_DATA_DIR environment variable if set, else the source tree it was built from.
#include <filesystem>

namespace doorsim {

std::filesystem::path data_dir();

}  // namespace doorsim
