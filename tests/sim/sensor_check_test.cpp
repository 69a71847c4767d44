#include <gtest/gtest.h>

#include <set>

#include "doorsim/sim/sensor_check.h"

namespace doorsim::sim {
namespace {

// Every calibration check of the shipped profiles holds, for several seeds.
TEST(SensorCheck, XtionMatchesPublishedFigures) {
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    for (const auto& row : run_sensor_check(load_sensor_profile("xtion"), seed)) {
      EXPECT_TRUE(row.pass) << "seed " << seed << ": " << row.check << ": expected " << row.expected << " "
                            << row.unit << ", measured " << row.measured << " (" << row.tolerance << ")";
    }
  }
}

TEST(SensorCheck, KinectV1MatchesPublishedFigures) {
  for (const auto& row : run_sensor_check(load_sensor_profile("kinect_v1"), 11)) {
    EXPECT_TRUE(row.pass) << row.check << ": expected " << row.expected << ", measured " << row.measured;
  }
}

// The checks would fail if the model were wrong: with an effect switched off, its check fails.
TEST(SensorCheck, EachEffectIsSwitchableAndItsCheckNoticesWhenOff) {
  auto failing = [](const SensorProfile& p) {
    std::set<std::string> out;
    for (const auto& row : run_sensor_check(p, 1)) {
      if (!row.pass) out.insert(row.check);
    }
    return out;
  };
  SensorProfile p = load_sensor_profile("xtion");
  p.grazing = false;
  EXPECT_TRUE(failing(p).count("wall at 85 deg incidence: returns"));
  p = load_sensor_profile("xtion");
  p.projector_shadow = false;
  EXPECT_TRUE(failing(p).count("shadow band width, box 1.0 m before wall 1.5 m"));
  p = load_sensor_profile("xtion");
  p.specular = false;
  EXPECT_TRUE(failing(p).count("chrome lever bar head-on at 1 m: returns"));
  p = load_sensor_profile("xtion");
  p.quantization = false;
  EXPECT_TRUE(failing(p).count("quantization step at 2.0 m"));
  p = load_sensor_profile("xtion");
  p.axial_noise = false;
  EXPECT_TRUE(failing(p).count("sigma_z, wall at 1.0 m"));
  // White noise has no correlation between neighbours: the autocorrelation checks notice.
  p = load_sensor_profile("xtion");
  p.correlated_noise = false;
  const auto white = failing(p);
  EXPECT_TRUE(white.count("noise autocorrelation along a row at 1 px, wall 1.3 m"));
  EXPECT_TRUE(white.count("noise autocorrelation along a column at 1 px, wall 1.3 m"));
}

// The new checks are there, on the real Kinect's lags, and the mean-error tolerance is the
// standard error of the mean with the correlation accounted for: correlated noise has fewer
// independent samples, so its tolerance is wider than white noise's on the same wall.
TEST(SensorCheck, AutocorrelationRowsAndMeanErrorStandardError) {
  const auto rows = run_sensor_check(load_sensor_profile("xtion"), 4);
  int autocorr = 0;
  for (const auto& r : rows) autocorr += r.check.rfind("noise autocorrelation", 0) == 0 ? 1 : 0;
  EXPECT_EQ(autocorr, 10);  // rows and columns at 1, 2, 3, 5, 8 px
  auto tolerance_of = [](const std::vector<CheckRow>& rs, const std::string& check) {
    for (const auto& r : rs)
      if (r.check == check) return r.tolerance;
    return std::string();
  };
  SensorProfile white = load_sensor_profile("xtion");
  white.correlated_noise = false;
  const auto white_rows = run_sensor_check(white, 4);
  const std::string corr_tol = tolerance_of(rows, "mean error, wall at 2.0 m");
  const std::string white_tol = tolerance_of(white_rows, "mean error, wall at 2.0 m");
  ASSERT_NE(corr_tol.find("SE"), std::string::npos) << corr_tol;
  // "±3 SE (X mm, N_eff N)": the correlated field's N_eff is a small fraction of the pixels.
  auto n_eff = [](const std::string& t) { return std::stod(t.substr(t.find("N_eff") + 6)); };
  EXPECT_LT(n_eff(corr_tol), 0.2 * n_eff(white_tol)) << corr_tol << " vs " << white_tol;
  EXPECT_GT(n_eff(white_tol), 100000.0) << white_tol;
}

}  // namespace
}  // namespace doorsim::sim
