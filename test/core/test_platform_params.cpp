#include "flyaware/core/platform_params.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <limits>

namespace flyaware {
namespace {

TEST(PlatformParamsTest, DefaultsAreThePapersAndValid) {
  const PlatformParams p;
  EXPECT_TRUE(p.validate().empty()) << p.validate();
  EXPECT_DOUBLE_EQ(p.mass_kg, 1.379);
  EXPECT_DOUBLE_EQ(p.inertia_kg_m2(0, 0), 0.0092);
  EXPECT_DOUBLE_EQ(p.inertia_kg_m2(1, 1), 0.0105);
  EXPECT_DOUBLE_EQ(p.inertia_kg_m2(2, 2), 0.0147);
  EXPECT_DOUBLE_EQ(p.kk_bounds.y(), 3.79);
  EXPECT_FALSE(p.arm_mass.include);
}

TEST(PlatformParamsTest, ValidateNamesEachBadKey) {
  PlatformParams p;
  p.mass_kg = -1.0;
  EXPECT_NE(p.validate().find("mass_kg"), std::string::npos);
  p = PlatformParams();
  p.inertia_kg_m2(0, 1) = 0.01;
  EXPECT_NE(p.validate().find("inertia_kg_m2"), std::string::npos);
  p = PlatformParams();
  p.p_mb_m.x() = std::numeric_limits<double>::infinity();
  EXPECT_NE(p.validate().find("p_MB_m"), std::string::npos);
  p = PlatformParams();
  p.kk_bounds.z() = 0.5;
  EXPECT_NE(p.validate().find("kk_bounds"), std::string::npos);
  p = PlatformParams();
  p.delta.upper_arm_m = 0.0;
  EXPECT_NE(p.validate().find("delta.upper_arm_m"), std::string::npos);
  p = PlatformParams();
  p.arm_mass.forearm_kg = -0.01;
  EXPECT_NE(p.validate().find("arm_mass.forearm_kg"), std::string::npos);
  p = PlatformParams();
  p.arm_mass.reference_theta_rad.x() = 3.0;
  EXPECT_NE(p.validate().find("arm_mass.reference_theta_rad"), std::string::npos);
}

TEST(MatrixChecksTest, SymmetricPositiveDefinite) {
  EXPECT_TRUE(isSymmetricPositiveDefinite(Eigen::Vector3d(1, 2, 3).asDiagonal()));
  EXPECT_FALSE(isSymmetricPositiveDefinite(Eigen::Vector3d(1, 0, 3).asDiagonal()));
  EXPECT_FALSE(isSymmetricPositiveDefinite(Eigen::Vector3d(1, -2, 3).asDiagonal()));
  EXPECT_FALSE(isSymmetricPositiveDefinite(Eigen::Matrix3d::Zero()));
  Eigen::Matrix3d m = Eigen::Matrix3d::Identity();
  m(0, 2) = 0.1;
  EXPECT_FALSE(isSymmetricPositiveDefinite(m));
  m(2, 0) = 0.1;
  EXPECT_TRUE(isSymmetricPositiveDefinite(m));
  m(1, 1) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(isSymmetricPositiveDefinite(m));
}

TEST(MatrixChecksTest, Rotation) {
  EXPECT_TRUE(isRotation(Eigen::Matrix3d::Identity()));
  EXPECT_TRUE(
      isRotation(Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 1, 0).normalized()).toRotationMatrix()));
  EXPECT_FALSE(isRotation(Eigen::Vector3d(1, 1, -1).asDiagonal()));  // a reflection
  EXPECT_FALSE(isRotation(2.0 * Eigen::Matrix3d::Identity()));
}

}  // namespace
}  // namespace flyaware
