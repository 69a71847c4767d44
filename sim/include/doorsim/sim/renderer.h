#pragma once
// Headless rendering of a compiled scene through OSMesa + MuJoCo.
//
// Each Renderer owns one OSMesa context, one mjvScene/mjrContext and one mjData; the mjModel is
// shared read-only. A Renderer must be used by one thread at a time, and several may run at once
// in different threads (it makes its context current on the calling thread at every call).
#include <Eigen/Geometry>
#include <memory>
#include <opencv2/core.hpp>

#include "doorsim/sim/scene_model.h"

namespace doorsim::sim {

/// Images of one view, all width×height of the scene's intrinsics, registered pixel to pixel
/// (row 0 is the top of the image, as the camera sees it).
struct RenderImages {
  /// CV_32FC1: depth along the optical axis (z of C), m. NaN where the ray hit nothing before
  /// the far plane.
  cv::Mat depth_m;
  /// CV_32SC1: MuJoCo geom id seen at each pixel, -1 where nothing was hit.
  cv::Mat geom_id;
  /// CV_8UC3, BGR (OpenCV's order): the lit colour image; empty unless asked for.
  cv::Mat bgr;
};

struct RenderClipping {
  double near_m = 0.05;  ///< nothing closer than this is drawn
  double far_m = 20.0;   ///< nor farther
};

class Renderer {
 public:
  /// Creates the OpenGL context. Failure (no OSMesa, buffer too small) throws std::runtime_error.
  explicit Renderer(std::shared_ptr<const SceneModel> scene, RenderClipping clipping = {});
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  /// Renders depth and geom ids (one unlit segmentation pass), plus a lit colour pass without
  /// shadows or reflections when `with_rgb`. X_WC is the optical frame (z forward, x right,
  /// y down) in the world. With `see_through_glass`, geoms of Material::kGlass are left out of
  /// the scene (what the structured-light sensor sees: its projector's light passes through).
  RenderImages render(const Eigen::Isometry3d& X_WC, bool with_rgb, bool see_through_glass = false);

  /// Depth only, for the projector's view: the same focal length, but `margin_px` wider on each
  /// side (width + 2·margin_px columns, principal point cx + margin_px), so a projector offset
  /// from the camera still covers the whole camera image. margin_px ≤ kProjectorMarginPx.
  void render_depth(const Eigen::Isometry3d& X_WC, int margin_px, cv::Mat& depth_m, bool see_through_glass = false);
  /// The same in two halves, so the CPU can work while the rasterizer's threads draw: start()
  /// submits the drawing and returns; finish() waits for it and reads the depth back. Nothing else
  /// may render with this Renderer in between.
  void start_depth(const Eigen::Isometry3d& X_WC, int margin_px, bool see_through_glass = false);
  void finish_depth(cv::Mat& depth_m);

  /// Extra offscreen-buffer columns on each side reserved for render_depth: 96 px covers the
  /// projector-camera shift f·b/z (87 px at the sensor's 0.5 m minimum range).
  static constexpr int kProjectorMarginPx = 96;

  const SceneModel& scene() const { return *scene_; }

 private:
  struct Impl;
  std::shared_ptr<const SceneModel> scene_;
  std::unique_ptr<Impl> impl_;
};

}  // namespace doorsim::sim
