#include "doorsim/reports/base64.h"

#include <boost/archive/iterators/base64_from_binary.hpp>
#include <boost/archive/iterators/transform_width.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

namespace doorsim::reports {

std::string base64_encode(const std::uint8_t* data, std::size_t size) {
  // Boost.Serialization's iterators: 8-bit bytes regrouped into 6-bit values, each mapped to the
  // base64 alphabet; they leave the padding to the caller.
  using namespace boost::archive::iterators;
  using Encoder = base64_from_binary<transform_width<const std::uint8_t*, 6, 8>>;
  std::string out(Encoder(data), Encoder(data + size));
  out.append((3 - size % 3) % 3, '=');
  return out;
}

std::string base64_encode(const std::string& bytes) {
  return base64_encode(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
}

std::string png_data_uri(const cv::Mat& image) {
  std::vector<std::uint8_t> png;
  if (image.empty() || !cv::imencode(".png", image, png)) return "";
  return "data:image/png;base64," + base64_encode(png.data(), png.size());
}

std::string image_file_data_uri(const std::filesystem::path& file, int max_width) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec)) return "";
  cv::Mat image = cv::imread(file.string(), cv::IMREAD_UNCHANGED);
  if (image.empty()) return "";
  if (max_width > 0 && image.cols > max_width) {
    cv::Mat small;
    cv::resize(image, small, cv::Size(max_width, image.rows * max_width / image.cols), 0, 0, cv::INTER_AREA);
    image = small;
  }
  return png_data_uri(image);
}

}  // namespace doorsim::reports
