// lookupTransformWall: waits for a transform in wall time, so a node that holds the lockstep
// simulator (ROS time frozen) still gets one that comes in late, and gives up on one that never
// comes with an error naming the frames. No ROS master needed.
#include <gtest/gtest.h>
#include <ros/time.h>
#include <tf2_ros/buffer.h>

#include <cmath>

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
  int retries = 0;
  std::string error;
  // The transform comes in after the third try.
  const auto t = lookupTransformWall(buffer, "world", "object", ros::Time(0), 10.0, &error, [&] {
    if (++retries == 3)
      buffer.setTransform(worldToObject(1.25), "test", /*is_static=*/true);
  });
  ASSERT_TRUE(t.has_value()) << error;
  EXPECT_EQ(retries, 3);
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

// A lookup at the stamp of a sample: tf2 returns that sample as it is while it is the newest,
// but slerps it with the next one (ratio 0, which rounds) once that one is in. Which it does
// depended on when the lookup ran, so the pre-sensed object's pose differed in its last bits
// between runs of the same seed. The lookup waits for the next sample and always interpolates.
TEST_F(TfWaitTest, ALookupAtASamplesStampGivesTheSameBitsWhetherOrNotTheNextHasCome) {
  const auto sample = [](double stamp, double yaw) {
    geometry_msgs::TransformStamped t = worldToObject(1.0 + yaw);
    t.header.stamp = ros::Time(stamp);
    t.transform.rotation.z = std::sin(0.5 * yaw);
    t.transform.rotation.w = std::cos(0.5 * yaw);
    t.transform.rotation.x = 1e-3;  // (not normalized exactly: tf2 takes it as it comes)
    return t;
  };
  tf2_ros::Buffer early, late;
  for (tf2_ros::Buffer* b : {&early, &late}) {
    b->setTransform(sample(6.49, 0.30), "test");
    b->setTransform(sample(6.50, 0.31), "test");
  }
  late.setTransform(sample(6.51, 0.32), "test");
  // The next sample reaches `early` only after its lookup has tried without it.
  int retries = 0;
  std::string error;
  const auto a = lookupTransformWall(early, "world", "object", ros::Time(6.50), 10.0, &error, [&] {
    if (retries++ == 0)
      early.setTransform(sample(6.51, 0.32), "test");
  });
  EXPECT_EQ(retries, 1);  // it waited for the next sample, then answered
  const auto b = lookupTransformWall(late, "world", "object", ros::Time(6.50), 10.0, &error);
  ASSERT_TRUE(a && b) << error;
  EXPECT_EQ(a->transform.rotation.x, b->transform.rotation.x);
  EXPECT_EQ(a->transform.rotation.y, b->transform.rotation.y);
  EXPECT_EQ(a->transform.rotation.z, b->transform.rotation.z);
  EXPECT_EQ(a->transform.rotation.w, b->transform.rotation.w);
  EXPECT_EQ(a->transform.translation.x, b->transform.translation.x);
  EXPECT_NEAR(a->transform.rotation.z, std::sin(0.5 * 0.31), 1e-12);  // still the 6.50 sample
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
