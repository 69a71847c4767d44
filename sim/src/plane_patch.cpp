#include "doorsim/sim/plane_patch.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include "doorsim/core/input_error.h"

namespace doorsim::sim {

const std::vector<int>& standard_lags_px() {
  static const std::vector<int> lags = {1, 2, 3, 5, 8};
  return lags;
}

double autocorrelation(const cv::Mat& values, int du, int dv) {
  cv::Mat x;
  values.convertTo(x, CV_64FC1);
  double sum = 0.0;
  int n = 0;
  for (int v = 0; v < x.rows; ++v)
    for (int u = 0; u < x.cols; ++u)
      if (std::isfinite(x.at<double>(v, u))) sum += x.at<double>(v, u), ++n;
  if (n < 2) return std::numeric_limits<double>::quiet_NaN();
  const double mean = sum / n;
  double s0 = 0.0, sk = 0.0;
  int pairs = 0;
  for (int v = 0; v < x.rows; ++v) {
    const double* r = x.ptr<double>(v);
    const double* r2 = v + dv < x.rows ? x.ptr<double>(v + dv) : nullptr;
    for (int u = 0; u < x.cols; ++u) {
      if (!std::isfinite(r[u])) continue;
      s0 += (r[u] - mean) * (r[u] - mean);
      if (r2 != nullptr && u + du < x.cols && std::isfinite(r2[u + du])) {
        sk += (r[u] - mean) * (r2[u + du] - mean);
        ++pairs;
      }
    }
  }
  if (pairs == 0 || s0 <= 0.0) return std::numeric_limits<double>::quiet_NaN();
  return (sk / pairs) / (s0 / n);
}

PlanePatch measure_plane_patch(const cv::Mat& depth_m, const robot_model::CameraIntrinsics& k, const PixelBox& box,
                               const std::vector<int>& lags_px) {
  const std::string where = "box " + std::to_string(box.u0) + " " + std::to_string(box.v0) + " " +
                            std::to_string(box.u1) + " " + std::to_string(box.v1);
  if (box.u0 < 0 || box.v0 < 0 || box.u1 >= depth_m.cols || box.v1 >= depth_m.rows || box.u1 <= box.u0 ||
      box.v1 <= box.v0) {
    throw InputError("--box", "box", where, "must lie on the " + std::to_string(depth_m.cols) + "x" +
                                                std::to_string(depth_m.rows) + " image with u0 < u1 and v0 < v1");
  }
  PlanePatch p;
  p.lags_px = lags_px;
  p.pixels = (box.u1 - box.u0 + 1) * (box.v1 - box.v0 + 1);
  // Least squares of 1/z = α + βu + γv (u, v relative to the box centre for conditioning).
  const double uc = 0.5 * (box.u0 + box.u1), vc = 0.5 * (box.v0 + box.v1);
  Eigen::Matrix3d A = Eigen::Matrix3d::Zero();
  Eigen::Vector3d b = Eigen::Vector3d::Zero();
  double zsum = 0.0;
  for (int v = box.v0; v <= box.v1; ++v)
    for (int u = box.u0; u <= box.u1; ++u) {
      const float z = depth_m.at<float>(v, u);
      if (!std::isfinite(z) || z <= 0.0f) continue;
      const Eigen::Vector3d a(1.0, u - uc, v - vc);
      A += a * a.transpose();
      b += a / z;
      zsum += z;
      ++p.returns;
    }
  p.no_return_fraction = 1.0 - static_cast<double>(p.returns) / p.pixels;
  if (p.returns < 100) {
    throw InputError("--box", "box", where, "has " + std::to_string(p.returns) + " pixels with depth (at least 100 needed)");
  }
  p.mean_depth_m = zsum / p.returns;
  const Eigen::Vector3d c = A.ldlt().solve(b);
  const double alpha = c[0] - c[1] * uc - c[2] * vc, beta = c[1], gamma = c[2];
  // 1/z = α + βu + γv with u = fx·x/z + cx, v = fy·y/z + cy  ⇔  n'·p = 1 with
  // n' = (β fx, γ fy, α + β cx + γ cy).
  const Eigen::Vector3d np(beta * k.fx, gamma * k.fy, alpha + beta * k.cx + gamma * k.cy);
  p.distance_m = 1.0 / np.norm();
  p.n_C = np * p.distance_m;
  const Eigen::Vector3d ray = k.ray(uc, vc).normalized();
  p.incidence_rad = std::acos(std::clamp(std::abs(ray.dot(p.n_C)), 0.0, 1.0));

  cv::Mat residual(box.v1 - box.v0 + 1, box.u1 - box.u0 + 1, CV_64FC1, std::numeric_limits<double>::quiet_NaN());
  std::map<float, int> levels;
  double s = 0.0, s2 = 0.0, sn2 = 0.0;
  for (int v = box.v0; v <= box.v1; ++v)
    for (int u = box.u0; u <= box.u1; ++u) {
      const float z = depth_m.at<float>(v, u);
      if (!std::isfinite(z) || z <= 0.0f) continue;
      const double r = z - 1.0 / (alpha + beta * u + gamma * v);
      residual.at<double>(v - box.v0, u - box.u0) = r;
      s += r;
      s2 += r * r;
      const double along_normal = r * std::abs(p.n_C.dot(k.ray(u, v)));
      sn2 += along_normal * along_normal;
      levels[z]++;
    }
  const double mean = s / p.returns;
  p.sigma_m = std::sqrt(std::max(0.0, s2 / p.returns - mean * mean) * p.returns / (p.returns - 1));
  p.sigma_normal_m = std::sqrt(sn2 / (p.returns - 1));
  for (int lag : lags_px) {
    p.row_autocorr.push_back(autocorrelation(residual, lag, 0));
    p.col_autocorr.push_back(autocorrelation(residual, 0, lag));
  }
  p.smallest_step_m = std::numeric_limits<double>::quiet_NaN();
  float previous = std::numeric_limits<float>::quiet_NaN();
  for (const auto& [z, count] : levels) {
    if (count < 2) continue;
    if (std::isfinite(previous)) {
      const double step = static_cast<double>(z) - previous;
      if (!(step >= p.smallest_step_m)) p.smallest_step_m = step;
    }
    previous = z;
  }
  return p;
}

}  // namespace doorsim::sim
