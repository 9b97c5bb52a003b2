// RateLoop, the inner loops at the IMU rate: at the target attitude it mixes the thrust alone,
// an attitude error turns into a restoring torque, IAGS scales it by diag(K_k) where the PX4
// baseline does not, below an offboard attitude loop it flies the same, and a non-finite input
// holds the last good output.
#include "flyaware/core/rate_loop.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "flyaware/config/control_yaml.h"

namespace flyaware {
namespace {

constexpr double kDt = 0.001;  // the IMU rate

RateLoop loop(RateMode mode) {
  const PlatformParams platform;
  const ControlParams c =
      loadControlFile(FLYAWARE_SOURCE_DIR "/config/control.yaml", platform).value();
  return RateLoop(mode, platform.inertia_kg_m2, c.attitude, c.rate, c.mixer, c.l1, c.dob);
}

const Eigen::Quaterniond kLevel = Eigen::Quaterniond::Identity();
const double kHoverThrust = 1.379 * 9.81;

TEST(RateLoopTest, AtTheTargetItMixesTheThrustAlone) {
  RateLoop l = loop(RateMode::kIags);
  RateLoopOutput out;
  for (int i = 0; i < 10; ++i)
    out = l.update(kLevel, kLevel, kHoverThrust, Eigen::Vector3d::Zero(), Eigen::Vector3d::Ones(),
                   kDt, false);
  EXPECT_FALSE(out.holding);
  EXPECT_LT(out.torque_demand_nm.norm(), 1e-9);
  EXPECT_NEAR(out.mixer.achieved[0], kHoverThrust, 1e-6);
  for (double w : out.mixer.speed_rad_s)
    EXPECT_NEAR(w, out.mixer.speed_rad_s[0], 1e-9);  // four equal rotors
}

TEST(RateLoopTest, ARollErrorGivesARestoringTorque) {
  RateLoop l = loop(RateMode::kPx4);
  const Eigen::Quaterniond rolled(Eigen::AngleAxisd(0.1, Eigen::Vector3d::UnitX()));
  const RateLoopOutput out = l.update(rolled, kLevel, kHoverThrust, Eigen::Vector3d::Zero(),
                                      Eigen::Vector3d::Ones(), kDt, false);
  EXPECT_LT(out.rate_sp_rad_s.x(), 0.0);     // roll back
  EXPECT_LT(out.torque_demand_nm.x(), 0.0);  // by a negative roll torque
  EXPECT_NEAR(out.torque_demand_nm.y(), 0.0, 1e-9);
}

TEST(RateLoopTest, IagsScalesTheTorqueByKkWhereThePx4BaselineDoesNot) {
  const Eigen::Vector3d gyro(0.2, -0.1, 0.05);
  const Eigen::Vector3d kk(2.0, 1.5, 1.2);
  RateLoop px4 = loop(RateMode::kPx4), px4_kk = loop(RateMode::kPx4), iags = loop(RateMode::kIags);
  const Eigen::Vector3d t_px4 =
      px4.update(kLevel, kLevel, kHoverThrust, gyro, Eigen::Vector3d::Ones(), kDt, false)
          .torque_demand_nm;
  const Eigen::Vector3d t_px4_kk =
      px4_kk.update(kLevel, kLevel, kHoverThrust, gyro, kk, kDt, false).torque_demand_nm;
  const Eigen::Vector3d t_iags =
      iags.update(kLevel, kLevel, kHoverThrust, gyro, kk, kDt, false).torque_demand_nm;
  EXPECT_TRUE(t_px4_kk.isApprox(t_px4, 1e-12));  // the schedule is ignored
  EXPECT_TRUE(t_iags.isApprox(Eigen::Vector3d(kk.cwiseProduct(t_px4)), 1e-9));  // Eq. (11)
}

TEST(RateLoopTest, BelowAnOffboardAttitudeLoopItFliesTheSameRates) {
  // updateRates given the attitude loop's rate setpoint (PX4 taking SET_ATTITUDE_TARGET with body
  // rates from px4_bridge's attitude loop) flies what update() flies from the attitude.
  RateLoop full = loop(RateMode::kIags), below = loop(RateMode::kIags);
  const PlatformParams platform;
  const ControlParams c =
      loadControlFile(FLYAWARE_SOURCE_DIR "/config/control.yaml", platform).value();
  AttitudeController offboard(c.attitude);
  const Eigen::Quaterniond q_des(Eigen::AngleAxisd(0.2, Eigen::Vector3d(1, 2, 0.5).normalized()));
  const Eigen::Vector3d ff(0.1, -0.2, 0.05), kk(2.0, 2.2, 1.3);
  for (int i = 0; i < 50; ++i) {
    const Eigen::Quaterniond q(Eigen::AngleAxisd(0.002 * i, Eigen::Vector3d::UnitX()));
    const Eigen::Vector3d gyro(0.3 * std::sin(0.1 * i), 0.1, -0.05);
    const RateLoopOutput a =
        full.update(q, q_des, kHoverThrust, gyro, kk, kDt, false, Eigen::Vector3d::Zero(), ff);
    const RateLoopOutput b =
        below.updateRates(offboard.update(q, q_des, ff), kHoverThrust, gyro, kk, kDt, false);
    ASSERT_TRUE(a.rate_sp_rad_s.isApprox(b.rate_sp_rad_s, 1e-12)) << i;
    for (int k = 0; k < 4; ++k)
      ASSERT_DOUBLE_EQ(a.mixer.speed_rad_s[k], b.mixer.speed_rad_s[k]) << i;
  }
}

TEST(RateLoopTest, ANonFiniteGyroHoldsTheLastGoodOutput) {
  RateLoop l = loop(RateMode::kIags);
  const Eigen::Vector3d gyro(0.2, -0.1, 0.05);
  const RateLoopOutput good =
      l.update(kLevel, kLevel, kHoverThrust, gyro, Eigen::Vector3d::Ones(), kDt, false);
  const Eigen::Vector3d nan = Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());
  const RateLoopOutput held =
      l.update(kLevel, kLevel, kHoverThrust, nan, Eigen::Vector3d::Ones(), kDt, false);
  EXPECT_TRUE(held.holding);
  EXPECT_TRUE(held.torque_demand_nm.allFinite());
  EXPECT_TRUE(held.torque_demand_nm.isApprox(good.torque_demand_nm, 1e-12));
  for (double w : held.mixer.speed_rad_s)
    EXPECT_TRUE(std::isfinite(w));
}

}  // namespace
}  // namespace flyaware
