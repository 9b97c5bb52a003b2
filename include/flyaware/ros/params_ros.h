// ROS side of parameter loading: nodes read the same platform.yaml as the CLI and the tests.
#pragma once

#include <ros/node_handle.h>

#include <optional>
#include <string>

#include "flyaware/config/control_yaml.h"
#include "flyaware/config/platform_yaml.h"
#include "flyaware/core/grasp_mission.h"
#include "flyaware/core/post_grasp_estimator.h"
#include "flyaware/core/sensor_failsafe.h"

namespace flyaware {

/// Loads the platform named by the private parameter `platform_file` (required). The error
/// names the parameter (or the YAML key inside the file) so a node can refuse to start with it.
Result<LoadedPlatform> loadPlatformFromRos(const ros::NodeHandle& private_nh);

/// Loads the control parameters from ~control_file (default: the package's config/control.yaml)
/// with the optional ~mode override (px4, l1, dob, iags). Errors name the parameter.
Result<ControlParams> loadControlFromRos(const ros::NodeHandle& private_nh,
                                         const PlatformParams& platform);

/// The inertia aggregator's estimator parameters (config/onboard.yaml, inertia_aggregator),
/// validated; the error names the parameter.
Result<PostGraspEstimatorParams> loadPostGraspFromRos(const ros::NodeHandle& private_nh);

/// The prior given by ~prior_mass_kg (none when unset or not positive), ~prior_size_m,
/// ~prior_shape, ~prior_mass_stddev_kg and ~prior_p_eo_m.
Result<std::optional<PayloadPrior>> loadPayloadPriorFromRos(const ros::NodeHandle& private_nh,
                                                            double suction_depth_m);

/// The mission's parameters (config/onboard.yaml, mission), validated.
Result<GraspMissionParams> loadGraspMissionFromRos(const ros::NodeHandle& private_nh);

/// The rate controller's sensor failsafe (config/onboard.yaml, rate_controller/failsafe),
/// validated.
Result<SensorFailsafeParams> loadSensorFailsafeFromRos(const ros::NodeHandle& private_nh);

/// The error of a parameter struct's validate() as a message naming the node's namespace.
Error parameterError(const ros::NodeHandle& private_nh, const std::string& message);

}  // namespace flyaware
