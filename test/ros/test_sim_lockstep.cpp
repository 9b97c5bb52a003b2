// Lockstep: the simulator holds its tick until the matching motor command arrives, then
// advances exactly one tick per command; and past a stamped suction command whose sender
// announced another, it holds the tick until that one has come.
#include <gtest/gtest.h>
#include <ros/ros.h>
#include <sensor_msgs/Imu.h>

#include <cmath>
#include <functional>
#include <optional>
#include <utility>
#include <vector>

#include "wait_for.h"

#include "flyaware/MotorCommand.h"
#include "flyaware/SimStatus.h"
#include "flyaware/SwitchCommand.h"

namespace {

using flyaware::test::waitFor;

// The simulator's ticks and status, and the commands a lockstep participant sends it.
struct SimLink {
  ros::NodeHandle nh;
  std::vector<ros::Time> stamps;                       // one IMU sample per tick
  std::vector<std::pair<ros::Time, bool>> suction_on;  // sim/status, 100 Hz
  ros::Subscriber imu_sub = nh.subscribe<sensor_msgs::Imu>(
      "imu/data_raw", 100,
      [this](const sensor_msgs::ImuConstPtr& m) { stamps.push_back(m->header.stamp); });
  ros::Subscriber status_sub = nh.subscribe<flyaware::SimStatus>(
      "sim/status", 100, [this](const flyaware::SimStatusConstPtr& m) {
        suction_on.emplace_back(m->header.stamp, m->suction_on);
      });
  ros::Publisher motor_pub = nh.advertise<flyaware::MotorCommand>("motor_command", 10);
  ros::Publisher suction_pub = nh.advertise<flyaware::SwitchCommand>("gripper/suction_command", 10);

  void answer() {
    flyaware::MotorCommand cmd;
    cmd.header.stamp = stamps.back();
    cmd.speed_rad_s.assign(4, 200.0);
    motor_pub.publish(cmd);
  }
  bool pastTick(const ros::Time& t, double timeout_s) {
    return waitFor([&] { return !stamps.empty() && stamps.back() > t; }, timeout_s);
  }
  // Answers tick after tick until the simulator holds the one at (about) t.
  bool stepTo(const ros::Time& t) {
    while (stamps.back() + ros::Duration(0, 1000) < t) {
      const ros::Time asked = stamps.back();
      answer();
      if (!pastTick(asked, 30.0))
        return false;
    }
    return true;
  }
  std::optional<bool> suctionAt(const ros::Time& t) const {
    for (const auto& [stamp, on] : suction_on)
      if (std::abs((stamp - t).toSec()) < 1e-6)
        return on;
    return std::nullopt;
  }
  void sendSuction(const ros::Time& stamp, bool on, bool follows) {
    flyaware::SwitchCommand c;
    c.header.stamp = stamp;
    c.on = on;
    c.follows = follows;
    suction_pub.publish(c);
  }
};

// Both tests drive the one simulator (the second goes on from the tick the first left it at).
// Never destroyed: its node handle would outlive ros's shutdown at exit.
SimLink& sim() {
  static SimLink* link = new SimLink;
  return *link;
}

TEST(SimLockstepTest, OneTickPerCommand) {
  SimLink& sim = ::sim();
  // Unanswered, the simulator repeats tick 0 and does not advance.
  ASSERT_TRUE(waitFor([&] { return sim.stamps.size() >= 3; }, 60.0));
  for (const ros::Time& t : sim.stamps)
    EXPECT_EQ(t.toSec(), 0.0);
  ASSERT_TRUE(waitFor([&] { return sim.motor_pub.getNumSubscribers() > 0; }, 30.0));
  for (int k = 0; k < 10; ++k) {
    const ros::Time asked = sim.stamps.back();
    sim.answer();
    ASSERT_TRUE(sim.pastTick(asked, 30.0)) << "tick " << k;
    EXPECT_NEAR((sim.stamps.back() - asked).toSec(), 0.002, 1e-9) << "advanced more than one tick";
  }
}

TEST(SimLockstepTest, HoldsTheTickForAnAnnouncedSuctionCommand) {
  SimLink& sim = ::sim();
  ASSERT_TRUE(waitFor(
      [&] {
        return !sim.stamps.empty() && sim.motor_pub.getNumSubscribers() > 0 &&
               sim.suction_pub.getNumSubscribers() > 0;
      },
      60.0));
  // On the 100 Hz status grid, at least 15 ticks ahead (the command is well on its way).
  const ros::Time s(std::ceil((sim.stamps.back().toSec() + 0.03) / 0.01) * 0.01);
  sim.sendSuction(s, true, /*follows=*/true);
  const ros::Time after = s + ros::Duration(0.002);  // the tick after the announced stamp
  ASSERT_TRUE(sim.stepTo(after));
  sim.answer();
  // Its motor command is in, but the next suction command may be due at it: no tick goes by.
  EXPECT_FALSE(sim.pastTick(after, 1.0))
      << "stepped past t = " << after.toSec() << " s before the announced suction command";
  sim.sendSuction(s + ros::Duration(0.01), true, /*follows=*/false);
  ASSERT_TRUE(sim.pastTick(after, 30.0)) << "still held after the announced command came";
  ASSERT_TRUE(sim.stepTo(s + ros::Duration(0.012)));
  ASSERT_TRUE(waitFor([&] { return sim.suctionAt(s + ros::Duration(0.01)).has_value(); }, 30.0));
  EXPECT_EQ(sim.suctionAt(s), std::optional<bool>(false)) << "switched before its stamp";
  EXPECT_EQ(sim.suctionAt(s + ros::Duration(0.01)), std::optional<bool>(true))
      << "not switched at its stamp";
  // Announcing none, the sender is not waited for: the simulator steps on tick by tick.
  const ros::Time now = sim.stamps.back();
  sim.answer();
  EXPECT_TRUE(sim.pastTick(now, 30.0));
}

}  // namespace

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_sim_lockstep");
  return RUN_ALL_TESTS();
}
