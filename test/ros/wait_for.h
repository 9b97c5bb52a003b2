// Condition waits for the rostests: spin until a condition holds, with a wall-clock timeout
// (a budget for a loaded machine, not a fixed sleep).
#pragma once

#include <ros/ros.h>

#include <functional>

namespace flyaware::test {

/// Spins until `done` holds or `wall_timeout_s` passes; true if it held.
inline bool waitFor(const std::function<bool()>& done, double wall_timeout_s) {
  const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(wall_timeout_s);
  while (ros::ok() && ros::WallTime::now() < deadline) {
    ros::spinOnce();
    if (done())
      return true;
    ros::WallDuration(0.001).sleep();
  }
  return done();
}

}  // namespace flyaware::test
