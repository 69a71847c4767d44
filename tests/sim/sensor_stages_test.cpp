// Two stages of the sensor model against their definitions, written the slow and obvious way.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <random>

#include "axial_noise.h"
#include "thin_parts.h"

#include "doorsim/sim/sensor_model.h"
#include "doorsim/sim/sensor_profile.h"

namespace doorsim::sim {
namespace {

// thin by definition: a pixel of geom g is kept iff some k×k window containing it is all g.
cv::Mat thin_by_definition(const cv::Mat& id, int k) {
  cv::Mat thin(id.size(), CV_8UC1, cv::Scalar(0));
  for (int r = 0; r < id.rows; ++r) {
    for (int c = 0; c < id.cols; ++c) {
      const int g = id.at<int>(r, c);
      if (g < 0) continue;
      bool kept = false;
      for (int r0 = r - k + 1; r0 <= r && !kept; ++r0) {
        for (int c0 = c - k + 1; c0 <= c && !kept; ++c0) {
          if (r0 < 0 || c0 < 0 || r0 + k > id.rows || c0 + k > id.cols) continue;
          bool whole = true;
          for (int dr = 0; dr < k && whole; ++dr) {
            for (int dc = 0; dc < k && whole; ++dc) whole = id.at<int>(r0 + dr, c0 + dc) == g;
          }
          kept = whole;
        }
      }
      thin.at<unsigned char>(r, c) = !kept;
    }
  }
  return thin;
}

TEST(ThinParts, MatchesTheDefinitionOnRandomPartMaps) {
  std::mt19937 rng(7);
  for (int trial = 0; trial < 30; ++trial) {
    // Rectangles of random ids (some 1–2 px wide) over background, some pixels of nothing (-1).
    cv::Mat id(37, 53, CV_32SC1, cv::Scalar(0));
    for (int n = 0; n < 25; ++n) {
      const int r = rng() % id.rows, c = rng() % id.cols, h = 1 + rng() % 8, w = 1 + rng() % 8;
      id(cv::Rect(c, r, std::min<int>(w, id.cols - c), std::min<int>(h, id.rows - r))).setTo(int(rng() % 6) - 1);
    }
    for (const int k : {2, 3, 4}) {
      cv::Mat scratch, thin;
      thin_parts(id, k, scratch, thin);
      const cv::Mat expected = thin_by_definition(id, k);
      ASSERT_EQ(cv::countNonZero(thin != expected), 0) << "trial " << trial << " k " << k;
    }
  }
}

TEST(ThinParts, KeepsAWholePartAndDropsALinePart) {
  cv::Mat id(20, 20, CV_32SC1, cv::Scalar(-1));
  id(cv::Rect(2, 2, 6, 6)).setTo(3);   // 6×6: whole
  id(cv::Rect(12, 2, 2, 10)).setTo(4);  // 2 px wide: thin for k = 3
  cv::Mat scratch, thin;
  thin_parts(id, 3, scratch, thin);
  EXPECT_EQ(cv::countNonZero(thin(cv::Rect(2, 2, 6, 6))), 0);
  EXPECT_EQ(cv::countNonZero(thin(cv::Rect(12, 2, 2, 10))), 20);
  EXPECT_EQ(cv::countNonZero(thin), 20);
}

// The scalar stage the vectorized one replaced, verbatim: same results to the bit, so datasets
// and the ensembles trained on them do not move (a default ensemble's margins are fragile).
void scalar_axial(const SensorProfile& p, double fx, float* z, unsigned char* d, const float* c, const float* unit,
                  int cols) {
  const auto round_to_int = [](double x) { return static_cast<int>(x + 1048576.5) - 1048576; };
  const float fb = static_cast<float>(fx * p.baseline_m);
  const float subpixel = static_cast<float>(p.disparity_subpixel);
  const float cos_grazing_term = static_cast<float>(std::cos(p.axial_grazing_from_rad));
  const float a = static_cast<float>(p.axial_a_m), b = static_cast<float>(p.axial_b_per_m);
  const float z0 = static_cast<float>(p.axial_z0_m);
  for (int u = 0; u < cols; ++u) {
    if (!std::isfinite(z[u])) continue;
    const float zu = z[u];
    const float inv_z = 1.0f / zu;
    float disparity = fb * inv_z;
    if (p.axial_noise) {
      float sz = a + b * (zu - z0) * (zu - z0);
      if (std::isfinite(c[u]) && c[u] < cos_grazing_term) {
        sz = static_cast<float>(p.sigma_z(zu, std::acos(std::clamp(static_cast<double>(c[u]), 0.0, 1.0))));
      }
      const float step = p.quantization ? zu * zu / (subpixel * fb) : 0.0f;
      const float sn = std::sqrt(std::max(0.0f, sz * sz - step * step * (1.0f / 12.0f)));
      disparity += sn * disparity * inv_z * unit[u];
    }
    if (p.quantization) disparity = static_cast<float>(round_to_int(disparity * subpixel)) / subpixel;
    if (disparity <= 0.0f) {
      z[u] = std::numeric_limits<float>::quiet_NaN();
      d[u] = static_cast<unsigned char>(Dropout::kRange);
    } else {
      z[u] = fb / disparity;
    }
  }
}

TEST(AxialNoise, SameToTheBitAsTheScalarStage) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> depth(0.4f, 4.5f), cosine(0.0f, 1.0f);
  std::normal_distribution<float> normal(0.0f, 1.0f);
  const int cols = 4096;
  for (const auto& [noise, quantize] : {std::pair{true, true}, {true, false}, {false, true}}) {
    SensorProfile p = load_sensor_profile("xtion");
    p.axial_noise = noise;
    p.quantization = quantize;
    std::vector<float> z(cols), c(cols), unit(cols), scratch(cols);
    for (int u = 0; u < cols; ++u) {
      z[u] = u % 17 == 0 ? std::numeric_limits<float>::quiet_NaN() : depth(rng);
      c[u] = u % 13 == 0 ? std::numeric_limits<float>::quiet_NaN() : cosine(rng);
      unit[u] = u % 101 == 0 ? -400.0f : normal(rng);  // some driven out of range
    }
    // Exact ties of the rounding: disparities on half a subpixel.
    const double fb = 570.3 * p.baseline_m;
    for (int u = 1; u < cols; u += 97) z[u] = static_cast<float>(fb / ((200 + u % 300) + 0.5) * p.disparity_subpixel);
    std::vector<float> z_ref = z;
    std::vector<unsigned char> d(cols, 0), d_ref(cols, 0);
    scalar_axial(p, 570.3, z_ref.data(), d_ref.data(), c.data(), unit.data(), cols);
    AxialNoise(p, 570.3).apply_row(z.data(), d.data(), c.data(), unit.data(), scratch.data(), cols);
    for (int u = 0; u < cols; ++u) {
      ASSERT_TRUE(std::memcmp(&z[u], &z_ref[u], sizeof(float)) == 0 || (std::isnan(z[u]) && std::isnan(z_ref[u])))
          << "pixel " << u << ": " << z[u] << " vs " << z_ref[u] << " (noise " << noise << ", quantize " << quantize << ")";
      ASSERT_EQ(d[u], d_ref[u]) << u;
    }
  }
}

// Quantization alone: each depth becomes f·b / (its disparity rounded to 1/subpixel px).
TEST(AxialNoise, QuantizationRoundsTheDisparity) {
  SensorProfile p = load_sensor_profile("xtion");
  p.axial_noise = false;
  p.quantization = true;
  const double fx = 570.3;
  const AxialNoise axial(p, fx);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  std::vector<float> z = {0.6f, 1.0f, 1.37f, 2.9f, nan}, c(z.size(), 1.0f), scratch(z.size());
  std::vector<unsigned char> d(z.size(), 0);
  const std::vector<float> z_in = z;
  axial.apply_row(z.data(), d.data(), c.data(), nullptr, scratch.data(), static_cast<int>(z.size()));
  const double fb = fx * p.baseline_m;
  for (std::size_t i = 0; i + 1 < z.size(); ++i) {
    const double q = std::round(fb / z_in[i] * p.disparity_subpixel) / p.disparity_subpixel;
    EXPECT_NEAR(z[i], fb / q, 1e-5 * z_in[i]) << i;
    EXPECT_EQ(d[i], 0);
  }
  EXPECT_TRUE(std::isnan(z.back()));
  EXPECT_EQ(d.back(), 0) << "no return stays what it was, not out of range";
}

// Noise: the depth moves by σ·(disparity/z)·unit in disparity; a unit that drives the disparity
// to zero or below is out of range.
TEST(AxialNoise, NoiseMovesTheDisparityAndNegativeIsOutOfRange) {
  SensorProfile p = load_sensor_profile("xtion");
  p.axial_noise = true;
  p.quantization = false;
  const double fx = 570.3;
  const AxialNoise axial(p, fx);
  std::vector<float> z = {1.0f, 1.0f, 2.0f}, c(3, 1.0f), unit = {0.0f, 1.0f, -1e6f}, scratch(3);
  std::vector<unsigned char> d(3, 0);
  axial.apply_row(z.data(), d.data(), c.data(), unit.data(), scratch.data(), 3);
  EXPECT_NEAR(z[0], 1.0f, 1e-6);
  const double sigma = p.sigma_z(1.0, 0.0);
  const double fb = fx * p.baseline_m;
  EXPECT_NEAR(z[1], fb / (fb + sigma * fb), 1e-6);  // d' = d + σ·d/z with z = 1 m
  EXPECT_TRUE(std::isnan(z[2]));
  EXPECT_EQ(d[2], static_cast<unsigned char>(Dropout::kRange));
}

}  // namespace
}  // namespace doorsim::sim
