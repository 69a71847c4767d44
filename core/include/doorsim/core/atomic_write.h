#pragma once
// Atomic output: every file doorsim writes goes to a temporary file in the same folder first and
// is renamed over the target only when complete, so a killed run never leaves a truncated file.
#include <filesystem>
#include <functional>
#include <string_view>

namespace doorsim {

/// Calls `write(tmp_path)` to produce the file at a temporary path in the same folder (with the
/// same extension, so extension-driven writers such as cv::imwrite still work), then renames it
/// to `path`. Creates missing parent folders. On any failure the temporary file is removed and
/// an InputError is thrown naming `path` (an unwritable output
/// location is bad input).
void write_atomically(const std::filesystem::path& path,
                      const std::function<void(const std::filesystem::path& tmp_path)>& write);

/// Writes `text` to `path` atomically.
void write_text_atomically(const std::filesystem::path& path, std::string_view text);

}  // namespace doorsim
