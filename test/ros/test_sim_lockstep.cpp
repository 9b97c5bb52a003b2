// Lockstep: the simulator holds its tick until the matching motor command arrives, then
// advances exactly one tick per command.
#include <gtest/gtest.h>
#include <ros/ros.h>
#include <sensor_msgs/Imu.h>

#include <functional>

#include "wait_for.h"

#include "flyaware/MotorCommand.h"

namespace {

using flyaware::test::waitFor;

TEST(SimLockstepTest, OneTickPerCommand) {
  ros::NodeHandle nh;
  std::vector<ros::Time> stamps;
  ros::Subscriber sub = nh.subscribe<sensor_msgs::Imu>(
      "imu/data_raw", 100,
      [&](const sensor_msgs::ImuConstPtr& m) { stamps.push_back(m->header.stamp); });
  ros::Publisher pub = nh.advertise<flyaware::MotorCommand>("motor_command", 10);
  // Unanswered, the simulator repeats tick 0 and does not advance.
  ASSERT_TRUE(waitFor([&] { return stamps.size() >= 3; }, 60.0));
  for (const ros::Time& t : stamps)
    EXPECT_EQ(t.toSec(), 0.0);
  ASSERT_TRUE(waitFor([&] { return pub.getNumSubscribers() > 0; }, 30.0));
  for (int k = 0; k < 10; ++k) {
    const ros::Time asked = stamps.back();
    const std::size_t seen = stamps.size();
    flyaware::MotorCommand cmd;
    cmd.header.stamp = asked;
    cmd.speed_rad_s.assign(4, 200.0);
    pub.publish(cmd);
    ASSERT_TRUE(waitFor([&] { return stamps.size() > seen && stamps.back() > asked; }, 30.0))
        << "tick " << k;
    EXPECT_NEAR((stamps.back() - asked).toSec(), 0.002, 1e-9) << "advanced more than one tick";
  }
}

}  // namespace

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_sim_lockstep");
  return RUN_ALL_TESTS();
}
