// The one main() of the project's nodes: a node constructed from (nh, pnh) that throws
// ConfigError on bad configuration stops the process with the message and exit status 1.
#pragma once

#include <ros/ros.h>

#include <stdexcept>
#include <string>

#include "flyaware/core/result.h"

namespace flyaware {

/// Bad configuration found while a node starts: the message names the parameter or key.
struct ConfigError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// Runs Node(nh, pnh) under ros::spin() (threads > 1: an AsyncSpinner of that many threads);
/// 1 on a ConfigError (logged with ROS_FATAL).
template <typename Node>
int runNode(int argc, char** argv, const char* name, int threads = 1) {
  ros::init(argc, argv, name);
  ros::NodeHandle nh, pnh("~");
  try {
    Node node(nh, pnh);
    if (threads > 1) {
      ros::AsyncSpinner spinner(threads);
      spinner.start();
      ros::waitForShutdown();
    } else {
      ros::spin();
    }
  } catch (const ConfigError& e) {
    ROS_FATAL("%s: %s", name, e.what());
    return 1;
  }
  return 0;
}

/// The value of a Result, or a ConfigError with its message.
template <typename T>
T orConfigError(Result<T> r) {
  if (!r)
    throw ConfigError(r.error().message);
  return std::move(r).value();
}

}  // namespace flyaware
