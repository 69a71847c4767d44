#pragma once
// A file's bytes, for tests that compare outputs exactly.
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace doorsim::testing {

inline std::string file_bytes(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace doorsim::testing
