// The px4_bridge's conversions between the link's telemetry and ROS messages: each field lands
// where REP-103/105 and the message definitions put it.
#include "flyaware/ros/px4_ros.h"

#include <gtest/gtest.h>

namespace flyaware {
namespace {

const ros::Time kStamp(12.5);

TEST(Px4Ros, ImuCarriesForceAndRatesWithoutOrientation) {
  px4::Imu s;
  s.accel_flu = {0.1, -0.2, 9.8};
  s.gyro_flu = {0.01, 0.02, -0.03};
  const sensor_msgs::Imu m = toImuMsg(s, kStamp);
  EXPECT_EQ(m.header.stamp, kStamp);
  EXPECT_EQ(m.header.frame_id, "base_link");
  EXPECT_EQ(m.orientation_covariance[0], -1.0);
  EXPECT_DOUBLE_EQ(m.linear_acceleration.y, -0.2);
  EXPECT_DOUBLE_EQ(m.linear_acceleration.z, 9.8);
  EXPECT_DOUBLE_EQ(m.angular_velocity.z, -0.03);
}

TEST(Px4Ros, AttitudeCarriesOrientationAndRatesWithoutAcceleration) {
  px4::Attitude a;
  a.q_enu_flu = Eigen::Quaterniond(Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()));
  a.rates_flu = {0.4, 0.5, 0.6};
  const sensor_msgs::Imu m = toAttitudeMsg(a, kStamp);
  EXPECT_EQ(m.linear_acceleration_covariance[0], -1.0);
  EXPECT_NEAR(m.orientation.w, std::cos(0.15), 1e-12);
  EXPECT_NEAR(m.orientation.z, std::sin(0.15), 1e-12);
  EXPECT_DOUBLE_EQ(m.angular_velocity.x, 0.4);
}

TEST(Px4Ros, OdometryRoundTripsThroughTheMessage) {
  px4::Odometry o;
  o.p_enu = {1.0, 2.0, 3.0};
  o.q_enu_flu = Eigen::Quaterniond(Eigen::AngleAxisd(-0.7, Eigen::Vector3d(1, 2, 3).normalized()));
  o.v_flu = {0.1, 0.2, 0.3};
  o.w_flu = {-0.1, -0.2, -0.3};
  const nav_msgs::Odometry m = toOdometryMsg(o, kStamp);
  EXPECT_EQ(m.header.frame_id, "px4_odom");
  EXPECT_EQ(m.child_frame_id, "base_link");  // the twist is in the body
  const px4::Odometry back = fromOdometryMsg(m);
  EXPECT_DOUBLE_EQ(back.t_s, 12.5);
  EXPECT_TRUE(back.p_enu.isApprox(o.p_enu));
  EXPECT_TRUE(back.q_enu_flu.isApprox(o.q_enu_flu));
  EXPECT_TRUE(back.v_flu.isApprox(o.v_flu));
  EXPECT_TRUE(back.w_flu.isApprox(o.w_flu));
}

TEST(Px4Ros, EscSpeedsKeepTheRotorOrder) {
  px4::EscSpeeds e;
  e.speed_rad_s = {100.0, 200.0, 300.0, 400.0};
  const MotorSpeeds m = toMotorSpeedsMsg(e, kStamp);
  ASSERT_EQ(m.speed_rad_s.size(), 4u);
  EXPECT_EQ(m.speed_rad_s[0], 100.0);
  EXPECT_EQ(m.speed_rad_s[3], 400.0);
}

TEST(Px4Ros, StatusCarriesTheLinkAndTheCounters) {
  px4::LinkStatus s;
  s.link_alive = true;
  s.offboard = true;
  s.kk_written = {1.5, 1.6, 1.1};
  s.param_failures = 2;
  s.error = "MC_ROLLRATE_K not confirmed";
  mavlink::FrameParser::Counters c;
  c.frames = 40;
  c.crc_errors = 3;
  const Px4Status m = toPx4StatusMsg(s, c, kStamp);
  EXPECT_TRUE(m.link_alive);
  EXPECT_FALSE(m.armed);
  EXPECT_TRUE(m.offboard);
  EXPECT_DOUBLE_EQ(m.kk_written.y, 1.6);
  EXPECT_EQ(m.param_failures, 2u);
  EXPECT_EQ(m.frames_in, 40u);
  EXPECT_EQ(m.crc_errors, 3u);
  EXPECT_EQ(m.error, s.error);
}

}  // namespace
}  // namespace flyaware
