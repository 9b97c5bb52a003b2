// SensorFailsafe: which sensor the inner loops fly on when one fails, the strapdown dead
// reckoning of stale odometry, and the hold and descent of lost odometry.
#include "flyaware/core/sensor_failsafe.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace flyaware {
namespace {

const Eigen::Vector3d kRest(0.0, 0.0, 9.81);  // the specific force at rest (z up)

FailsafeOdometry odomAt(double t, const Eigen::Vector3d& p = Eigen::Vector3d(0, 0, 1)) {
  FailsafeOdometry o;
  o.t_s = t;
  o.p_w = p;
  o.w_b = Eigen::Vector3d(0.1, -0.2, 0.3);
  return o;
}

TEST(SensorFailsafe, HealthySensorsFlyOnTheImuAndTheOdometry) {
  SensorFailsafe f;
  ASSERT_TRUE(f.odometry(odomAt(0.0)));
  ASSERT_TRUE(f.imu(0.002, Eigen::Vector3d(0.01, 0.02, 0.03), kRest));
  const SensorFailsafe::Inputs in = f.at(0.002);
  EXPECT_EQ(in.rates_from, SensorFailsafe::RateSource::kImu);
  EXPECT_TRUE(in.rates_rad_s.isApprox(Eigen::Vector3d(0.01, 0.02, 0.03)));
  EXPECT_FALSE(in.imu_lost || in.odom_stale || in.odom_lost || in.descending);
  EXPECT_TRUE(in.attitude.isApprox(Eigen::Quaterniond::Identity()));
  EXPECT_EQ(SensorFailsafe::describe(in), "");
}

TEST(SensorFailsafe, NonFiniteImuIsRefusedAndTheMocapRatesTakeOver) {
  SensorFailsafe f;
  f.odometry(odomAt(0.0));
  ASSERT_TRUE(f.imu(0.002, Eigen::Vector3d::Zero(), kRest));
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (double t = 0.004; t < 0.0105; t += 0.002)
    EXPECT_FALSE(f.imu(t, Eigen::Vector3d(nan, 0, 0), kRest));
  EXPECT_FALSE(f.at(0.006).imu_lost);  // within imu_timeout_s: the last good gyro holds
  const SensorFailsafe::Inputs in = f.at(0.010);
  EXPECT_TRUE(in.imu_lost);
  EXPECT_EQ(in.rates_from, SensorFailsafe::RateSource::kMocap);
  EXPECT_TRUE(in.rates_rad_s.isApprox(Eigen::Vector3d(0.1, -0.2, 0.3)));
  EXPECT_NEAR(in.imu_lost_since_s, 0.002, 1e-12);
  EXPECT_NE(SensorFailsafe::describe(in).find("IMU lost"), std::string::npos);
  // The mocap rates are fresh once per odometry sample.
  EXPECT_TRUE(in.fresh_mocap);
  f.usedMocap();
  EXPECT_FALSE(f.at(0.012).fresh_mocap);
  f.odometry(odomAt(0.010));
  EXPECT_TRUE(f.at(0.012).fresh_mocap);
  // A good sample again: back on the IMU.
  EXPECT_TRUE(f.imu(0.014, Eigen::Vector3d(0.5, 0, 0), kRest));
  EXPECT_EQ(f.at(0.014).rates_from, SensorFailsafe::RateSource::kImu);
}

TEST(SensorFailsafe, AStuckImuIsRefusedFromItsNthRepeat) {
  SensorFailsafeParams p;
  p.imu_stuck_samples = 4;
  SensorFailsafe f(p);
  const Eigen::Vector3d g(0.01, 0.02, 0.03);
  EXPECT_TRUE(f.imu(0.002, g, kRest));
  EXPECT_TRUE(f.imu(0.004, g, kRest));
  EXPECT_TRUE(f.imu(0.006, g, kRest));
  EXPECT_FALSE(f.imu(0.008, g, kRest));
  EXPECT_FALSE(f.imu(0.010, g, kRest));
  EXPECT_TRUE(f.imu(0.012, g * 1.001, kRest));  // it moves again
}

TEST(SensorFailsafe, ARepeatedTickIsNotCountedAsStuck) {
  SensorFailsafeParams p;
  p.imu_stuck_samples = 3;
  SensorFailsafe f(p);
  for (int i = 0; i < 10; ++i)
    EXPECT_TRUE(f.imu(0.0, Eigen::Vector3d::Zero(), kRest));  // the simulator's first tick
  EXPECT_TRUE(f.imu(0.002, Eigen::Vector3d(0.001, 0, 0), kRest));
}

TEST(SensorFailsafe, StaleOdometryIsDeadReckonedWithTheImu) {
  SensorFailsafe f;
  FailsafeOdometry o = odomAt(0.0);
  o.v_w = Eigen::Vector3d(1.0, 0.0, 0.0);
  f.odometry(o);
  // 1 rad/s of yaw and 1 m/s^2 up for 50 ms.
  double t = 0.0;
  for (int i = 0; i < 25; ++i) {
    t += 0.002;
    ASSERT_TRUE(f.imu(t, Eigen::Vector3d(0, 0, 1.0),
                      kRest + Eigen::Vector3d(0, 0, 1.0) + Eigen::Vector3d(1e-9 * i, 0, 0)));
  }
  const SensorFailsafe::Inputs in = f.at(t);
  EXPECT_TRUE(in.odom_stale);
  EXPECT_FALSE(in.odom_lost);
  EXPECT_NEAR(Eigen::AngleAxisd(in.attitude).angle(), 0.05, 1e-9);
  EXPECT_NEAR(Eigen::AngleAxisd(in.attitude).axis().z(), 1.0, 1e-9);
  // The hold target starts from the dead-reckoned state: 1 m/s forward and 0.05 m/s up, at the
  // hold position; the position loop asks to stop (tilt back, thrust below m (g + v_z K_vel)).
  const ThrustAttitude h = f.holdTarget(t, 2.0, 0.002);
  ASSERT_TRUE(h.valid);
  const Eigen::Vector3d b3 = h.q_des * Eigen::Vector3d::UnitZ();
  EXPECT_LT(b3.x() * std::cos(0.05) + b3.y() * std::sin(0.05), -0.01);  // decelerates forward
  EXPECT_LT(h.thrust_n, 2.0 * 9.81);
}

TEST(SensorFailsafe, LostOdometryHoldsThenDescends) {
  SensorFailsafe f;
  f.odometry(odomAt(0.0, Eigen::Vector3d(0, 0, 1.5)));
  double t = 0.0;
  ThrustAttitude h;
  const auto fly = [&](double until) {
    while (t < until - 1e-9) {
      t += 0.002;
      f.imu(t, Eigen::Vector3d(1e-6 * t, 0, 0), kRest);
      if (f.at(t).odom_lost)
        h = f.holdTarget(t, 2.0, 0.002);
    }
  };
  fly(0.098);
  EXPECT_FALSE(f.at(t).odom_lost);
  fly(0.5);
  SensorFailsafe::Inputs in = f.at(t);
  EXPECT_TRUE(in.odom_lost);
  EXPECT_FALSE(in.descending);
  EXPECT_NEAR(in.odom_lost_since_s, 0.0, 1e-12);
  EXPECT_NEAR(h.thrust_n, 2.0 * 9.81, 0.05);  // at rest at the hold position: hover thrust
  EXPECT_NE(SensorFailsafe::describe(in).find("position hold"), std::string::npos);
  fly(1.2);
  in = f.at(t);
  EXPECT_TRUE(in.descending);
  EXPECT_LT(h.thrust_n, 2.0 * 9.81 - 0.5);  // the reference moves down: less thrust
  EXPECT_NE(SensorFailsafe::describe(in).find("descent"), std::string::npos);
  // Odometry back: normal flight.
  f.odometry(odomAt(t, Eigen::Vector3d(0, 0, 1.4)));
  EXPECT_FALSE(f.at(t + 0.002).odom_lost);
}

TEST(SensorFailsafe, TheLoopFliesTheCommandUntilTheOdometryIsLostThenTheHold) {
  SensorFailsafe f;
  f.odometry(odomAt(0.0, Eigen::Vector3d(0, 0, 1.5)));
  ThrustAttitude commanded;
  commanded.thrust_n = 25.0;
  commanded.q_des = Eigen::Quaterniond(Eigen::AngleAxisd(0.2, Eigen::Vector3d::UnitX()));
  commanded.rate_ff = Eigen::Vector3d(0.1, 0.2, 0.3);
  ASSERT_TRUE(f.imu(0.002, Eigen::Vector3d::Zero(), kRest));
  SensorFailsafe::Inputs in = f.at(0.002);
  EXPECT_TRUE(SensorFailsafe::loopRuns(in));
  ThrustAttitude goal = f.loopTarget(0.002, in, commanded, 2.0, 0.002);
  EXPECT_EQ(goal.thrust_n, 25.0);
  EXPECT_TRUE(goal.q_des.isApprox(commanded.q_des));
  EXPECT_TRUE(goal.rate_ff.isApprox(commanded.rate_ff));
  double t = 0.002;
  while (!f.at(t).odom_lost) {
    t += 0.002;
    f.imu(t, Eigen::Vector3d(1e-6 * t, 0, 0), kRest);
  }
  in = f.at(t);
  goal = f.loopTarget(t, in, commanded, 2.0, 0.002);
  EXPECT_NEAR(goal.thrust_n, 2.0 * 9.81, 0.5);  // the hold's, at rest: about hover thrust
  EXPECT_GT(goal.q_des.angularDistance(commanded.q_des), 0.1);
  EXPECT_TRUE(goal.rate_ff.isZero());
}

TEST(SensorFailsafe, WithoutTheImuTheLoopRunsOncePerOdometrySample) {
  SensorFailsafe f;
  f.odometry(odomAt(0.0));
  SensorFailsafe::Inputs in = f.at(0.010);  // no IMU sample at all
  ASSERT_TRUE(in.imu_lost);
  EXPECT_TRUE(SensorFailsafe::loopRuns(in));  // fresh mocap rates
  f.usedMocap();
  EXPECT_FALSE(SensorFailsafe::loopRuns(f.at(0.012)));
  f.odometry(odomAt(0.020));
  EXPECT_TRUE(SensorFailsafe::loopRuns(f.at(0.020)));
}

TEST(SensorFailsafe, RefusesNonFiniteOrOlderOdometry) {
  SensorFailsafe f;
  EXPECT_TRUE(f.odometry(odomAt(1.0)));
  EXPECT_FALSE(f.odometry(odomAt(0.5)));
  FailsafeOdometry bad = odomAt(2.0);
  bad.p_w.x() = std::numeric_limits<double>::infinity();
  EXPECT_FALSE(f.odometry(bad));
  EXPECT_TRUE(f.at(1.2).odom_lost);  // the bad sample did not refresh it
}

// The gyro at 500 Hz and the odometry at 100 Hz, its body rates lag_s old, from t0 to t1; the
// latest Inputs.
SensorFailsafe::Inputs flyWithOdometryLag(SensorFailsafe* f, double t0, double t1, double lag_s) {
  const auto w = [](double t) {
    return Eigen::Vector3d(0.5 * std::sin(2 * M_PI * 1.3 * t), 0.4 * std::sin(2 * M_PI * 0.7 * t),
                           0.2 * std::sin(2 * M_PI * 2.1 * t));
  };
  SensorFailsafe::Inputs in;
  for (int k = static_cast<int>(std::lround(t0 / 0.002)); k * 0.002 < t1 - 1e-9; ++k) {
    const double t = k * 0.002;
    EXPECT_TRUE(f->imu(t, w(t), kRest));
    if (k % 5 == 0) {
      FailsafeOdometry o = odomAt(t);
      o.w_b = w(t - lag_s);
      EXPECT_TRUE(f->odometry(o));
    }
    in = f->at(t);
  }
  return in;
}

TEST(SensorFailsafe, OdometryLaggingTheImuIsReportedOnceConfirmed) {
  SensorFailsafe f;
  // The 8 ms of a motion-capture system: measured, not reported.
  SensorFailsafe::Inputs in = flyWithOdometryLag(&f, 0.0, 3.0, 0.008);
  EXPECT_NEAR(in.odom_latency_s, 0.008, 0.003);
  EXPECT_FALSE(in.odom_late);
  EXPECT_EQ(SensorFailsafe::describe(in), "");
  // 50 ms more: the estimate crosses odom_latency_warn_s (30 ms) within a few time constants,
  // and is reported odom_latency_confirm_s (0.5 s) later.
  double crossed = -1.0, reported = -1.0;
  for (double t = 3.0; t < 8.0 - 1e-9; t += 0.01) {
    in = flyWithOdometryLag(&f, t, t + 0.01, 0.058);
    if (crossed < 0.0 && in.odom_latency_s > 0.03)
      crossed = t;
    if (reported < 0.0 && in.odom_late)
      reported = t;
  }
  ASSERT_GT(crossed, 3.0);
  ASSERT_GT(reported, crossed);
  EXPECT_NEAR(reported - crossed, 0.5, 0.02);
  EXPECT_LT(reported, 6.0);
  EXPECT_NEAR(in.odom_latency_s, 0.058, 0.003);
  EXPECT_EQ(SensorFailsafe::describe(in), "odometry 58 ms behind the IMU: flying on it as it is");
  EXPECT_FALSE(in.imu_lost || in.odom_stale || in.odom_lost);  // the loops fly on it as before
  // The lag gone: no longer reported once the estimate is back under the threshold.
  in = flyWithOdometryLag(&f, 8.0, 12.0, 0.008);
  EXPECT_FALSE(in.odom_late);
  EXPECT_NEAR(in.odom_latency_s, 0.008, 0.003);
}

TEST(SensorFailsafe, ParamsAreValidated) {
  SensorFailsafeParams p;
  EXPECT_EQ(p.validate(), "");
  p.odom_lost_s = 0.01;  // below odom_stale_s
  EXPECT_NE(p.validate(), "");
  p = {};
  p.imu_stuck_samples = 1;
  EXPECT_NE(p.validate(), "");
  p = {};
  p.imu_timeout_s = std::numeric_limits<double>::quiet_NaN();
  EXPECT_NE(p.validate(), "");
}

}  // namespace
}  // namespace flyaware
