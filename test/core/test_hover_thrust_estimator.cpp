#include "flyaware/core/hover_thrust_estimator.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

namespace flyaware {
namespace {

// A vertical point mass held at z = 0 by a PD on the estimator's mass, sampled at 100 Hz with
// noisy velocity: returns the estimate after `seconds`, the true mass switched at t_switch.
struct VerticalLoop {
  double m_true, z = 0.0, vz = 0.0, thrust = 0.0;
  HoverThrustEstimator hte;
  std::mt19937 rng{7};
  std::normal_distribution<double> noise{0.0, 0.005};  // mocap velocity noise [m/s] (sim.yaml)
  VerticalLoop(double m0, double believed) : m_true(m0), hte(HoverThrustParams{}, believed) {}
  void run(double seconds, double dt = 0.01) {  // the mocap rate, 100 Hz
    for (double t = 0.0; t < seconds; t += dt) {
      const double m = hte.update(Eigen::Vector3d(0, 0, vz + noise(rng)), dt, thrust, 1.0);
      thrust = m * (9.81 - 3.0 * z - 3.0 * vz);
      vz += (thrust / m_true - 9.81) * dt;
      z += vz * dt;
    }
  }
};

TEST(HoverThrustEstimatorTest, ConvergesToTheTrueMassInHover) {
  VerticalLoop loop(1.5, 1.2);  // believes 20 % too little
  loop.run(5.0);
  EXPECT_NEAR(loop.hte.mass(), 1.5, 0.015);
  EXPECT_LT(loop.hte.stddev(), 0.2);
}

TEST(HoverThrustEstimatorTest, FollowsAPayloadPickedUpInFlight) {
  VerticalLoop loop(1.5, 1.5);
  loop.run(3.0);
  ASSERT_NEAR(loop.hte.mass(), 1.5, 0.015);
  loop.m_true = 1.85;  // a 0.35 kg can: the innovation leaves the gate, P reopens
  loop.run(4.0);
  EXPECT_NEAR(loop.hte.mass(), 1.85, 0.02);
  EXPECT_GT(loop.hte.rejected(), 0);
}

TEST(HoverThrustEstimatorTest, ASingleSpikeIsGatedOut) {
  VerticalLoop loop(1.5, 1.5);
  loop.run(3.0);
  const double before = loop.hte.mass();
  // One velocity sample 0.1 m/s off (a bump): the filtered acceleration jumps; it is not fused.
  loop.hte.update(Eigen::Vector3d(0, 0, loop.vz + 0.1), 0.01, loop.thrust, 1.0);
  EXPECT_NEAR(loop.hte.mass(), before, 0.01);
  EXPECT_GT(loop.hte.rejected(), 0);
}

TEST(HoverThrustEstimatorTest, NonFiniteInputHoldsTheEstimate) {
  HoverThrustEstimator hte(HoverThrustParams{}, 1.5);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(hte.update(Eigen::Vector3d(nan, 0, 0), 0.002, 14.7, 1.0), 1.5);
  EXPECT_EQ(hte.update(Eigen::Vector3d::Zero(), nan, 14.7, 1.0), 1.5);
  EXPECT_EQ(hte.update(Eigen::Vector3d::Zero(), 0.002, nan, 1.0), 1.5);
  EXPECT_EQ(hte.update(Eigen::Vector3d::Zero(), -0.002, 14.7, 1.0), 1.5);
  EXPECT_TRUE(std::isfinite(hte.stddev()));
}

TEST(HoverThrustEstimatorTest, FastVerticalMotionIsNotFused) {
  HoverThrustEstimator hte(HoverThrustParams{}, 1.5);
  // Climbing at 3 m/s with 30 % extra thrust would read as a lighter vehicle; it is skipped.
  for (int k = 0; k < 2000; ++k)
    hte.update(Eigen::Vector3d(0, 0, 3.0), 0.002, 1.3 * 1.5 * 9.81, 1.0);
  EXPECT_EQ(hte.mass(), 1.5);
}

TEST(HoverThrustEstimatorTest, ParamsAreValidated) {
  HoverThrustParams p;
  EXPECT_TRUE(p.validate().empty());
  p.accel_noise_m_s2 = 0.0;
  EXPECT_NE(p.validate().find("accel_noise_m_s2"), std::string::npos);
  p = HoverThrustParams{};
  p.max_mass_kg = 0.1;
  EXPECT_NE(p.validate().find("min_mass_kg"), std::string::npos);
}

}  // namespace
}  // namespace flyaware
