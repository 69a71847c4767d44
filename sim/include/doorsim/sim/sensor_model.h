#pragma once
// The structured-light depth sensor model: turns an ideal render (depth + geom ids) into what an
// Asus Xtion / Kinect v1 returns — range limits, projector shadows (from a second depth render at
// the projector's pose), specular and grazing dropouts, thin-part dropouts, low-signal dropouts on
// dark surfaces, lateral jitter at depth edges, and axial noise (white, or a spatially correlated
// field) with disparity quantization applied in the disparity domain. Glass is transparent to the
// projector's light: the sensor sees (and the projector lights) the surface behind a pane, from a
// second render with glass hidden; a pane with nothing behind it returns nothing.
//
// Deterministic: every random draw is a hash of (seed, pixel, stream), so the output depends on
// the inputs and the seed only — not on threads or call order.
#include <cstdint>
#include <memory>
#include <opencv2/core.hpp>

#include "doorsim/sim/renderer.h"
#include "doorsim/sim/sensor_profile.h"

namespace doorsim::sim {

/// Why a pixel has no return (values of Frame::dropout, dropout.png).
enum class Dropout : std::uint8_t {
  kReturn = 0,    ///< the pixel has depth
  kNoHit = 1,     ///< the ray hit nothing
  kRange = 2,     ///< outside [min, max] range
  kGrazing = 3,   ///< surface too oblique to the ray
  kThin = 4,      ///< part thinner than min_size_px in the image
  kShadow = 5,    ///< the projector cannot light the point
  kSpecular = 6,  ///< chrome or brushed metal reflected the pattern away
  kEdge = 7,      ///< lost to lateral jitter at a depth edge
  kGlass = 8,     ///< the ray passed through glass and met nothing behind it
  kDark = 9,      ///< a low-albedo surface too far or too oblique for the pattern's signal
};

class CorrelatedField;

struct SensorOutput {
  cv::Mat depth_m;  ///< CV_32FC1, NaN = no return
  cv::Mat dropout;  ///< CV_8UC1 Dropout per pixel
};

/// One per thread: it keeps scratch images between calls (apply is not reentrant).
class SensorModel {
 public:
  explicit SensorModel(SensorProfile profile);
  ~SensorModel();
  SensorModel(SensorModel&&) noexcept;
  SensorModel& operator=(SensorModel&&) noexcept;
  const SensorProfile& profile() const { return profile_; }
  /// True when every effect is off (the output is then the input).
  bool is_ideal() const;

  /// Applies the model to an ideal render seen from X_WC. `renderer` renders the projector's
  /// view when projector shadows are on, and the view through glass when the scene has glass
  /// (it must belong to the same scene).
  SensorOutput apply(const RenderImages& ideal, const Eigen::Isometry3d& X_WC, Renderer& renderer,
                     std::uint64_t seed);

 private:
  SensorProfile profile_;
  std::unique_ptr<CorrelatedField> field_;  // when correlated_noise is on
  cv::Mat noise_;                           // the field of the current call, CV_32FC1
  cv::Mat cos_incidence_, depth_P_, thin_, window_full_, scratch_u8_, scratch_f32_;  // reused between calls
};

/// Cosine of the angle between each pixel's surface normal (analytic, from the primitive it hit)
/// and the camera ray; NaN where nothing was hit. Written into `cos_incidence` (CV_32FC1).
void incidence_cosines(const cv::Mat& depth_m, const cv::Mat& geom_id, const SceneModel& scene,
                       const Eigen::Isometry3d& X_WC, cv::Mat& cos_incidence);

}  // namespace doorsim::sim
