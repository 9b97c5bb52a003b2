#include "flyaware/core/rate_augmentation.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <limits>

namespace flyaware {
namespace {

const Eigen::Matrix3d kJ = Eigen::Vector3d(0.0092, 0.0105, 0.0147).asDiagonal();

// J w_dot = tau + d with a proportional rate loop; returns the estimate after `seconds`.
template <typename Augmentation>
Eigen::Vector3d estimateConstantDisturbance(Augmentation& aug, const Eigen::Vector3d& d,
                                            Eigen::Vector3d* w_out) {
  Eigen::Vector3d w = Eigen::Vector3d::Zero(), extra = Eigen::Vector3d::Zero();
  const double dt = 0.002;
  for (int k = 0; k < 2000; ++k) {
    const Eigen::Vector3d tau = 0.3 * (Eigen::Vector3d(0.2, -0.1, 0.0) - w) + extra;
    extra = aug.update(w, tau, dt);  // compensation for the next cycle
    w += dt * kJ.inverse() * (tau + d);
  }
  *w_out = w;
  return -extra;
}

TEST(L1AugmentationTest, EstimatesAndCancelsAConstantTorque) {
  L1RotationalAugmentation l1(kJ);
  const Eigen::Vector3d d(0.05, -0.03, 0.01);
  Eigen::Vector3d w;
  const Eigen::Vector3d est = estimateConstantDisturbance(l1, d, &w);
  // The Euler predictor with piecewise-constant adaptation carries a bias of ~|A_s| T (2 %).
  EXPECT_LT((est - d).norm(), 0.03 * d.norm());
  EXPECT_LT((w - Eigen::Vector3d(0.2, -0.1, 0.0)).norm(), 0.01);  // no steady error left
}

TEST(DobTest, EstimatesAndCancelsAConstantTorque) {
  RotationalDisturbanceObserver dob(kJ);
  const Eigen::Vector3d d(0.05, -0.03, 0.01);
  Eigen::Vector3d w;
  const Eigen::Vector3d est = estimateConstantDisturbance(dob, d, &w);
  EXPECT_LT((est - d).norm(), 2e-3);
  EXPECT_LT((w - Eigen::Vector3d(0.2, -0.1, 0.0)).norm(), 0.01);
}

TEST(AugmentationTest, BadInputHoldsTheCompensation) {
  L1RotationalAugmentation l1(kJ);
  RotationalDisturbanceObserver dob(kJ);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (int k = 0; k < 10; ++k) {
    l1.update(Eigen::Vector3d(0.1, 0, 0), Eigen::Vector3d::Zero(), 0.002);
    dob.update(Eigen::Vector3d(0.1 * k, 0, 0), Eigen::Vector3d::Zero(), 0.002);
  }
  const Eigen::Vector3d l1_before =
      l1.update(Eigen::Vector3d(0.1, 0, 0), Eigen::Vector3d::Zero(), 0.002);
  EXPECT_EQ(l1.update(Eigen::Vector3d(nan, 0, 0), Eigen::Vector3d::Zero(), 0.002), l1_before);
  EXPECT_EQ(l1.update(Eigen::Vector3d(0.1, 0, 0), Eigen::Vector3d::Zero(), 0.0), l1_before);
  const Eigen::Vector3d dob_before = -dob.disturbance();
  EXPECT_EQ(dob.update(Eigen::Vector3d::Zero(), Eigen::Vector3d(nan, 0, 0), 0.002), dob_before);
  EXPECT_TRUE(L1Params().validate().empty());
  L1Params bad;
  bad.A_s.x() = 1.0;
  EXPECT_NE(bad.validate().find("l1.A_s"), std::string::npos);
}

}  // namespace
}  // namespace flyaware
