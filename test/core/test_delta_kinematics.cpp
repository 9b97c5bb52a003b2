#include "flyaware/core/delta_kinematics.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <limits>

namespace flyaware {
namespace {

class DeltaKinematicsTest : public ::testing::Test {
 protected:
  DeltaGeometry g;
  DeltaKinematics kin{g};
};

TEST_F(DeltaKinematicsTest, SymmetricPoseIsOnTheAxisAtTheAnalyticDepth) {
  for (double th : {-0.3, 0.0, 0.4, 0.9, 1.4}) {
    Result<Eigen::Vector3d> p = kin.forward(Eigen::Vector3d::Constant(th));
    ASSERT_TRUE(p.ok()) << p.error().message;
    // The three sphere centres sit at radius R - r + L cos th, height -L sin th.
    const double rho = g.base_radius_m - g.platform_radius_m + g.upper_arm_m * std::cos(th);
    const double z =
        -g.upper_arm_m * std::sin(th) - std::sqrt(g.forearm_m * g.forearm_m - rho * rho);
    EXPECT_NEAR(p->x(), 0.0, 1e-12);
    EXPECT_NEAR(p->y(), 0.0, 1e-12);
    EXPECT_NEAR(p->z(), z, 1e-12);
  }
}

TEST_F(DeltaKinematicsTest, ForwardSatisfiesEveryLoopClosure) {
  const Eigen::Vector3d th(0.2, 0.7, 1.1);
  Result<Eigen::Vector3d> p = kin.forward(th);
  ASSERT_TRUE(p.ok());
  for (int i = 0; i < 3; ++i) {
    const Eigen::Vector3d joint = *p + g.platform_radius_m * kin.armDirection(i);
    EXPECT_NEAR((joint - kin.elbow(i, th[i])).norm(), g.forearm_m, 1e-12);
  }
  EXPECT_LT(p->z(), kin.elbow(0, th[0]).z());
}

TEST_F(DeltaKinematicsTest, InverseOfForwardReturnsTheJointsAcrossTheWorkspace) {
  int checked = 0;
  for (double a = -0.4; a <= 1.4; a += 0.2) {
    for (double b = -0.4; b <= 1.4; b += 0.2) {
      for (double c = -0.4; c <= 1.4; c += 0.2) {
        const Eigen::Vector3d th(a, b, c);
        Result<Eigen::Vector3d> p = kin.forward(th);
        if (!p)
          continue;
        Result<Eigen::Vector3d> back = kin.inverse(*p);
        ASSERT_TRUE(back.ok()) << back.error().message;
        EXPECT_LT((*back - th).cwiseAbs().maxCoeff(), 1e-9) << th.transpose();
        ++checked;
      }
    }
  }
  EXPECT_GT(checked, 500);
}

TEST_F(DeltaKinematicsTest, ForwardOfInverseReturnsTheTarget) {
  int checked = 0;
  for (double x = -0.08; x <= 0.08; x += 0.02) {
    for (double y = -0.08; y <= 0.08; y += 0.02) {
      for (double z = -0.24; z <= -0.10; z += 0.02) {
        const Eigen::Vector3d target(x, y, z);
        Result<Eigen::Vector3d> th = kin.inverse(target);
        if (!th)
          continue;
        Result<Eigen::Vector3d> p = kin.forward(*th);
        ASSERT_TRUE(p.ok()) << p.error().message;
        EXPECT_LT((*p - target).norm(), 1e-10);
        ++checked;
      }
    }
  }
  EXPECT_GT(checked, 300);
}

TEST_F(DeltaKinematicsTest, JacobianMatchesFiniteDifferencesOfForward) {
  for (const Eigen::Vector3d& th :
       {Eigen::Vector3d(0.3, 0.3, 0.3), Eigen::Vector3d(0.1, 0.8, 1.2),
        Eigen::Vector3d(-0.2, 0.5, 0.0), Eigen::Vector3d(1.0, 0.2, 0.6)}) {
    Result<Eigen::Matrix3d> J = kin.jacobian(th);
    ASSERT_TRUE(J.ok()) << J.error().message;
    const double h = 1e-6;
    for (int j = 0; j < 3; ++j) {
      Eigen::Vector3d dp = Eigen::Vector3d::Zero(), dm = dp;
      dp[j] = h;
      dm[j] = -h;
      const Eigen::Vector3d fd = (*kin.forward(th + dp) - *kin.forward(th + dm)) / (2.0 * h);
      EXPECT_LT((J->col(j) - fd).norm(), 1e-7 * std::max(1.0, fd.norm())) << th.transpose();
    }
  }
}

TEST_F(DeltaKinematicsTest, InverseJacobianInvertsTheJacobian) {
  const Eigen::Vector3d th(0.4, 0.9, 0.2);
  const Eigen::Vector3d p = *kin.forward(th);
  Result<Eigen::Matrix3d> J = kin.jacobianAt(th, p);
  Result<Eigen::Matrix3d> Jinv = kin.inverseJacobianAt(th, p);
  ASSERT_TRUE(J.ok());
  ASSERT_TRUE(Jinv.ok());
  EXPECT_LT((*J * *Jinv - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff(), 1e-10);
}

TEST_F(DeltaKinematicsTest, ControlLawFeedsVelocityForwardAndCorrectsJointError) {
  const Eigen::Vector3d p_des(0.02, -0.01, -0.17);
  const Eigen::Vector3d v_des(0.1, 0.0, -0.05);
  const Eigen::Matrix3d K = 20.0 * Eigen::Matrix3d::Identity();
  const Eigen::Vector3d th_des = *kin.inverse(p_des);

  Result<ArmCommand> at_target = armControlLaw(kin, p_des, v_des, th_des, K);
  ASSERT_TRUE(at_target.ok());
  EXPECT_LT((at_target->theta_des_rad - th_des).norm(), 1e-12);
  // With no joint error the command is pure feed-forward: Jac theta_dot = v_des.
  const Eigen::Matrix3d J = *kin.jacobianAt(th_des, p_des);
  EXPECT_LT((J * at_target->theta_dot_des_rad_s - v_des).norm(), 1e-10);

  const Eigen::Vector3d offset(0.01, -0.02, 0.005);
  Result<ArmCommand> behind = armControlLaw(kin, p_des, v_des, th_des - offset, K);
  ASSERT_TRUE(behind.ok());
  EXPECT_LT((behind->theta_dot_des_rad_s - at_target->theta_dot_des_rad_s - 20.0 * offset).norm(),
            1e-10);
}

TEST_F(DeltaKinematicsTest, NonFiniteInputIsRejected) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(kin.forward(Eigen::Vector3d(0.1, nan, 0.2)).error().code, ErrorCode::kInvalidArgument);
  EXPECT_EQ(
      kin.inverse(Eigen::Vector3d(0.0, 0.0, std::numeric_limits<double>::infinity())).error().code,
      ErrorCode::kInvalidArgument);
  EXPECT_FALSE(armControlLaw(kin, Eigen::Vector3d(0, 0, -0.17), Eigen::Vector3d(nan, 0, 0),
                             Eigen::Vector3d::Constant(0.5), Eigen::Matrix3d::Identity())
                   .ok());
}

TEST_F(DeltaKinematicsTest, JointsBeyondTheirLimitsAreAnErrorNotAClamp) {
  Result<Eigen::Vector3d> p = kin.forward(Eigen::Vector3d(0.2, 1.6, 0.2));
  ASSERT_FALSE(p.ok());
  EXPECT_EQ(p.error().code, ErrorCode::kJointLimit);
  EXPECT_NE(p.error().message.find("outside"), std::string::npos);
  EXPECT_FALSE(kin.withinJointLimits(Eigen::Vector3d(-0.6, 0.0, 0.0)));
  EXPECT_TRUE(kin.withinJointLimits(Eigen::Vector3d(-0.5, 1.5, 0.0)));
}

TEST_F(DeltaKinematicsTest, UnreachableTargetsAreAnError) {
  for (const Eigen::Vector3d& target :
       {Eigen::Vector3d(0.0, 0.0, -1.0), Eigen::Vector3d(0.5, 0.0, -0.15),
        Eigen::Vector3d(0.0, 0.0, 0.3)}) {
    Result<Eigen::Vector3d> th = kin.inverse(target);
    ASSERT_FALSE(th.ok()) << target.transpose();
    EXPECT_TRUE(th.error().code == ErrorCode::kUnreachable ||
                th.error().code == ErrorCode::kJointLimit);
  }
  EXPECT_EQ(kin.inverse(Eigen::Vector3d(0.0, 0.0, -1.0)).error().code, ErrorCode::kUnreachable);
  EXPECT_FALSE(armControlLaw(kin, Eigen::Vector3d(0, 0, -1.0), Eigen::Vector3d::Zero(),
                             Eigen::Vector3d::Constant(0.5), Eigen::Matrix3d::Identity())
                   .ok());
}

TEST_F(DeltaKinematicsTest, TargetNeedingAJointBeyondItsLimitIsAJointLimitError) {
  // Directly below at a shallow depth the arms would have to swing up past theta_min.
  DeltaGeometry tight = g;
  tight.theta_min_rad = 0.3;
  const DeltaKinematics k(tight);
  const Eigen::Vector3d p = *kin.forward(Eigen::Vector3d::Constant(0.1));
  Result<Eigen::Vector3d> th = k.inverse(p);
  ASSERT_FALSE(th.ok());
  EXPECT_EQ(th.error().code, ErrorCode::kJointLimit);
}

TEST(DeltaGeometryTest, ValidateNamesTheBadKey) {
  DeltaGeometry g;
  EXPECT_TRUE(g.validate().empty());
  g.forearm_m = -0.1;
  EXPECT_NE(g.validate().find("delta.forearm_m"), std::string::npos);
  g = DeltaGeometry();
  g.theta_min_rad = 2.0;
  EXPECT_NE(g.validate().find("theta_min_rad"), std::string::npos);
  g = DeltaGeometry();
  g.base_radius_m = std::numeric_limits<double>::quiet_NaN();
  EXPECT_NE(g.validate().find("delta.base_radius_m"), std::string::npos);
}

}  // namespace
}  // namespace flyaware
