// The mujoco_sim node at its ROS boundary, in closed loop with the harness controller: sensor
// topics under the real drivers' names, camera info that matches the image, and a hover that
// reaches its setpoint. Waits on conditions (sim time), never on fixed sleeps.
#include <gtest/gtest.h>
#include <nav_msgs/Odometry.h>
#include <ros/ros.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <sensor_msgs/Imu.h>
#include <sensor_msgs/JointState.h>

#include <cmath>
#include <functional>

#include "wait_for.h"

#include "flyaware/SimStatus.h"

namespace {

using flyaware::test::waitFor;

class SimNodeTest : public ::testing::Test {
 protected:
  void SetUp() override {
    subs_.push_back(nh_.subscribe<sensor_msgs::Image>(
        "camera/color/image_raw", 5, [this](const sensor_msgs::ImageConstPtr& m) { color_ = m; }));
    subs_.push_back(nh_.subscribe<sensor_msgs::Image>(
        "camera/aligned_depth_to_color/image_raw", 5,
        [this](const sensor_msgs::ImageConstPtr& m) { depth_ = m; }));
    subs_.push_back(nh_.subscribe<sensor_msgs::CameraInfo>(
        "camera/color/camera_info", 5,
        [this](const sensor_msgs::CameraInfoConstPtr& m) { info_ = m; }));
    subs_.push_back(nh_.subscribe<sensor_msgs::Imu>(
        "imu/data_raw", 2000, [this](const sensor_msgs::ImuConstPtr& m) {
          if (imu_count_ == 0 || m->header.stamp != last_imu_)
            ++imu_count_;
          if (imu_count_ == 1)
            first_imu_ = m->header.stamp;
          last_imu_ = m->header.stamp;
          imu_ = m;
        }));
    subs_.push_back(nh_.subscribe<nav_msgs::Odometry>(
        "ground_truth/odom", 100, [this](const nav_msgs::OdometryConstPtr& m) { truth_ = m; }));
    subs_.push_back(nh_.subscribe<sensor_msgs::JointState>(
        "joint_states", 10, [this](const sensor_msgs::JointStateConstPtr& m) { joints_ = m; }));
    subs_.push_back(nh_.subscribe<flyaware::SimStatus>(
        "sim/status", 10, [this](const flyaware::SimStatusConstPtr& m) { status_ = m; }));
  }

  ros::NodeHandle nh_;
  std::vector<ros::Subscriber> subs_;
  sensor_msgs::ImageConstPtr color_, depth_;
  sensor_msgs::CameraInfoConstPtr info_;
  sensor_msgs::ImuConstPtr imu_;
  nav_msgs::OdometryConstPtr truth_;
  sensor_msgs::JointStateConstPtr joints_;
  flyaware::SimStatusConstPtr status_;
  int imu_count_ = 0;
  ros::Time first_imu_, last_imu_;
};

TEST_F(SimNodeTest, PublishesTheSensorsAndHoversToTheSetpoint) {
  ASSERT_TRUE(waitFor([&] { return color_ && depth_ && info_ && joints_ && status_; }, 120.0))
      << "no camera, joint states or status";
  EXPECT_EQ(color_->encoding, "rgb8");
  EXPECT_EQ(depth_->encoding, "16UC1");
  EXPECT_EQ(color_->header.frame_id, "camera_color_optical_frame");
  EXPECT_EQ(color_->width, 640u);
  EXPECT_EQ(depth_->height, 480u);
  EXPECT_EQ(info_->width, color_->width);
  const double fy = 240.0 / std::tan(0.5 * 42.5 * M_PI / 180.0);
  EXPECT_NEAR(info_->K[4], fy, 1e-6);
  EXPECT_NEAR(info_->K[2], 319.5, 1e-9);
  EXPECT_NEAR(info_->K[5], 239.5, 1e-9);
  ASSERT_EQ(joints_->name.size(), 6u);
  EXPECT_EQ(joints_->name[0], "servo1");
  EXPECT_EQ(status_->render_backend, "egl");

  // Closed loop: reach the setpoint (0.5, 0, 1.2) from (0, 0, 1) within 6 s of sim time.
  ASSERT_TRUE(waitFor([&] { return truth_ && truth_->header.stamp.toSec() >= 6.0; }, 180.0));
  const auto& p = truth_->pose.pose.position;
  EXPECT_NEAR(p.x, 0.5, 0.05);
  EXPECT_NEAR(p.y, 0.0, 0.05);
  EXPECT_NEAR(p.z, 1.2, 0.05);
  // IMU at 500 Hz of sim time, every tick answered (lockstep, no timeouts).
  const double span = (last_imu_ - first_imu_).toSec();
  EXPECT_NEAR((imu_count_ - 1) / span, 500.0, 5.0);
  EXPECT_NEAR(imu_->linear_acceleration.z, 9.81, 1.0);
  EXPECT_EQ(status_->lockstep_timeouts, 0u);
}

}  // namespace

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_sim_node");
  return RUN_ALL_TESTS();
}
