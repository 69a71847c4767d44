#pragma once
// Writing an image file atomically (see atomic_write.h); the format follows the extension.
#include <filesystem>
#include <opencv2/core.hpp>

namespace doorsim {

/// cv::imwrite to a temporary file in the same folder, then rename; failure is an InputError
/// naming the file.
void write_image_atomically(const std::filesystem::path& path, const cv::Mat& image);

}  // namespace doorsim
