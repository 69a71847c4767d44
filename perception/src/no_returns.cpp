// The pixels without returns of a view and their 8-connected regions: the input of the specular
// stage (holes) and of the reflective patches, computed once per view.
#include <opencv2/imgproc.hpp>

#include "doorsim/perception/stages.h"

namespace doorsim::perception {

NoReturns no_returns(const ImageView& view, const DetectorParams& params) {
  NoReturns r;
  const int w = static_cast<int>(view.cloud_C->width), h = static_cast<int>(view.cloud_C->height);
  r.mask = cv::Mat(h, w, CV_8UC1, cv::Scalar(0));
  for (int v = 0; v < h; ++v) {
    unsigned char* row = r.mask.ptr<unsigned char>(v);
    for (int u = 0; u < w; ++u) row[u] = view.valid(u, v) ? 0 : 255;
  }
  if (params.speckle_open_px > 1) {
    const int k = params.speckle_open_px;
    cv::morphologyEx(r.mask, r.mask, cv::MORPH_OPEN, cv::getStructuringElement(cv::MORPH_RECT, {k, k}));
  }
  cv::Mat centroids;
  r.count = cv::connectedComponentsWithStats(r.mask, r.labels, r.stats, centroids, 8, CV_32S);
  return r;
}

}  // namespace doorsim::perception
