#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "flyaware/core/post_grasp.h"

namespace flyaware {
namespace {

constexpr double kG = 9.81, kMa = 1.379;

TEST(ThrustCalibratorTest, LearnsTheInFlightCoefficientFromHover) {
  const double c_true = 1.90e-6, c_nominal = 1.81712e-6;  // the bench value is 4.4 % off
  ThrustCalibrator cal(ThrustCalibrationParams(), c_nominal);
  std::mt19937 rng(1);
  std::normal_distribution<double> noise(0.0, 0.05);
  ThrustSample s;
  const double w = std::sqrt(kMa * kG / (4.0 * c_true));
  int used = 0;
  for (int k = 0; k < 500; ++k) {  // 5 s of hover at 100 Hz
    s.time_s = 0.01 * k;
    s.specific_force_b = Eigen::Vector3d(0, 0, kG + noise(rng));
    s.rotor_speed_rad_s = {w + noise(rng), w, w, w};
    used += cal.update(s, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), 0.01);
  }
  EXPECT_EQ(used, 500);
  EXPECT_NEAR(cal.thrustCoefficient(), c_true, 0.005 * c_true);
  EXPECT_NEAR(cal.hoverSeconds(), 5.0, 1e-9);
}

TEST(ThrustCalibratorTest, IgnoresManoeuvres) {
  ThrustCalibrator cal(ThrustCalibrationParams(), 1.8e-6);
  ThrustSample s;
  s.specific_force_b = Eigen::Vector3d(0, 0, kG + 2.0);
  s.rotor_speed_rad_s = {1500, 1500, 1500, 1500};
  EXPECT_FALSE(cal.update(s, Eigen::Vector3d(1.0, 0, 0), Eigen::Vector3d::Zero(), 0.01));
  EXPECT_FALSE(cal.update(s, Eigen::Vector3d::Zero(), Eigen::Vector3d(0, 0, 2.0), 0.01));
  EXPECT_DOUBLE_EQ(cal.thrustCoefficient(), 1.8e-6);
}

}  // namespace
}  // namespace flyaware
