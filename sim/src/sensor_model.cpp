#include "doorsim/sim/sensor_model.h"

#include <cmath>
#include <limits>

#include "axial_noise.h"
#include "correlated_field.h"
#include "thin_parts.h"

#include "doorsim/core/hash.h"

namespace doorsim::sim {
namespace {

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
constexpr unsigned char kOk = static_cast<unsigned char>(Dropout::kReturn);

struct PixelRandom {
  std::uint64_t seed;
  // Streams: one per effect, so switching one effect off leaves the others' draws unchanged.
  enum Stream : std::uint64_t { kSpecular = 1, kLateral = 2, kAxial = 3, kCorrelated = 4, kDark = 5 };
  // splitmix64 over the pixel index, from a per-(seed, stream) starting key.
  std::uint64_t bits(std::uint64_t pixel, std::uint64_t stream) const {
    return mix64(mix64(seed ^ (stream * 0xD1B54A32D192ED03ull)) + pixel * 0x9E3779B97F4A7C15ull);
  }
  double uniform(std::uint64_t pixel, Stream s) const {
    return static_cast<double>(bits(pixel, s) >> 11) * 0x1.0p-53;
  }
  // Two independent standard normals from one 64-bit draw, by inverse-CDF table lookup (16 bits
  // each: the normal quantized to 65,536 equiprobable levels, tails to ±4.3σ).
  std::pair<float, float> normals(std::uint64_t pixel, Stream s) const {
    const std::uint64_t b = bits(pixel, s);
    const auto& table = normal_quantiles();
    return {table[b >> 48], table[(b >> 16) & 0xffff]};
  }

  // Four standard normals from one 64-bit draw (its four 16-bit quarters: splitmix64's output
  // bits are all well mixed), for the correlated field's white noise.
  void normals4(std::uint64_t counter, Stream s, float* out) const {
    const std::uint64_t b = bits(counter, s);
    const float* table = normal_quantiles().data();
    out[0] = table[b >> 48];
    out[1] = table[(b >> 32) & 0xffff];
    out[2] = table[(b >> 16) & 0xffff];
    out[3] = table[b & 0xffff];
  }

  static const std::vector<float>& normal_quantiles() {
    static const std::vector<float> table = [] {
      // Φ⁻¹((i + ½) / 2¹⁶) by Newton's method on Φ(x) = erfc(−x/√2)/2.
      std::vector<float> t(1 << 16);
      for (std::size_t i = 0; i < t.size(); ++i) {
        const double p = (static_cast<double>(i) + 0.5) / t.size();
        double x = 0.0;
        for (int it = 0; it < 60; ++it) {
          const double cdf = 0.5 * std::erfc(-x / std::sqrt(2.0));
          const double pdf = std::exp(-0.5 * x * x) / std::sqrt(2.0 * M_PI);
          const double step = (cdf - p) / std::max(pdf, 1e-300);
          x -= std::clamp(step, -1.0, 1.0);
          if (std::abs(step) < 1e-12) break;
        }
        t[i] = static_cast<float>(x);
      }
      return t;
    }();
    return table;
  }
};

// Round half up without a libm call (x86-64's baseline has no inline roundsd); |x| < 2^20.
inline int round_to_int(double x) { return static_cast<int>(x + 1048576.5) - 1048576; }

double angle_of(float cos_theta) { return std::acos(std::clamp(static_cast<double>(cos_theta), 0.0, 1.0)); }

}  // namespace

SensorModel::SensorModel(SensorProfile profile) : profile_(std::move(profile)) {
  if (profile_.axial_noise && profile_.correlated_noise) {
    field_ = std::make_unique<CorrelatedField>(RecursiveFilter1D{profile_.row_pole, profile_.row_passes},
                                               RecursiveFilter1D{profile_.col_pole, profile_.col_passes});
  }
}
SensorModel::~SensorModel() = default;
SensorModel::SensorModel(SensorModel&&) noexcept = default;
SensorModel& SensorModel::operator=(SensorModel&&) noexcept = default;

bool SensorModel::is_ideal() const {
  const SensorProfile& p = profile_;
  // Glass is not an effect that can be switched off: it is what the sensor sees through.
  return !(p.range || p.projector_shadow || p.stereo || p.specular || p.grazing || p.thin || p.axial_noise ||
           p.lateral_noise || p.quantization || p.dark);
}

SensorOutput SensorModel::apply(const RenderImages& first_hit, const Eigen::Isometry3d& X_WC, Renderer& renderer,
                                std::uint64_t seed) {
  const SensorProfile& p = profile_;
  const SceneModel& scene = renderer.scene();
  const auto& k = scene.intrinsics();
  const int rows = first_hit.depth_m.rows, cols = first_hit.depth_m.cols;
  const PixelRandom rnd{mix64(seed)};
  SensorOutput out;

  // Material per geom id, looked up once.
  std::vector<scenes::Material> material(scene.geom_count());
  bool glass = false;
  for (int id = 0; id < scene.geom_count(); ++id) {
    material[id] = scene.geom_material(id);
    glass = glass || material[id] == scenes::Material::kGlass;
  }
  // 0. Glass: the projector's light passes through a pane and the camera sees the pattern on
  //    what is behind it, so the sensor model works on a render with glass hidden (and the
  //    projector's render hides it too). A pane with nothing behind returns nothing (kGlass).
  RenderImages through;
  if (glass) through = renderer.render(X_WC, false, /*see_through_glass=*/true);
  const RenderImages& ideal = glass ? through : first_hit;
  // The second viewpoint: the projector (structured light) or the right imager (stereo), both at
  // +baseline along x of C. The projector lights a wider field than the camera sees (its render
  // has a margin each side); the right imager sees exactly the left one's field, so a point
  // outside it (the image's left band) has no match. Its depth render (for 3. below) is drawn by
  // the rasterizer's threads while this thread computes what does not need it: incidence, thin
  // parts, the correlated noise field.
  const int margin = Renderer::kProjectorMarginPx;
  const bool second_view = p.projector_shadow || p.stereo;
  if (second_view) {
    Eigen::Isometry3d X_CP = Eigen::Isometry3d::Identity();
    X_CP.translation().x() = p.baseline_m;
    renderer.start_depth(X_WC * X_CP, margin, /*see_through_glass=*/glass);
  }
  incidence_cosines(ideal.depth_m, ideal.geom_id, scene, X_WC, cos_incidence_);
  out.dropout.create(rows, cols, CV_8UC1);
  const float cos_grazing = static_cast<float>(std::cos(p.max_incidence_rad));
  const float cos_chrome = static_cast<float>(std::cos(p.chrome_cone_rad));

  // 1–4 in one pass over the pixels, the first reason that applies winning:
  //  1. geometric dropouts on the ideal surface: nothing hit, out of range, grazing incidence;
  //  2. parts too thin to carry the projected pattern;
  //  3. projector shadow: a point returns only if the projector, at +baseline along x of C,
  //     sees it — a visibility test against the projector's own depth render;
  //  4. specular surfaces: chrome returns only near the mirror direction (the projector sits
  //     next to the camera, so that is where the normal faces the ray); brushed metal drops out
  //     with a probability growing with the angle.
  const bool thin = p.thin && p.min_size_px > 1;
  if (thin) thin_parts(ideal.geom_id, p.min_size_px, window_full_, thin_);
  if (field_) {
    // The correlated field: white normals per pixel of its padded grid from the hash (four per
    // draw), filtered; independent of which pixels return, so dropouts never move the noise.
    field_->generate(rows, cols, [&rnd](std::uint64_t i, float* out) { rnd.normals4(i, PixelRandom::kCorrelated, out); },
                     noise_);
  }
  if (second_view) renderer.finish_depth(depth_P_);
  const double fb_shadow = k.fx * p.baseline_m;
  const double tan80 = std::tan(80.0 * M_PI / 180.0);
  out.depth_m.create(rows, cols, CV_32FC1);
  for (int v = 0; v < rows; ++v) {
    const float* z = ideal.depth_m.ptr<float>(v);
    const float* c = cos_incidence_.ptr<float>(v);
    const int* id = ideal.geom_id.ptr<int>(v);
    const unsigned char* t = thin ? thin_.ptr<unsigned char>(v) : nullptr;
    const float* zP_row = second_view ? depth_P_.ptr<float>(v) : nullptr;
    const int lo_P = p.stereo ? margin : 0, hi_P = p.stereo ? margin + cols : depth_P_.cols;
    const int* first_id = first_hit.geom_id.ptr<int>(v);
    unsigned char* d = out.dropout.ptr<unsigned char>(v);
    float* o = out.depth_m.ptr<float>(v);
    for (int u = 0; u < cols; ++u) {
      Dropout why = Dropout::kReturn;
      if (!std::isfinite(z[u]) || !std::isfinite(c[u])) {
        why = glass && first_id[u] >= 0 && material[first_id[u]] == scenes::Material::kGlass ? Dropout::kGlass
                                                                                            : Dropout::kNoHit;
      } else if (p.range && (z[u] < p.min_range_m || z[u] > p.max_range_m)) {
        why = Dropout::kRange;
      } else if (p.grazing && c[u] < cos_grazing) {
        why = Dropout::kGrazing;
      } else if (thin && t[u]) {
        why = Dropout::kThin;
      } else {
        if (second_view) {
          // Same orientation, so the point's depth is the same in P; only x shifts.
          const int iu = round_to_int(u + margin - fb_shadow / z[u]);
          bool lit = iu >= lo_P && iu < hi_P && std::isfinite(zP_row[iu]);
          if (lit && z[u] > zP_row[iu] + 0.003f) {
            // Beyond depth-buffer rounding: allow the surface's depth change over one pixel.
            const double cc = std::max<double>(c[u], 1e-6);
            const double slope = std::min(std::sqrt(std::max(0.0, 1.0 - cc * cc)) / cc, tan80);
            lit = z[u] <= zP_row[iu] + 0.003 + z[u] * slope / k.fx;
          }
          if (!lit) why = Dropout::kShadow;
        }
        if (why == Dropout::kReturn && p.specular) {
          const scenes::Material m = material[id[u]];
          if (m == scenes::Material::kChrome) {
            if (c[u] < cos_chrome) why = Dropout::kSpecular;
          } else if (m == scenes::Material::kBrushed) {
            const double tt = angle_of(c[u]) / (M_PI / 2);
            const double prob = p.brushed_dropout_at_0 + (p.brushed_dropout_at_90 - p.brushed_dropout_at_0) * tt * tt;
            if (rnd.uniform(static_cast<std::uint64_t>(v) * cols + u, PixelRandom::kSpecular) < prob) {
              why = Dropout::kSpecular;
            }
          }
        }
        if (why == Dropout::kReturn && p.dark && material[id[u]] == scenes::Material::kDark) {
          // The pattern's signal on a Lambertian surface: albedo·cosθ/z². Returns fray between
          // ½ and 1½ × the threshold rather than stopping at a sharp line.
          const double signal = p.dark_albedo * c[u] / (static_cast<double>(z[u]) * z[u]);
          const double u01 = rnd.uniform(static_cast<std::uint64_t>(v) * cols + u, PixelRandom::kDark);
          if (signal < p.min_signal * (0.5 + u01)) why = Dropout::kDark;
        }
      }
      d[u] = static_cast<unsigned char>(why);
      o[u] = why == Dropout::kReturn ? z[u] : kNaN;
    }
  }

  // 5. Lateral noise: near depth edges (a jump between 4-neighbours, or return next to no
  //    return) each pixel takes the depth seen σL(θ) pixels away, so edges wander and fray.
  if (p.lateral_noise) {
    cv::Mat& edge = scratch_u8_;
    edge.create(rows, cols, CV_8UC1);
    edge.setTo(0);
    const float jump = static_cast<float>(p.edge_jump_m);
    auto differs = [jump](float a, float b) {
      const bool fa = std::isfinite(a), fb = std::isfinite(b);
      return fa != fb || (fa && std::abs(a - b) > jump);
    };
    for (int v = 0; v < rows; ++v) {
      const float* row = out.depth_m.ptr<float>(v);
      const float* below = v + 1 < rows ? out.depth_m.ptr<float>(v + 1) : nullptr;
      for (int u = 0; u < cols; ++u) {
        const bool e = (u + 1 < cols && differs(row[u], row[u + 1])) || (below && differs(row[u], below[u]));
        if (!e) continue;
        // Mark both sides of the step, and one more pixel around it.
        for (int vv = std::max(0, v - 1); vv <= std::min(rows - 1, v + 2); ++vv) {
          unsigned char* er = edge.ptr<unsigned char>(vv);
          for (int uu = std::max(0, u - 1); uu <= std::min(cols - 1, u + 2); ++uu) er[uu] = 1;
        }
      }
    }
    out.depth_m.copyTo(scratch_f32_);  // the pre-jitter depth to sample from
    const cv::Mat& before = scratch_f32_;
    for (int v = 0; v < rows; ++v) {
      const unsigned char* er = edge.ptr<unsigned char>(v);
      const float* c = cos_incidence_.ptr<float>(v);
      unsigned char* d = out.dropout.ptr<unsigned char>(v);
      float* o = out.depth_m.ptr<float>(v);
      for (int u = 0; u < cols; ++u) {
        if (!er[u] || d[u] == static_cast<unsigned char>(Dropout::kNoHit) ||
            d[u] == static_cast<unsigned char>(Dropout::kGlass)) {
          continue;
        }
        const double sigma = p.sigma_lateral_px(std::isfinite(c[u]) ? angle_of(c[u]) : 0.0);
        const auto [nu, nv] = rnd.normals(static_cast<std::uint64_t>(v) * cols + u, PixelRandom::kLateral);
        const int su = std::clamp(u + round_to_int(nu * sigma), 0, cols - 1);
        const int sv = std::clamp(v + round_to_int(nv * sigma), 0, rows - 1);
        const float src = before.ptr<float>(sv)[su];
        if (std::isfinite(o[u]) && !std::isfinite(src)) {
          d[u] = static_cast<unsigned char>(Dropout::kEdge);
        } else if (!std::isfinite(o[u]) && std::isfinite(src)) {
          d[u] = kOk;
        }
        o[u] = src;
      }
    }
  }

  // 6. Axial noise and disparity quantization, in the disparity domain d = f·b/z. The noise is
  //    sized so that noise and quantization together have the published σz (Sheppard's
  //    correction: quantization adds Δz²/12 of variance).
  if (p.axial_noise || p.quantization) {
    // Stereo: the disparity of the sensor's own image (its focal length), not the render's.
    const AxialNoise axial(p, p.disparity_focal_px(k.fx));
    std::vector<float> unit(p.axial_noise ? cols : 0), sigma_m(cols);
    for (int v = 0; v < rows; ++v) {
      const float* row_unit = nullptr;
      if (p.axial_noise && field_) {
        row_unit = noise_.ptr<float>(v);
      } else if (p.axial_noise) {
        for (int u = 0; u < cols; ++u) {
          unit[u] = rnd.normals(static_cast<std::uint64_t>(v) * cols + u, PixelRandom::kAxial).first;
        }
        row_unit = unit.data();
      }
      axial.apply_row(out.depth_m.ptr<float>(v), out.dropout.ptr<unsigned char>(v), cos_incidence_.ptr<float>(v),
                      row_unit, sigma_m.data(), cols);
    }
  }
  return out;
}

}  // namespace doorsim::sim
