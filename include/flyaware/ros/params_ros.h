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
#include "flyaware/ros/node_main.h"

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

/// The inertia aggregator node's own parameters.
struct AggregatorRosParams {
  bool wait_for_inputs = false;   ///< the lockstep: wait for every input stamped before a sample
  double input_timeout_s = 1.0;   ///< wall time such a wait lasts at most
  double prior_delay_s = 0.0;     ///< an ObjectEstimate is taken this long after its stamp
  bool calibrate_thrust = false;  ///< the in-situ c_T calibration on from the start
};
/// Throws ConfigError naming the parameter.
AggregatorRosParams loadAggregatorRosParams(const ros::NodeHandle& private_nh);

/// The prior given by ~prior_mass_kg (none when unset or not positive), ~prior_size_m,
/// ~prior_shape, ~prior_mass_stddev_kg and ~prior_p_eo_m.
Result<std::optional<PayloadPrior>> loadPayloadPriorFromRos(const ros::NodeHandle& private_nh,
                                                            double suction_depth_m);

/// The mission's parameters (config/onboard.yaml, mission), validated.
Result<GraspMissionParams> loadGraspMissionFromRos(const ros::NodeHandle& private_nh);

/// The rate controller's sensor failsafe (config/onboard.yaml, rate_controller/failsafe),
/// validated.
Result<SensorFailsafeParams> loadSensorFailsafeFromRos(const ros::NodeHandle& private_nh);

/// ~key as an integer in [lo, hi] (`def` when unset); a ConfigError naming it otherwise.
int intParam(const ros::NodeHandle& private_nh, const std::string& key, int def, int lo, int hi);

/// ~key as a finite positive number (`def` when unset); a ConfigError naming it otherwise.
double positiveParam(const ros::NodeHandle& private_nh, const std::string& key, double def);

/// The file named by ~key (default: the package's config/<default_file>) loaded by `load`; a
/// ConfigError naming the parameter when it cannot be.
template <typename T>
T loadConfigFileParam(const ros::NodeHandle& private_nh, const std::string& key,
                      const std::string& default_file, Result<T> (*load)(const std::string&)) {
  std::string path = packageConfigFile(default_file);
  private_nh.param(key, path, path);
  Result<T> r = load(path);
  if (!r)
    throw ConfigError("parameter '" + private_nh.resolveName(key) + "': " + r.error().message);
  return std::move(r).value();
}

/// The error of a parameter struct's validate() as a message naming the node's namespace.
Error parameterError(const ros::NodeHandle& private_nh, const std::string& message);

}  // namespace flyaware
