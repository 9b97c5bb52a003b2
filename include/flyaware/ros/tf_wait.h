// tf lookups that wait in wall time. tf2_ros::Buffer's own timeout counts ROS time, which stands
// still while the lockstep simulator is held, perhaps by the node that is waiting: the wait would
// then last until some other loop gives up on its input, and the run would no longer repeat.
#pragma once

#include <geometry_msgs/TransformStamped.h>
#include <ros/time.h>

#include <functional>
#include <optional>
#include <string>

namespace tf2_ros {
class Buffer;
}

namespace flyaware {

/// The transform taking `source` coordinates into `target` at `stamp` (zero: the latest), once
/// `buffer` has it, polling for at most `timeout_s` of wall time. At a stamp it waits for the
/// samples just after it too, so that the answer does not depend on whether they had come (see
/// tf_wait.cpp). Without it, `error` (if given) names both frames and says what tf answered last.
/// on_retry (if given) runs before each retry, in the caller's thread.
std::optional<geometry_msgs::TransformStamped> lookupTransformWall(
    const tf2_ros::Buffer& buffer, const std::string& target, const std::string& source,
    const ros::Time& stamp, double timeout_s, std::string* error = nullptr,
    const std::function<void()>& on_retry = {});

/// The same at `stamp`, or failing that the latest transform, with *warning saying why the one
/// at the stamp was not there (empty when it was, or when there is none at all).
std::optional<geometry_msgs::TransformStamped> lookupTransformOrLatest(
    const tf2_ros::Buffer& buffer, const std::string& target, const std::string& source,
    const ros::Time& stamp, double timeout_s, std::string* warning);

}  // namespace flyaware
