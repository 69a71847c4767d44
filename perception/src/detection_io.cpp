#include "doorsim/perception/detection_io.h"

#include <algorithm>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <cmath>
#include <fmt/format.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "doorsim/core/atomic_write.h"
#include "doorsim/core/image_write.h"

namespace doorsim::perception {
namespace {

nlohmann::json vec(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }


}  // namespace

nlohmann::json detection_json(const Detection& d, const Eigen::Isometry3d& X_BC) {
  nlohmann::json j;
  j["format"] = "doorsim.candidates/1";
  const Eigen::Quaterniond q(X_BC.linear());
  j["X_BC"] = {{"translation", vec(X_BC.translation())}, {"quaternion_xyzw", {q.x(), q.y(), q.z(), q.w()}}};
  j["organized"] = d.organized;
  j["specular_skipped"] = d.specular_skipped;
  j["notes"] = d.notes;
  j["door_plane"] = {{"found", d.plane.found},
                     {"coefficients_B", {d.plane.coefficients_B[0], d.plane.coefficients_B[1],
                                         d.plane.coefficients_B[2], d.plane.coefficients_B[3]}},
                     {"inlier_voxels", d.plane.inliers}};
  nlohmann::json planes = nlohmann::json::array();
  for (const auto& pl : d.planes) {
    planes.push_back({{"coefficients_B", {pl.coefficients_B[0], pl.coefficients_B[1], pl.coefficients_B[2], pl.coefficients_B[3]}},
                      {"inlier_voxels", pl.inliers}});
  }
  j["planes"] = planes;
  j["times_ms"] = {{"transform_filter", d.times.transform_filter}, {"voxel", d.times.voxel}, {"plane", d.times.plane},
                   {"solid", d.times.solid}, {"specular", d.times.specular}, {"side", d.times.side},
                   {"images", d.times.images}, {"total", d.times.total}};
  nlohmann::json list = nlohmann::json::array();
  for (std::size_t i = 0; i < d.candidates.size(); ++i) {
    const Candidate& c = d.candidates[i];
    nlohmann::json jc = {{"index", i},
                         {"kind", to_string(c.kind)},
                         {"p_BG", vec(c.p_BG)},
                         {"side", to_string(c.side)},
                         {"edge_distance_m", std::isfinite(c.edge_distance_m) ? nlohmann::json(c.edge_distance_m) : nlohmann::json()},
                         {"point_count", c.point_count},
                         {"pixel_count", c.pixel_count},
                         {"glint_px", c.glint_px},
                         {"height_above_plane_m", c.height_above_plane_m},
                         {"extent_m", vec(c.extent_m)},
                         {"top_extent_m", {c.top_extent_m.x(), c.top_extent_m.y()}},
                         {"plane_index", c.plane_index}};
    if (c.shadow_image.empty()) {
      jc["shadow_image"] = nullptr;
    } else {
      jc["shadow_image"] = fmt::format("shadow_{:02d}.png", i);
    }
    if (!c.implausible.empty()) jc["implausible"] = c.implausible;
    if (!c.pixel_box.empty()) {
      jc["pixel_box"] = {c.pixel_box.x, c.pixel_box.y, c.pixel_box.width, c.pixel_box.height};
    } else {
      jc["pixel_box"] = nullptr;
    }
    jc["out_of_envelope"] = c.out_of_envelope.empty() ? nlohmann::json(nullptr) : nlohmann::json(c.out_of_envelope);
    list.push_back(jc);
  }
  j["candidates"] = list;
  return j;
}

cv::Mat overlay_image(const CloudC& cloud, const Detection& d, bool has_colour, const std::vector<CandidateMark>* marks) {
  const int w = static_cast<int>(cloud.width), h = static_cast<int>(cloud.height);
  cv::Mat img(h, w, CV_8UC3, cv::Scalar(0, 0, 0));
  if (has_colour) {
    for (int v = 0; v < h; ++v)
      for (int u = 0; u < w; ++u) {
        const auto& p = cloud.at(u, v);
        img.at<cv::Vec3b>(v, u) = cv::Vec3b(p.b, p.g, p.r);
      }
  } else {
    cv::Mat depth8(h, w, CV_8UC1, cv::Scalar(0)), valid(h, w, CV_8UC1, cv::Scalar(0));
    for (int v = 0; v < h; ++v)
      for (int u = 0; u < w; ++u) {
        const float z = cloud.at(u, v).z;
        if (!std::isfinite(z)) continue;
        depth8.at<unsigned char>(v, u) = static_cast<unsigned char>(std::clamp((z - 0.5) / 3.0, 0.0, 1.0) * 255);
        valid.at<unsigned char>(v, u) = 255;
      }
    cv::applyColorMap(depth8, img, cv::COLORMAP_TURBO);
    img.setTo(cv::Scalar(0, 0, 0), ~valid);
  }
  for (std::size_t i = 0; i < d.candidates.size(); ++i) {
    const Candidate& c = d.candidates[i];
    if (c.pixel_box.empty()) continue;
    const bool marked = marks && i < marks->size();
    const cv::Scalar colour = marked ? (*marks)[i].colour_bgr
                                     : (c.kind == CandidateKind::kSolid ? cv::Scalar(60, 220, 60) : cv::Scalar(0, 150, 255));
    const cv::Rect box = c.pixel_box + cv::Size(6, 6) - cv::Point(3, 3);
    cv::rectangle(img, box, colour, 2);
    const char side = c.side == HandleSide::kLeft ? 'L' : (c.side == HandleSide::kRight ? 'R' : '?');
    const std::string text = fmt::format("#{} {}", i, side) + (marked ? " " + (*marks)[i].text : "");
    // Keep the label inside the image (candidates near the right or top edge).
    int baseline = 0;
    const cv::Size ts = cv::getTextSize(text, cv::FONT_HERSHEY_SIMPLEX, 0.5, 1, &baseline);
    const cv::Point at(std::clamp(box.x, 0, std::max(0, img.cols - ts.width)), std::max(ts.height + 2, box.y - 4));
    cv::putText(img, text, at, cv::FONT_HERSHEY_SIMPLEX, 0.5,
                colour, 1);
  }
  return img;
}

void write_detection(const std::filesystem::path& dir, const CloudC& cloud, const Detection& d,
                     const Eigen::Isometry3d& X_BC, bool has_colour, const nlohmann::json& extra,
                     const std::vector<CandidateMark>* marks) {
  nlohmann::json j = detection_json(d, X_BC);
  for (std::size_t i = 0; i < d.candidates.size(); ++i) {
    const Candidate& c = d.candidates[i];
    if (!c.shadow_image.empty()) write_image_atomically(dir / fmt::format("shadow_{:02d}.png", i), c.shadow_image);
    if (!c.height_image.empty()) {
      write_image_atomically(dir / fmt::format("height_{:02d}.png", i), c.height_image);
      j["candidates"][i]["height_image"] = fmt::format("height_{:02d}.png", i);
    }
    if (!c.hole_image.empty()) {
      write_image_atomically(dir / fmt::format("hole_{:02d}.png", i), c.hole_image);
      j["candidates"][i]["hole_image"] = fmt::format("hole_{:02d}.png", i);
    }
  }
  if (d.organized) {
    write_image_atomically(dir / "overlay.png", overlay_image(cloud, d, has_colour, marks));
    j["overlay_image"] = "overlay.png";
  }
  if (extra.is_object()) j.update(extra);
  write_text_atomically(dir / "candidates.json", j.dump(2) + "\n");
}

}  // namespace doorsim::perception
