#include "doorsim/core/image_write.h"

#include <opencv2/imgcodecs.hpp>
#include <stdexcept>

#include "doorsim/core/atomic_write.h"

namespace doorsim {

void write_image_atomically(const std::filesystem::path& path, const cv::Mat& image) {
  write_atomically(path, [&](const std::filesystem::path& tmp) {
    if (!cv::imwrite(tmp.string(), image)) throw std::runtime_error("cv::imwrite failed");
  });
}

}  // namespace doorsim
