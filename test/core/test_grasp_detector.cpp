#include <gtest/gtest.h>

#include <cmath>

#include "flyaware/core/post_grasp.h"

namespace flyaware {
namespace {

Eigen::Vector3d down(double n) {
  return Eigen::Vector3d(0, 0, -n);
}

TEST(GraspDetectorTest, ConfirmsAPersistentLoadAfterTheHoldTime) {
  GraspDetector det;
  double t = 0.0;
  for (; t < 1.0; t += 0.01)
    EXPECT_EQ(det.update(t, down(0.05)), GraspState::kFree);
  for (; t < 1.49; t += 0.01)
    EXPECT_NE(det.update(t, down(2.15)), GraspState::kGrasped);  // 219 g
  for (; t < 1.6; t += 0.01)
    det.update(t, down(2.15));
  EXPECT_EQ(det.state(), GraspState::kGrasped);
  EXPECT_NEAR(det.graspTime(), 1.0, 0.011);
}

TEST(GraspDetectorTest, ShortSpikesGustsAndAggressiveMovesAreNoGrasp) {
  GraspDetector det;
  double t = 0.0;
  // A 0.3 s vertical spike (an aggressive climb transient) is too short.
  for (; t < 0.3; t += 0.01)
    det.update(t, down(3.0));
  for (; t < 2.0; t += 0.01)
    EXPECT_NE(det.update(t, down(0.1)), GraspState::kGrasped);
  // A lateral gust of 5 m/s (about 1 N sideways) does not load the vertical axis.
  for (; t < 5.0; t += 0.01) {
    EXPECT_EQ(det.update(t, Eigen::Vector3d(0.0, 1.0 + 0.5 * std::sin(7.0 * t),
                                            0.15 * std::sin(13.0 * t))),
              GraspState::kFree);
  }
  // Hover noise of the DOB force (0.1 N RMS) never crosses the threshold.
  for (; t < 8.0; t += 0.01)
    EXPECT_EQ(det.update(t, down(0.3 * std::sin(31.0 * t))), GraspState::kFree);
}

TEST(GraspDetectorTest, DetectsTheLightestObjectAndItsRelease) {
  GraspDetector det;
  double t = 0.0;
  const double tissue_box = 0.120 * 9.81;  // the lightest payload: 1.18 N
  for (; t < 1.0; t += 0.01)
    det.update(t, down(tissue_box));
  ASSERT_EQ(det.state(), GraspState::kGrasped);
  for (; t < 1.3; t += 0.01)
    det.update(t, down(0.05));
  EXPECT_EQ(det.state(), GraspState::kReleasing);  // not yet: the drop must persist
  for (; t < 1.6; t += 0.01)
    det.update(t, down(0.05));
  EXPECT_EQ(det.state(), GraspState::kFree);
}

TEST(GraspDetectorTest, ParamsAreValidated) {
  GraspDetectorParams p;
  EXPECT_TRUE(p.validate().empty());
  p.release_threshold_n = 1.0;
  EXPECT_NE(p.validate().find("release_threshold_n"), std::string::npos);
}

}  // namespace
}  // namespace flyaware
