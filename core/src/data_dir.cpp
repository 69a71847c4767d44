#include "doorsim/core/data_dir.h"

#include <cstdlib>

namespace doorsim {

std::filesystem::path data_dir() {
  if (const char* env = std::getenv("DOORSIM_DATA_DIR"); env != nullptr && *env != '\0') {
    return std::filesystem::path(env);
  }
  return std::filesystem::path(DOORSIM_DATA_DIR);
}

}  // namespace doorsim
