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
}

}  // namespace
}  // namespace doorsim::sim
