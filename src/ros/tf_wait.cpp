#include "flyaware/ros/tf_wait.h"

#include <ros/duration.h>
#include <tf2_ros/buffer.h>

#include <algorithm>

namespace flyaware {

std::optional<geometry_msgs::TransformStamped> lookupTransformWall(
    const tf2_ros::Buffer& buffer, const std::string& target, const std::string& source,
    const ros::Time& stamp, double timeout_s, std::string* error,
    const std::function<void()>& on_retry) {
  const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(std::max(0.0, timeout_s));
  std::string last;
  // At a stamp, tf2 returns a sample stamped exactly there as it is while it is the newest, but
  // slerps it with the next one (at ratio 0, which rounds) once that one is in: the answer would
  // depend on when the lookup ran. So wait until tf can answer just after the stamp too (the next
  // sample of every moving link is in) and it always interpolates; past the deadline, the stamp
  // alone will do.
  while (true) {
    const bool late = ros::WallTime::now() >= deadline;
    try {
      // BufferCore's lookup answers from what the buffer holds and never waits on the clock.
      if (!late && !stamp.isZero())
        buffer.tf2::BufferCore::lookupTransform(target, source, stamp + ros::Duration(0, 1));
      return buffer.tf2::BufferCore::lookupTransform(target, source, stamp);
    } catch (const tf2::TransformException& e) {
      last = e.what();
    }
    if (late)
      break;
    if (on_retry)
      on_retry();
    ros::WallDuration(0.001).sleep();
  }
  if (error)
    *error = "no tf " + target + " <- " + source + " within " + std::to_string(timeout_s) +
             " s of wall time: " + last;
  return std::nullopt;
}

std::optional<geometry_msgs::TransformStamped> lookupTransformOrLatest(
    const tf2_ros::Buffer& buffer, const std::string& target, const std::string& source,
    const ros::Time& stamp, double timeout_s, std::string* warning) {
  warning->clear();
  std::string error;
  std::optional<geometry_msgs::TransformStamped> t =
      lookupTransformWall(buffer, target, source, stamp, timeout_s, &error);
  if (t)
    return t;
  t = lookupTransformWall(buffer, target, source, ros::Time(0), 0.0);
  if (t)
    *warning = error;
  return t;
}

}  // namespace flyaware
