#include "flyaware/core/attitude_controller.h"

#include <gtest/gtest.h>

#include <limits>

namespace flyaware {
namespace {

Eigen::Quaterniond rpy(double r, double p, double y) {
  return Eigen::AngleAxisd(y, Eigen::Vector3d::UnitZ()) *
         Eigen::AngleAxisd(p, Eigen::Vector3d::UnitY()) *
         Eigen::AngleAxisd(r, Eigen::Vector3d::UnitX());
}

TEST(AttitudeControllerTest, NoErrorNoRate) {
  AttitudeController ctl;
  EXPECT_LT(ctl.update(rpy(0.1, -0.2, 1.0), rpy(0.1, -0.2, 1.0)).norm(), 1e-12);
}

TEST(AttitudeControllerTest, SmallErrorsGiveProportionalCorrectiveRates) {
  AttitudeController ctl;
  const Eigen::Vector3d w = ctl.update(rpy(0.05, 0.0, 0.0), Eigen::Quaterniond::Identity());
  EXPECT_NEAR(w.x(), -6.5 * std::sin(0.05), 1e-9);  // e_R = sin(angle) about the axis
  EXPECT_NEAR(w.y(), 0.0, 1e-12);
  const Eigen::Vector3d wy = ctl.update(rpy(0.0, 0.0, -0.1), Eigen::Quaterniond::Identity());
  EXPECT_NEAR(wy.z(), 2.8 * std::sin(0.1), 1e-9);
}

TEST(AttitudeControllerTest, RatesAreLimited) {
  AttitudeController ctl;
  const Eigen::Vector3d w = ctl.update(rpy(1.2, -1.2, 0.0), Eigen::Quaterniond::Identity());
  EXPECT_NEAR(w.x(), -3.8397, 1e-4);
  EXPECT_NEAR(w.y(), 3.8397, 1e-4);
}

TEST(AttitudeControllerTest, ClosedLoopConvergesFromALargeError) {
  AttitudeController ctl;
  Eigen::Quaterniond q = rpy(0.8, -0.5, 2.0);
  const Eigen::Quaterniond target = rpy(0.0, 0.1, -0.5);
  for (int k = 0; k < 4000; ++k) {  // kinematic loop: q_dot = q w / 2 with w = the setpoint
    const Eigen::Vector3d w = ctl.update(q, target);
    q = (q * Eigen::Quaterniond(
                 Eigen::AngleAxisd(w.norm() * 0.002, w.norm() > 0 ? Eigen::Vector3d(w.normalized())
                                                                  : Eigen::Vector3d::UnitX())))
            .normalized();
  }
  EXPECT_LT(q.angularDistance(target), 1e-3);
}

TEST(AttitudeControllerTest, NonFiniteInputHoldsTheLastOutput) {
  AttitudeController ctl;
  const Eigen::Vector3d good = ctl.update(rpy(0.1, 0, 0), Eigen::Quaterniond::Identity());
  bool ok = true;
  const Eigen::Quaterniond bad(std::numeric_limits<double>::quiet_NaN(), 0, 0, 0);
  EXPECT_EQ(ctl.update(bad, Eigen::Quaterniond::Identity(), Eigen::Vector3d::Zero(), &ok), good);
  EXPECT_FALSE(ok);
}

}  // namespace
}  // namespace flyaware
