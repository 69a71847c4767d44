#pragma once
// Atomic output: every file doorsim writes goes to a temporary file in the same folder first and
// is renamed over the target only when complete, so a killed run never leaves a truncated file.
// The temporary file is fsynced before the rename and the folder after it, so what a rename
// published survives a crash or a power cut as well.
#include <filesystem>
#include <functional>
#include <string_view>

namespace doorsim {

/// Calls `write(tmp_path)` to produce the file at a temporary path in the same folder (with the
/// same extension, so extension-driven writers such as cv::imwrite still work), then renames it
/// to `path` (fsync of the file before, of its folder after). Creates missing parent folders. On any failure the temporary file is removed and
/// an InputError is thrown naming `path` (an unwritable output
/// location is bad input).
void write_atomically(const std::filesystem::path& path,
                      const std::function<void(const std::filesystem::path& tmp_path)>& write);

/// fsync of a file's bytes, and of a folder's entries (what makes a rename in it durable); a
/// failure throws std::runtime_error naming the path.
void sync_file(const std::filesystem::path& file);
void sync_directory(const std::filesystem::path& dir);

/// Removes the temporary files (`.tmp-PID-…`) that a killed writer left in `dir`: those whose
/// process no longer runs on this machine. A resumed run calls it on the folders it writes to.
/// Returns how many it removed; a missing folder is none.
int remove_orphan_temporaries(const std::filesystem::path& dir);

/// Writes `text` to `path` atomically.
void write_text_atomically(const std::filesystem::path& path, std::string_view text);

}  // namespace doorsim
