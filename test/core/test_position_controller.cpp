#include "flyaware/core/position_controller.h"

#include <gtest/gtest.h>

#include <limits>

namespace flyaware {
namespace {

TEST(PositionControllerTest, HoverAtTheReferenceNeedsWeightAndLevelAttitude) {
  PositionController ctl;
  FlatReference ref;
  ref.p = Eigen::Vector3d(1, 2, 3);
  const ThrustAttitude out =
      ctl.update(ref.p, Eigen::Vector3d::Zero(), Eigen::Quaterniond::Identity(), ref, 1.6, 0.01);
  ASSERT_TRUE(out.valid);
  EXPECT_NEAR(out.thrust_n, 1.6 * 9.81, 1e-9);
  EXPECT_LT(out.q_des.angularDistance(Eigen::Quaterniond::Identity()), 1e-12);
}

TEST(PositionControllerTest, PositionErrorTiltsTheThrustTowardsTheTarget) {
  PositionController ctl;
  FlatReference ref;
  ref.p = Eigen::Vector3d(1.0, -0.5, 0.0);
  ref.yaw = 0.7;
  const ThrustAttitude out = ctl.update(Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(),
                                        Eigen::Quaterniond::Identity(), ref, 1.5, 0.0);
  const Eigen::Vector3d b3 = out.q_des * Eigen::Vector3d::UnitZ();
  // a_des = K_pos e_p + g e3 = (4, -2, 9.81).
  EXPECT_NEAR(b3.x() / b3.z(), 4.0 / 9.81, 1e-9);
  EXPECT_NEAR(b3.y() / b3.z(), -2.0 / 9.81, 1e-9);
  // Flatness: the body y axis is perpendicular to the reference heading (cos 0.7, sin 0.7, 0).
  const Eigen::Vector3d b2 = out.q_des * Eigen::Vector3d::UnitY();
  EXPECT_NEAR(b2.dot(Eigen::Vector3d(std::cos(0.7), std::sin(0.7), 0.0)), 0.0, 1e-12);
}

TEST(PositionControllerTest, TiltIsLimited) {
  PositionController ctl;
  FlatReference ref;
  ref.p = Eigen::Vector3d(100.0, 0.0, 0.0);
  const ThrustAttitude out = ctl.update(Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(),
                                        Eigen::Quaterniond::Identity(), ref, 1.5, 0.0);
  const Eigen::Vector3d b3 = out.q_des * Eigen::Vector3d::UnitZ();
  EXPECT_NEAR(std::acos(b3.z()), 0.6, 1e-9);
}

TEST(PositionControllerTest, IntegratorRemovesAnUnknownPayload) {
  // A point mass with 20 % more mass than the controller believes: the integral closes the gap.
  PositionController ctl;
  FlatReference ref;
  ref.p = Eigen::Vector3d(0, 0, 1);
  Eigen::Vector3d p(0, 0, 1), v = Eigen::Vector3d::Zero();
  for (int k = 0; k < 3000; ++k) {
    const ThrustAttitude out = ctl.update(p, v, Eigen::Quaterniond::Identity(), ref, 1.0, 0.01);
    v.z() += 0.01 * (out.thrust_n / 1.2 - 9.81);
    p += 0.01 * v;
  }
  EXPECT_NEAR(p.z(), 1.0, 0.01);
}

TEST(PositionControllerTest, NonFiniteInputHoldsAndFlags) {
  PositionController ctl;
  FlatReference ref;
  const ThrustAttitude good = ctl.update(Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(),
                                         Eigen::Quaterniond::Identity(), ref, 1.5, 0.01);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const ThrustAttitude held = ctl.update(Eigen::Vector3d(nan, 0, 0), Eigen::Vector3d::Zero(),
                                         Eigen::Quaterniond::Identity(), ref, 1.5, 0.01);
  EXPECT_FALSE(held.valid);
  EXPECT_EQ(held.thrust_n, good.thrust_n);
  EXPECT_FALSE(ctl.update(Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(),
                          Eigen::Quaterniond::Identity(), ref, -1.0, 0.01)
                   .valid);
}

}  // namespace
}  // namespace flyaware
