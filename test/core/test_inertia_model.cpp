#include "flyaware/core/inertia_model.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <Eigen/Eigenvalues>
#include <cmath>
#include <limits>

namespace flyaware {
namespace {

constexpr double kPi = 3.14159265358979323846;

Payload cubePayload(double mass, double edge, const Eigen::Vector3d& p_eo) {
  Payload p;
  p.mass_kg = mass;
  p.inertia_kg_m2 = mass * edge * edge / 6.0 * Eigen::Matrix3d::Identity();
  p.p_eo_m = p_eo;
  return p;
}

TEST(ObjectPriorTest, CubeOfWaterMatchesTheClosedForm) {
  Result<ObjectPrior> prior =
      objectPrior(Eigen::Vector3d::Constant(0.1), 1000.0, 1.0, Eigen::Vector3d::Ones());
  ASSERT_TRUE(prior.ok());
  EXPECT_NEAR(prior->box_volume_m3, 1e-3, 1e-15);
  EXPECT_NEAR(prior->mass_kg, 1.0, 1e-12);
  // Solid cube: I = m a^2 / 6 about every axis.
  EXPECT_LT((prior->inertia_kg_m2 - (0.01 / 6.0) * Eigen::Matrix3d::Identity()).norm(), 1e-15);
}

TEST(ObjectPriorTest, BoxUsesTheRightEdgesPerAxis) {
  const Eigen::Vector3d lwh(0.3, 0.2, 0.1);
  const ObjectPrior prior = *objectPrior(lwh, 500.0, 1.0, Eigen::Vector3d::Ones());
  const double m = 500.0 * 0.006;
  EXPECT_NEAR(prior.mass_kg, m, 1e-12);
  EXPECT_NEAR(prior.inertia_kg_m2(0, 0), m / 12.0 * (0.04 + 0.01), 1e-14);
  EXPECT_NEAR(prior.inertia_kg_m2(1, 1), m / 12.0 * (0.09 + 0.01), 1e-14);
  EXPECT_NEAR(prior.inertia_kg_m2(2, 2), m / 12.0 * (0.09 + 0.04), 1e-14);
}

TEST(ObjectPriorTest, CylinderFactorsGiveTheSolidCylinder) {
  const double r = 0.05, h = 0.16, rho = 800.0;
  const Eigen::Vector3d lwh(2 * r, 2 * r, h);
  const ShapeFactors f = *analyticShapeFactors(ShapeClass::kCylinder, lwh);
  EXPECT_NEAR(f.beta, kPi / 4.0, 1e-15);
  EXPECT_NEAR(f.alpha.z(), 0.75, 1e-12);
  const ObjectPrior prior = *objectPrior(lwh, rho, f.beta, f.alpha);
  const double m = rho * kPi * r * r * h;
  EXPECT_NEAR(prior.mass_kg, m, 1e-12);
  EXPECT_NEAR(prior.inertia_kg_m2(2, 2), 0.5 * m * r * r, 1e-14);
  EXPECT_NEAR(prior.inertia_kg_m2(0, 0), m * (3 * r * r + h * h) / 12.0, 1e-14);
  EXPECT_NEAR(prior.inertia_kg_m2(1, 1), m * (3 * r * r + h * h) / 12.0, 1e-14);
}

TEST(ObjectPriorTest, SphereFactorsGiveTheSolidSphere) {
  const double r = 0.04, rho = 7800.0;
  const Eigen::Vector3d lwh = Eigen::Vector3d::Constant(2 * r);
  const ShapeFactors f = *analyticShapeFactors(ShapeClass::kSphere, lwh);
  EXPECT_NEAR(f.beta, kPi / 6.0, 1e-15);
  EXPECT_LT((f.alpha - Eigen::Vector3d::Constant(0.6)).norm(), 1e-12);
  const ObjectPrior prior = *objectPrior(lwh, rho, f.beta, f.alpha);
  const double m = rho * 4.0 / 3.0 * kPi * r * r * r;
  EXPECT_NEAR(prior.mass_kg, m, 1e-12);
  EXPECT_LT((prior.inertia_kg_m2 - 0.4 * m * r * r * Eigen::Matrix3d::Identity()).norm(), 1e-14);
}

TEST(ObjectPriorTest, BadInputIsRejected) {
  const Eigen::Vector3d ones = Eigen::Vector3d::Ones();
  const Eigen::Vector3d size(0.1, 0.1, 0.1);
  EXPECT_FALSE(objectPrior(size, -1.0, 1.0, ones).ok());
  EXPECT_FALSE(objectPrior(size, 0.0, 1.0, ones).ok());
  EXPECT_FALSE(objectPrior(Eigen::Vector3d(0.1, -0.1, 0.1), 100.0, 1.0, ones).ok());
  EXPECT_FALSE(objectPrior(Eigen::Vector3d(0.1, std::numeric_limits<double>::quiet_NaN(), 0.1),
                           100.0, 1.0, ones)
                   .ok());
  EXPECT_FALSE(objectPrior(size, 100.0, 0.0, ones).ok());
  EXPECT_FALSE(objectPrior(size, 100.0, 1.0, Eigen::Vector3d(1.0, -1.0, 1.0)).ok());
  EXPECT_FALSE(analyticShapeFactors(ShapeClass::kBox, Eigen::Vector3d::Zero()).ok());
  EXPECT_FALSE(parseShape("cone").ok());
  EXPECT_EQ(*parseShape("cylinder"), ShapeClass::kCylinder);
}

TEST(MoiScalingTest, ScalesWithTheMassRatio) {
  const Eigen::Matrix3d J = Eigen::Vector3d(1.0, 2.0, 3.0).asDiagonal();
  Result<Eigen::Matrix3d> scaled = scaleInertiaToMass(J, 0.2, 0.25);
  ASSERT_TRUE(scaled.ok());
  EXPECT_LT((*scaled - 1.25 * J).norm(), 1e-14);
  EXPECT_FALSE(scaleInertiaToMass(J, 0.0, 0.25).ok());
  EXPECT_FALSE(scaleInertiaToMass(J, 0.2, -0.1).ok());
}

class InertiaModelTest : public ::testing::Test {
 protected:
  PlatformParams platform;
};

TEST_F(InertiaModelTest, UnloadedGainIsIdentity) {
  const InertiaModel model(platform);
  for (const Eigen::Vector3d& th :
       {Eigen::Vector3d(0.0, 0.0, 0.0), Eigen::Vector3d(0.2, 1.0, 0.6)}) {
    Result<InertiaModel::Update> u = model.update(th, std::nullopt);
    ASSERT_TRUE(u.ok()) << u.error().message;
    EXPECT_LT((u->gain.K_k - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff(), 1e-14);
    EXPECT_FALSE(u->gain.clamped);
    EXPECT_DOUBLE_EQ(u->system.mass_kg, platform.mass_kg);
    EXPECT_LT((u->system.com_m_m - platform.p_mb_m).norm(), 1e-15);
  }
}

TEST_F(InertiaModelTest, TwoPointMassesGiveTheReducedMassInertia) {
  // m_a and m_o as (nearly) point masses a distance D apart along z: J_xx = J_yy = mu D^2.
  platform.inertia_kg_m2 = 1e-12 * Eigen::Matrix3d::Identity();
  platform.kk_bounds = Eigen::Vector3d::Constant(1e12);
  const InertiaModel model(platform);
  const Eigen::Vector3d th = Eigen::Vector3d::Constant(0.5);
  const Eigen::Vector3d p_e = *model.kinematics().forward(th);
  Payload point;
  point.mass_kg = 0.3;
  point.inertia_kg_m2 = 1e-12 * Eigen::Matrix3d::Identity();
  point.p_eo_m = Eigen::Vector3d(0.0, 0.0, -0.04);
  const SystemMassProperties s = *model.systemInertiaAt(th, p_e, point);
  const double D = platform.p_mb_m.z() - (p_e.z() - 0.04);
  const double m_a = platform.mass_kg, m_o = 0.3;
  const double mu = m_a * m_o / (m_a + m_o);
  EXPECT_NEAR(s.mass_kg, m_a + m_o, 1e-15);
  EXPECT_NEAR(s.com_m_m.z(), (m_a * platform.p_mb_m.z() + m_o * (p_e.z() - 0.04)) / (m_a + m_o),
              1e-15);
  EXPECT_NEAR(s.inertia_kg_m2(0, 0), mu * D * D, 1e-11);
  EXPECT_NEAR(s.inertia_kg_m2(1, 1), mu * D * D, 1e-11);
  EXPECT_NEAR(s.inertia_kg_m2(2, 2), 0.0, 1e-11);
}

TEST_F(InertiaModelTest, HandComputedParallelAxisCase) {
  // m_a = 1 kg at O_B = (0, 0, 0.05) with J_a = diag(0.01, 0.02, 0.03); a 0.5 kg object with
  // J_o = diag(0.001, 0.002, 0.003) at ^M p_O = (0.03, 0, -0.10) (given p_E directly).
  // c_t = (1 * (0, 0, 0.05) + 0.5 * (0.03, 0, -0.10)) / 1.5 = (0.01, 0, 0).
  // d_a = c_t - O_B = (0.01, 0, -0.05); d_o = c_t - p_O = (-0.02, 0, 0.10).
  // J_t = J_a + J_o + 1 [(0.0026) I - d_a d_a^T] + 0.5 [(0.0104) I - d_o d_o^T]:
  //   xx = 0.01 + 0.001 + (0.0026 - 0.0001) + 0.5 (0.0104 - 0.0004)   = 0.0185
  //   yy = 0.02 + 0.002 + 0.0026 + 0.5 * 0.0104                       = 0.0298
  //   zz = 0.03 + 0.003 + (0.0026 - 0.0025) + 0.5 (0.0104 - 0.0100)   = 0.0333
  //   xz = 0 - 1 (0.01 * -0.05) - 0.5 (-0.02 * 0.10)                  = 0.0015
  platform.mass_kg = 1.0;
  platform.inertia_kg_m2 = Eigen::Vector3d(0.01, 0.02, 0.03).asDiagonal();
  platform.p_mb_m = Eigen::Vector3d(0.0, 0.0, 0.05);
  const InertiaModel model(platform);
  Payload o;
  o.mass_kg = 0.5;
  o.inertia_kg_m2 = Eigen::Vector3d(0.001, 0.002, 0.003).asDiagonal();
  o.p_eo_m = Eigen::Vector3d(0.0, 0.0, -0.02);
  const Eigen::Vector3d p_e(0.03, 0.0, -0.08);
  const SystemMassProperties s = *model.systemInertiaAt(Eigen::Vector3d::Constant(0.5), p_e, o);
  EXPECT_NEAR(s.mass_kg, 1.5, 1e-15);
  EXPECT_LT((s.com_m_m - Eigen::Vector3d(0.01, 0.0, 0.0)).norm(), 1e-15);
  Eigen::Matrix3d expected;
  expected << 0.0185, 0.0, 0.0015, 0.0, 0.0298, 0.0, 0.0015, 0.0, 0.0333;
  EXPECT_LT((s.inertia_kg_m2 - expected).cwiseAbs().maxCoeff(), 1e-15);
}

TEST_F(InertiaModelTest, ObjectInertiaIsRotatedIntoBodyAxes) {
  platform.kk_bounds = Eigen::Vector3d::Constant(100.0);
  const InertiaModel model(platform);
  Payload o = cubePayload(0.2, 0.1, Eigen::Vector3d::Zero());
  o.inertia_kg_m2 = Eigen::Vector3d(0.001, 0.004, 0.002).asDiagonal();
  const Eigen::Vector3d th = Eigen::Vector3d::Constant(0.6);
  const SystemMassProperties aligned = model.update(th, o)->system;
  o.R_eo = Eigen::AngleAxisd(kPi / 2.0, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const SystemMassProperties turned = model.update(th, o)->system;
  // A quarter turn about z swaps the object's x and y moments.
  EXPECT_NEAR(turned.inertia_kg_m2(0, 0) - aligned.inertia_kg_m2(0, 0), 0.003, 1e-12);
  EXPECT_NEAR(turned.inertia_kg_m2(1, 1) - aligned.inertia_kg_m2(1, 1), -0.003, 1e-12);
  EXPECT_NEAR(turned.inertia_kg_m2(2, 2), aligned.inertia_kg_m2(2, 2), 1e-12);
}

TEST_F(InertiaModelTest, SystemInertiaIsSymmetricPositiveDefiniteEverywhere) {
  const InertiaModel model(platform);
  int checked = 0;
  for (double a = 0.0; a <= 1.4; a += 0.35) {
    for (double b = 0.0; b <= 1.4; b += 0.35) {
      for (double c = 0.0; c <= 1.4; c += 0.35) {
        Payload o =
            cubePayload(0.1 + 0.1 * (checked % 4), 0.12, Eigen::Vector3d(0.01, -0.02, -0.06));
        o.R_eo = Eigen::AngleAxisd(0.3 * checked, Eigen::Vector3d(1, 2, 3).normalized())
                     .toRotationMatrix();
        Result<InertiaModel::Update> u = model.update(Eigen::Vector3d(a, b, c), o);
        if (!u)
          continue;
        const Eigen::Matrix3d& J = u->system.inertia_kg_m2;
        EXPECT_LT((J - J.transpose()).cwiseAbs().maxCoeff(), 1e-15);
        EXPECT_GT(Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(J).eigenvalues().minCoeff(), 0.0);
        EXPECT_TRUE((u->gain.diag_raw.array() >= 1.0).all());
        ++checked;
      }
    }
  }
  EXPECT_GT(checked, 50);
}

TEST_F(InertiaModelTest, GainIsClampedToTheBoundsAndFlagged) {
  const InertiaModel model(platform);
  const Payload heavy = cubePayload(1.5, 0.2, Eigen::Vector3d(0.0, 0.0, -0.1));
  Result<InertiaModel::Update> u = model.update(Eigen::Vector3d::Constant(1.2), heavy);
  ASSERT_TRUE(u.ok());
  EXPECT_TRUE(u->gain.clamped);
  EXPECT_TRUE((u->gain.diag.array() <= platform.kk_bounds.array()).all());
  EXPECT_GT(u->gain.diag_raw.x(), platform.kk_bounds.x());
  const Payload light = cubePayload(0.05, 0.05, Eigen::Vector3d(0.0, 0.0, -0.025));
  EXPECT_FALSE(model.update(Eigen::Vector3d::Constant(0.3), light)->gain.clamped);
}

TEST_F(InertiaModelTest, BadPayloadIsRejected) {
  const InertiaModel model(platform);
  const Eigen::Vector3d th = Eigen::Vector3d::Constant(0.5);
  Payload p = cubePayload(0.2, 0.1, Eigen::Vector3d::Zero());
  p.mass_kg = -0.2;
  EXPECT_FALSE(model.update(th, p).ok());
  p = cubePayload(0.2, 0.1, Eigen::Vector3d::Zero());
  p.inertia_kg_m2(0, 1) = 0.5;  // not symmetric
  EXPECT_FALSE(model.update(th, p).ok());
  p = cubePayload(0.2, 0.1, Eigen::Vector3d::Zero());
  p.inertia_kg_m2(2, 2) = -1e-3;  // not positive definite
  EXPECT_FALSE(model.update(th, p).ok());
  p = cubePayload(0.2, 0.1, Eigen::Vector3d::Zero());
  p.R_eo(0, 0) = 2.0;  // not a rotation
  EXPECT_FALSE(model.update(th, p).ok());
  p = cubePayload(0.2, 0.1, Eigen::Vector3d::Zero());
  EXPECT_FALSE(model.update(Eigen::Vector3d(0.5, 2.0, 0.5), p).ok());  // joint limit
}

TEST_F(InertiaModelTest, ArmMassOptionMovesTheArmFromItsReferenceConfiguration) {
  platform.arm_mass.include = true;
  const InertiaModel model(platform);
  const Eigen::Vector3d ref = platform.arm_mass.reference_theta_rad;
  const InertiaModel::Update at_ref = *model.update(ref, std::nullopt);
  EXPECT_LT((at_ref.gain.K_k - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LT((at_ref.system.com_m_m - platform.p_mb_m).norm(), 1e-15);
  const InertiaModel::Update moved = *model.update(Eigen::Vector3d(1.2, 0.1, 0.4), std::nullopt);
  EXPECT_DOUBLE_EQ(moved.system.mass_kg, platform.mass_kg);
  EXPECT_GT((moved.system.com_m_m - platform.p_mb_m).norm(), 1e-4);
  EXPECT_GT((moved.gain.K_k - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff(), 1e-4);
  // Off by default, as in the paper: the arm does not move the CoM.
  platform.arm_mass.include = false;
  const InertiaModel paper(platform);
  EXPECT_LT(
      (paper.update(Eigen::Vector3d(1.2, 0.1, 0.4), std::nullopt)->system.com_m_m - platform.p_mb_m)
          .norm(),
      1e-15);
}

// The worst-case gains of a 400 g, 20 cm cube, against figures computed by an independent
// script on the same geometry with O_B 5 cm above O_M (REFERENCE.md).
TEST(GainBoundsTest, SweepReproducesIndependentWorstCaseGains) {
  PlatformParams platform;
  platform.p_mb_m = Eigen::Vector3d(0.0, 0.0, 0.05);
  struct Case {
    double lo, hi;
    Eigen::Vector3d expected;
  };
  for (const Case& c : {Case{0.0, kPi / 2.0, Eigen::Vector3d(6.79, 6.08, 1.50)},
                        Case{-0.2, 1.1, Eigen::Vector3d(5.97, 5.35, 1.35)},
                        Case{0.0, 0.8, Eigen::Vector3d(5.08, 4.57, 1.24)}}) {
    Result<Eigen::Vector3d> worst = sweepGainBounds(platform, 0.4, 0.2, c.lo, c.hi, 21);
    ASSERT_TRUE(worst.ok()) << worst.error().message;
    EXPECT_LT((*worst - c.expected).cwiseAbs().maxCoeff(), 0.02)
        << "[" << c.lo << ", " << c.hi << "]: " << worst->transpose();
  }
}

}  // namespace
}  // namespace flyaware
