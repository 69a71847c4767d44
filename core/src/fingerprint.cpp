#include "doorsim/core/fingerprint.h"

#include <cstdio>
#include <cstring>

#include "doorsim/core/hash.h"

namespace doorsim {

std::uint64_t text_fingerprint(std::string_view text) {
  std::uint64_t h = 0x243F6A8885A308D3ull;
  std::size_t i = 0;
  for (; i + 8 <= text.size(); i += 8) {
    std::uint64_t word;
    std::memcpy(&word, text.data() + i, 8);
    h = mix64(h ^ word);
  }
  if (i < text.size()) {
    std::uint64_t tail = 0;
    std::memcpy(&tail, text.data() + i, text.size() - i);
    h = mix64(h ^ tail);
  }
  return mix64(h ^ text.size());
}

std::uint64_t program_fingerprint() {
  static const std::uint64_t h = file_fingerprint("/proc/self/exe");
  return h;
}

Fingerprint& Fingerprint::file(std::string_view label, const std::filesystem::path& path) {
  h_ = hash_of(h_, text_fingerprint(label), file_fingerprint(path));
  return *this;
}

Fingerprint& Fingerprint::text(std::string_view label, std::string_view value) {
  h_ = hash_of(h_, text_fingerprint(label), text_fingerprint(value));
  return *this;
}

Fingerprint& Fingerprint::number(std::string_view label, std::uint64_t value) {
  h_ = hash_of(h_, text_fingerprint(label), value);
  return *this;
}

std::string Fingerprint::hex() const {
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h_));
  return buf;
}

}  // namespace doorsim
