// ROS side of parameter loading: nodes read the same platform.yaml as the CLI and the tests.
#pragma once

#include <ros/node_handle.h>

#include <string>

#include "flyaware/config/control_yaml.h"
#include "flyaware/config/platform_yaml.h"

namespace flyaware {

/// Loads the platform named by the private parameter `platform_file` (required). The error
/// names the parameter (or the YAML key inside the file) so a node can refuse to start with it.
Result<LoadedPlatform> loadPlatformFromRos(const ros::NodeHandle& private_nh);

/// Loads the control parameters from ~control_file (default: the package's config/control.yaml)
/// with the optional ~mode override (px4, l1, dob, iags). Errors name the parameter.
Result<ControlParams> loadControlFromRos(const ros::NodeHandle& private_nh);

}  // namespace flyaware
