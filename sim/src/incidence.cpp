// Analytic surface normals of the primitive each pixel hit, and the incidence angle to the ray.
// Single precision: the angle feeds thresholds and noise magnitudes, not geometry.
#include <Eigen/Core>
#include <cmath>
#include <limits>

#include "doorsim/sim/sensor_model.h"

namespace doorsim::sim {
namespace {

struct GeomInCamera {
  Eigen::Matrix3f R_GC;  // camera axes in the geom frame
  Eigen::Vector3f p_GC;  // camera origin in the geom frame
  Eigen::Vector3f size;
  Eigen::Vector3f inv_size2;
  scenes::GeomShape shape = scenes::GeomShape::kBox;
  bool valid = false;
};

// Outward normal (unnormalized) of a round primitive at a point near its surface, in its own frame.
inline Eigen::Vector3f primitive_normal(const GeomInCamera& g, const Eigen::Vector3f& p) {
  const Eigen::Vector3f& s = g.size;
  switch (g.shape) {
    case scenes::GeomShape::kBox:  // handled in closed form by the caller
    case scenes::GeomShape::kSphere: return p;
    case scenes::GeomShape::kEllipsoid: return p.cwiseProduct(g.inv_size2);
    case scenes::GeomShape::kCylinder: {
      const float r = std::sqrt(p.x() * p.x() + p.y() * p.y());
      if (s[1] - std::abs(p.z()) < s[0] - r) return {0, 0, p.z() >= 0 ? 1.0f : -1.0f};
      return {p.x(), p.y(), 0};
    }
    case scenes::GeomShape::kCapsule: {
      const float z = std::clamp(p.z(), -s[1], s[1]);
      return {p.x(), p.y(), p.z() - z};
    }
  }
  return Eigen::Vector3f::UnitX();
}

}  // namespace

void incidence_cosines(const cv::Mat& depth_m, const cv::Mat& geom_id, const SceneModel& scene,
                       const Eigen::Isometry3d& X_WC, cv::Mat& cos_incidence) {
  const auto& k = scene.intrinsics();
  const auto& geoms = scene.build().geoms;
  std::vector<GeomInCamera> g(scene.geom_count());
  for (int id = 0; id < scene.geom_count(); ++id) {
    const int ti = scene.truth_index(id);
    if (ti < 0) continue;
    const Eigen::Isometry3d X_GC = geoms[ti].X_WG.inverse() * X_WC;
    g[id].R_GC = X_GC.linear().cast<float>();
    g[id].p_GC = X_GC.translation().cast<float>();
    g[id].size = geoms[ti].size.cast<float>();
    g[id].inv_size2 = geoms[ti].size.cwiseProduct(geoms[ti].size).cwiseInverse().cast<float>();
    g[id].shape = geoms[ti].shape;
    g[id].valid = true;
  }
  cos_incidence.create(depth_m.size(), CV_32FC1);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float inv_fx = static_cast<float>(1.0 / k.fx), inv_fy = static_cast<float>(1.0 / k.fy);
  for (int v = 0; v < depth_m.rows; ++v) {
    const float* z = depth_m.ptr<float>(v);
    const int* id = geom_id.ptr<int>(v);
    float* out = cos_incidence.ptr<float>(v);
    const float y = (v - static_cast<float>(k.cy)) * inv_fy;
    for (int u = 0; u < depth_m.cols; ++u) {
      if (id[u] < 0 || !g[id[u]].valid || !std::isfinite(z[u])) {
        out[u] = nan;
        continue;
      }
      const GeomInCamera& gc = g[id[u]];
      const Eigen::Vector3f ray_C((u - static_cast<float>(k.cx)) * inv_fx, y, 1.0f);
      const Eigen::Vector3f ray_G = gc.R_GC * ray_C;
      const Eigen::Vector3f p_G = ray_G * z[u] + gc.p_GC;
      if (gc.shape == scenes::GeomShape::kBox) {
        // Most pixels: the normal is the axis of the face pair the point is closest to, so the
        // cosine is that component of the ray over the ray's length.
        const Eigen::Vector3f excess = p_G.cwiseAbs() - gc.size;
        const float along = (excess.x() >= excess.y() && excess.x() >= excess.z()) ? ray_G.x()
                            : (excess.y() >= excess.z())                          ? ray_G.y()
                                                                                  : ray_G.z();
        out[u] = std::min(1.0f, std::abs(along) / std::sqrt(ray_G.squaredNorm()));
        continue;
      }
      const Eigen::Vector3f n_G = primitive_normal(gc, p_G);
      const float denom = std::sqrt(n_G.squaredNorm() * ray_G.squaredNorm());
      out[u] = denom > 0.0f ? std::min(1.0f, std::abs(n_G.dot(ray_G)) / denom) : 1.0f;
    }
  }
}

}  // namespace doorsim::sim
