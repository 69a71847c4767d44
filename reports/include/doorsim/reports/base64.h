#pragma once
// Inline images for the self-contained HTML reports: base64 and data: URIs.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <opencv2/core.hpp>
#include <string>

namespace doorsim::reports {

/// RFC 4648 base64 (with '=' padding).
std::string base64_encode(const std::uint8_t* data, std::size_t size);
std::string base64_encode(const std::string& bytes);

/// "data:image/png;base64,..." of an image, PNG-encoded in memory.
std::string png_data_uri(const cv::Mat& image);

/// The image file as a PNG data: URI, scaled down to at most `max_width` pixels wide (0: as is);
/// empty when the file is missing or not an image.
std::string image_file_data_uri(const std::filesystem::path& file, int max_width = 0);

}  // namespace doorsim::reports
