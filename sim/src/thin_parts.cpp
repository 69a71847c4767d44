#include "thin_parts.h"

#include <algorithm>
#include <vector>

#include <opencv2/imgproc.hpp>

namespace doorsim::sim {

void thin_parts(const cv::Mat& geom_id, int k, cv::Mat& full, cv::Mat& thin) {
  const int rows = geom_id.rows, cols = geom_id.cols;
  // across[c]: row r's window [c, c+k) lies on one geom (id ≥ 0); down[c]: how many rows from r
  // downward have that window on the same geom as row r's pixel c (counted bottom-up).
  std::vector<int> run(cols + 1), down(cols, 0);
  std::vector<unsigned char> across(cols), across_below(cols, 0);
  full.create(rows, cols, CV_8UC1);
  for (int r = rows - 1; r >= 0; --r) {
    const int* id = geom_id.ptr<int>(r);
    const int* id_below = r + 1 < rows ? geom_id.ptr<int>(r + 1) : nullptr;
    run[cols] = 0;
    for (int c = cols - 1; c >= 0; --c) run[c] = c + 1 < cols && id[c + 1] == id[c] ? run[c + 1] + 1 : 1;
    unsigned char* f = full.ptr<unsigned char>(r);
    for (int c = 0; c < cols; ++c) {
      across[c] = id[c] >= 0 && run[c] >= k;
      const bool continues = across[c] && id_below && across_below[c] && id_below[c] == id[c];
      down[c] = across[c] ? (continues ? down[c] + 1 : 1) : 0;
      f[c] = down[c] >= k;
    }
    std::swap(across, across_below);
  }
  // Kept: inside some whole window, i.e. some whole window's top-left corner lies within k−1
  // pixels up and left: a dilation by a k×k square anchored at its bottom-right corner.
  cv::Mat kept;
  cv::dilate(full, kept, cv::Mat::ones(k, k, CV_8UC1), cv::Point(k - 1, k - 1), 1, cv::BORDER_CONSTANT,
             cv::Scalar(0));
  thin.create(rows, cols, CV_8UC1);
  for (int r = 0; r < rows; ++r) {
    const int* id = geom_id.ptr<int>(r);
    const unsigned char* kp = kept.ptr<unsigned char>(r);
    unsigned char* t = thin.ptr<unsigned char>(r);
    for (int c = 0; c < cols; ++c) t[c] = id[c] >= 0 && !kp[c];
  }
}

}  // namespace doorsim::sim
