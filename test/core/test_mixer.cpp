#include "flyaware/core/mixer.h"

#include <gtest/gtest.h>

#include <limits>

namespace flyaware {
namespace {

TEST(MixerTest, HoverGivesEqualSpeedsAndTheDemandedWrench) {
  Mixer mixer;
  const MixerOutput out = mixer.mix(1.379 * 9.81, Eigen::Vector3d::Zero());
  for (double w : out.speed_rad_s)
    EXPECT_NEAR(w, 1364.3, 0.1);
  EXPECT_FALSE(out.thrust_saturated);
}

TEST(MixerTest, UnsaturatedDemandIsDeliveredExactly) {
  Mixer mixer;
  const Eigen::Vector3d tau(0.1, -0.05, 0.02);
  const MixerOutput out = mixer.mix(15.0, tau);
  const Eigen::Vector4d w = mixer.wrench(out.speed_rad_s);
  EXPECT_NEAR(w[0], 15.0, 1e-9);
  EXPECT_LT((w.tail<3>() - tau).norm(), 1e-9);
  EXPECT_EQ(out.saturated_positive + out.saturated_negative, Eigen::Vector3d::Zero());
  // Positive roll: the left rotors (2, 3 at +y) spin faster.
  EXPECT_GT(out.speed_rad_s[1] + out.speed_rad_s[2], out.speed_rad_s[0] + out.speed_rad_s[3]);
}

TEST(MixerTest, SaturationKeepsRollAndPitchBeforeYaw) {
  Mixer mixer;
  const Eigen::Vector3d tau(0.5, 0.3, 1.0);  // the yaw demand is far beyond authority
  const MixerOutput out = mixer.mix(15.0, tau);
  const Eigen::Vector4d w = mixer.wrench(out.speed_rad_s);
  EXPECT_LT(std::abs(w[1] - 0.5), 1e-6);
  EXPECT_LT(std::abs(w[2] - 0.3), 1e-6);
  EXPECT_LT(w[3], 1.0);
  EXPECT_EQ(out.saturated_positive.z(), 1.0);
  EXPECT_EQ(out.saturated_positive.x(), 0.0);
}

TEST(MixerTest, ThrustGivesWayToAttitude) {
  Mixer mixer;
  const MixerOutput out = mixer.mix(44.0, Eigen::Vector3d(0.5, 0.0, 0.0));  // near full thrust
  const Eigen::Vector4d w = mixer.wrench(out.speed_rad_s);
  EXPECT_LT(std::abs(w[1] - 0.5), 1e-6);
  EXPECT_TRUE(out.thrust_saturated);
  EXPECT_LT(w[0], 44.0);
}

TEST(MixerTest, ExcessiveRollIsScaledAndFlagged) {
  Mixer mixer;
  const Eigen::Vector3d authority = mixer.torqueAuthority();
  const MixerOutput out = mixer.mix(20.0, Eigen::Vector3d(-2.0 * authority.x(), 0.0, 0.0));
  EXPECT_EQ(out.saturated_negative.x(), 1.0);
  for (double w : out.speed_rad_s) {
    EXPECT_GE(w, 100.0);
    EXPECT_LE(w, 2500.0);
  }
}

TEST(MixerTest, NonFiniteDemandHoldsTheLastOutput) {
  Mixer mixer;
  const MixerOutput good = mixer.mix(14.0, Eigen::Vector3d::Zero());
  const MixerOutput held =
      mixer.mix(std::numeric_limits<double>::quiet_NaN(), Eigen::Vector3d::Zero());
  EXPECT_EQ(held.speed_rad_s, good.speed_rad_s);
}

}  // namespace
}  // namespace flyaware
