#include "flyaware/ros/tf_wait.h"

#include <ros/duration.h>
#include <tf2_ros/buffer.h>

#include <algorithm>

namespace flyaware {

std::optional<geometry_msgs::TransformStamped> lookupTransformWall(
    const tf2_ros::Buffer& buffer, const std::string& target, const std::string& source,
    const ros::Time& stamp, double timeout_s, std::string* error) {
  const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(std::max(0.0, timeout_s));
  std::string last;
  while (true) {
    try {
      // BufferCore's lookup answers from what the buffer holds and never waits on the clock.
      return buffer.tf2::BufferCore::lookupTransform(target, source, stamp);
    } catch (const tf2::TransformException& e) {
      last = e.what();
    }
    if (ros::WallTime::now() >= deadline)
      break;
    ros::WallDuration(0.001).sleep();
  }
  if (error)
    *error = "no tf " + target + " <- " + source + " within " + std::to_string(timeout_s) +
             " s of wall time: " + last;
  return std::nullopt;
}

}  // namespace flyaware
