#pragma once
// Counter-based randomness: the splitmix64 finalizer. Every random draw in doorsim is a pure
// function of a seed and counters (pixel, view, scene…), so results do not depend on threads or
// the order work is done in.
#include <cstdint>
#include <filesystem>

namespace doorsim {

constexpr std::uint64_t mix64(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

/// A hash of several counters, order-sensitive.
constexpr std::uint64_t hash_of(std::uint64_t a, std::uint64_t b, std::uint64_t c = 0, std::uint64_t d = 0) {
  return mix64(mix64(mix64(mix64(a) ^ b) ^ c) ^ d);
}

/// A hash of a file's bytes (0 for a file that cannot be read): what identifies a model file or
/// the running program, so results made with another one are never taken for this one's.
std::uint64_t file_fingerprint(const std::filesystem::path& file);

}  // namespace doorsim
