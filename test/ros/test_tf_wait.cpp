// lookupTransformWall: waits for a transform in wall time, so a node that holds the lockstep
// simulator (ROS time frozen) still gets one that comes in late, and gives up on one that never
// comes with an error naming the frames. No ROS master needed.
#include <gtest/gtest.h>
#include <ros/time.h>
#include <tf2_ros/buffer.h>

#include <chrono>
#include <thread>

#include "flyaware/ros/tf_wait.h"

namespace flyaware {
namespace {

geometry_msgs::TransformStamped worldToObject(double x) {
  geometry_msgs::TransformStamped t;
  t.header.frame_id = "world";
  t.child_frame_id = "object";
  t.transform.translation.x = x;
  t.transform.rotation.w = 1.0;
  return t;
}

class TfWaitTest : public ::testing::Test {
 protected:
  void SetUp() override {
    ros::Time::init();
    ros::Time::setNow(ros::Time(10.0));  // simulated time that stands still, as in a held tick
  }
};

TEST_F(TfWaitTest, ATransformThatComesInLateIsWaitedForWhileRosTimeStandsStill) {
  tf2_ros::Buffer buffer;
  std::thread late([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    buffer.setTransform(worldToObject(1.25), "test", /*is_static=*/true);
  });
  std::string error;
  const auto t = lookupTransformWall(buffer, "world", "object", ros::Time(0), 10.0, &error);
  late.join();
  ASSERT_TRUE(t.has_value()) << error;
  EXPECT_DOUBLE_EQ(t->transform.translation.x, 1.25);
  EXPECT_EQ(ros::Time::now(), ros::Time(10.0));  // it did not need the clock to move
}

TEST_F(TfWaitTest, AStampedLookupInterpolatesBetweenSamples) {
  tf2_ros::Buffer buffer;
  for (const auto& [stamp, x] : {std::pair{9.0, 0.0}, std::pair{9.02, 2.0}}) {
    geometry_msgs::TransformStamped t = worldToObject(x);
    t.header.stamp = ros::Time(stamp);
    buffer.setTransform(t, "test");
  }
  const auto t = lookupTransformWall(buffer, "world", "object", ros::Time(9.01), 0.0);
  ASSERT_TRUE(t.has_value());
  EXPECT_NEAR(t->transform.translation.x, 1.0, 1e-9);
}

TEST_F(TfWaitTest, AMissingTransformGivesAnErrorNamingTheFrames) {
  tf2_ros::Buffer buffer;
  std::string error;
  const auto t = lookupTransformWall(buffer, "world", "camera_color_optical_frame", ros::Time(0),
                                     0.05, &error);
  EXPECT_FALSE(t.has_value());
  EXPECT_NE(error.find("world"), std::string::npos) << error;
  EXPECT_NE(error.find("camera_color_optical_frame"), std::string::npos) << error;
  EXPECT_NE(error.find("wall time"), std::string::npos) << error;
}

}  // namespace
}  // namespace flyaware
