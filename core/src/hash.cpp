#include "doorsim/core/hash.h"

#include <cstring>
#include <fstream>
#include <vector>

namespace doorsim {

std::uint64_t file_fingerprint(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) return 0;
  std::uint64_t h = 0x243F6A8885A308D3ull, length = 0;
  std::vector<char> buf(1 << 20);
  while (in) {
    in.read(buf.data(), static_cast<std::streamsize>(buf.size()));
    const std::size_t n = static_cast<std::size_t>(in.gcount());
    length += n;
    std::size_t i = 0;
    for (; i + 8 <= n; i += 8) {
      std::uint64_t word;
      std::memcpy(&word, buf.data() + i, 8);
      h = mix64(h ^ word);
    }
    std::uint64_t tail = 0;
    std::memcpy(&tail, buf.data() + i, n - i);
    if (n > i) h = mix64(h ^ tail);
  }
  return mix64(h ^ length);
}

}  // namespace doorsim
