#pragma once
// The text of a model or ensemble file (cv::FileStorage YAML, plain or gzipped), checked to be
// YAML before OpenCV parses it. OpenCV 4.6's own YAML reader loops forever on some malformed
// indentation (`%YAML:1.0\n   -{e:0}\n-\n`, found by tests/fuzz/model_file) and lets
// std::length_error out on others; yaml-cpp rejects most of those inputs with a message, and the
// text must be one document whose root map starts at column 0 (what OpenCV writes; a root that
// ends at a line further left is what makes OpenCV's parser spin), so a damaged file is an
// InputError instead of a hang. Open the result with FileStorage::READ | MEMORY.
#include <filesystem>
#include <string>

namespace doorsim::ensemble {

/// The file's text (gunzipped when it is gzip data); an unreadable file, bad gzip data or text
/// that is not YAML is an InputError naming the file (`what`: "model", "ensemble").
std::string read_storage_text(const std::filesystem::path& file, const std::string& what);

}  // namespace doorsim::ensemble
