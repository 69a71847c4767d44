#pragma once
// Fingerprints of resumable records: a record (a dataset view, a suite view, a shard) is reused
// only when the hash of everything that determined it is the one it was stored with. A
// Fingerprint folds in, in order, labelled parts: file contents, texts and numbers; its hex()
// is what a record stores.
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

namespace doorsim {

/// A hash of text, order-sensitive (the same function file_fingerprint applies to a file's bytes).
std::uint64_t text_fingerprint(std::string_view text);

/// The running program: a hash of its executable's bytes (/proc/self/exe), computed once. A
/// rebuilt doorsim is another program, whatever its version string says.
std::uint64_t program_fingerprint();

class Fingerprint {
 public:
  /// A file's contents, not its path (a missing or unreadable file folds in as 0, which no
  /// readable file, even an empty one, hashes to).
  Fingerprint& file(std::string_view label, const std::filesystem::path& path);
  Fingerprint& text(std::string_view label, std::string_view value);
  Fingerprint& number(std::string_view label, std::uint64_t value);
  std::uint64_t value() const { return h_; }
  /// 16 lower-case hex digits.
  std::string hex() const;

 private:
  std::uint64_t h_ = 0x6a09e667f3bcc908ull;
};

}  // namespace doorsim
