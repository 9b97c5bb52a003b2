// LatencyEstimator: the odometry's lag behind the gyro from the body rates both give, against
// rates of a known lag (the simulator's 8 ms motion-capture latency, and 50 ms).
#include "flyaware/core/latency_estimator.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

namespace flyaware {
namespace {

// Body rates of a vehicle manoeuvring (a few tenths of rad/s at 0.7-2.1 Hz).
Eigen::Vector3d rates(double t) {
  return Eigen::Vector3d(0.5 * std::sin(2 * M_PI * 1.3 * t),
                         0.4 * std::sin(2 * M_PI * 0.7 * t + 1.0),
                         0.2 * std::sin(2 * M_PI * 2.1 * t));
}

// The gyro at 500 Hz (noise 0.02 rad/s) and the odometry at 100 Hz showing the rates lag_s old
// (noise 0.01 rad/s), from t0 to t1; scale 0 is a vehicle at rest.
void fly(LatencyEstimator* e, double t0, double t1, double lag_s, double scale = 1.0,
         unsigned seed = 1) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> gyro_noise(0.0, 0.02), odom_noise(0.0, 0.01);
  const auto noise = [&rng](std::normal_distribution<double>& n) {
    return Eigen::Vector3d(n(rng), n(rng), n(rng));
  };
  for (int k = static_cast<int>(std::lround(t0 / 0.002)); k * 0.002 < t1 - 1e-9; ++k) {
    const double t = k * 0.002;
    e->gyro(t, scale * rates(t) + noise(gyro_noise));
    if (k % 5 == 0)
      e->reference(t, scale * rates(t - lag_s) + noise(odom_noise));
  }
}

TEST(LatencyEstimator, RecoversTheOdometrysLag) {
  for (const double lag : {0.0, 0.008, 0.05, 0.085}) {
    LatencyEstimator e;
    fly(&e, 0.0, 3.0, lag);
    const LatencyEstimator::Estimate est = e.estimate();
    ASSERT_TRUE(est.valid) << lag;
    EXPECT_NEAR(est.lag_s, lag, 0.003) << lag;
    EXPECT_GT(est.contrast, 5.0) << lag;
  }
}

TEST(LatencyEstimator, FollowsALagThatGrowsWithinAFewTimeConstants) {
  LatencyEstimator e;
  fly(&e, 0.0, 3.0, 0.008);
  EXPECT_NEAR(e.estimate().lag_s, 0.008, 0.003);
  fly(&e, 3.0, 6.0, 0.058, 1.0, 2);
  EXPECT_NEAR(e.estimate().lag_s, 0.058, 0.003);
}

TEST(LatencyEstimator, AVehicleAtRestTellsNoLag) {
  LatencyEstimator e;
  fly(&e, 0.0, 3.0, 0.05, 0.0);
  const LatencyEstimator::Estimate est = e.estimate();
  EXPECT_FALSE(est.valid);
  EXPECT_LT(est.contrast, 2.0);
}

TEST(LatencyEstimator, IsNotValidBeforeATimeConstantOfSamples) {
  LatencyEstimator e;
  EXPECT_FALSE(e.estimate().valid);
  fly(&e, 0.0, 0.4, 0.05);  // 0.3 s of updates: the first wait for max_lag_s of gyro
  EXPECT_FALSE(e.estimate().valid);
  fly(&e, 0.4, 1.2, 0.05);
  EXPECT_TRUE(e.estimate().valid);
}

TEST(LatencyEstimator, NoUpdateSpansAGyroDropout) {
  LatencyEstimator e;
  fly(&e, 0.0, 3.0, 0.05);
  const double before = e.estimate().lag_s;
  // 0.2 s without the gyro: odometry alone changes nothing; the updates resume after max_lag_s.
  for (double t = 3.0; t < 3.2; t += 0.01)
    e.reference(t, Eigen::Vector3d(5.0, 5.0, 5.0));
  EXPECT_DOUBLE_EQ(e.estimate().lag_s, before);
  fly(&e, 3.2, 5.0, 0.05, 1.0, 3);
  EXPECT_NEAR(e.estimate().lag_s, 0.05, 0.003);
}

TEST(LatencyEstimator, IgnoresNonFiniteAndOutOfOrderSamples) {
  LatencyEstimator e;
  fly(&e, 0.0, 3.0, 0.05);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  e.gyro(3.0, Eigen::Vector3d(nan, 0.0, 0.0));
  e.gyro(nan, Eigen::Vector3d::Zero());
  e.reference(3.0, Eigen::Vector3d(0.0, nan, 0.0));
  e.reference(1.0, Eigen::Vector3d(9.0, 9.0, 9.0));  // older than the last
  e.gyro(1.0, Eigen::Vector3d(9.0, 9.0, 9.0));
  const LatencyEstimator::Estimate est = e.estimate();
  ASSERT_TRUE(est.valid);
  EXPECT_NEAR(est.lag_s, 0.05, 0.003);
  fly(&e, 3.0, 4.0, 0.05, 1.0, 4);
  EXPECT_NEAR(e.estimate().lag_s, 0.05, 0.003);
}

TEST(LatencyEstimator, RefusesParametersOutOfRange) {
  EXPECT_EQ(LatencyEstimatorParams{}.validate(), "");
  LatencyEstimatorParams p;
  p.step_s = 0.0;
  EXPECT_NE(p.validate(), "");
  p = {};
  p.step_s = 0.2;  // more than max_lag_s
  EXPECT_NE(p.validate(), "");
  p = {};
  p.time_constant_s = std::numeric_limits<double>::quiet_NaN();
  EXPECT_NE(p.validate(), "");
  p = {};
  p.min_contrast = 0.5;
  EXPECT_NE(p.validate(), "");
}

}  // namespace
}  // namespace flyaware
