#pragma once
// The inputs a fuzz target found and the corpus keeps (`finding-*`), for tests that replay them.
#include <algorithm>
#include <filesystem>
#include <vector>

namespace doorsim::testing {

/// The `finding-*` files of `corpus` (tests/fuzz/corpus/NAME), in name order.
inline std::vector<std::filesystem::path> fuzz_findings(const std::filesystem::path& corpus) {
  std::vector<std::filesystem::path> found;
  for (const auto& entry : std::filesystem::directory_iterator(corpus))
    if (entry.path().filename().string().rfind("finding-", 0) == 0) found.push_back(entry.path());
  std::sort(found.begin(), found.end());
  return found;
}

}  // namespace doorsim::testing
