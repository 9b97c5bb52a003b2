// RateLoop, the inner loops at the IMU rate: at the target attitude it mixes the thrust alone,
// an attitude error turns into a restoring torque, IAGS scales it by diag(K_k) where the PX4
// baseline does not, and a non-finite input holds the last good output.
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
