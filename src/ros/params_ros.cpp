#include "flyaware/ros/params_ros.h"

namespace flyaware {

Result<LoadedPlatform> loadPlatformFromRos(const ros::NodeHandle& private_nh) {
  const std::string key = private_nh.resolveName("platform_file");
  std::string path;
  if (!private_nh.getParam("platform_file", path)) {
    return makeError(ErrorCode::kInvalidArgument,
                     "parameter '" + key + "' is required (path to platform.yaml)");
  }
  if (path.empty()) {
    return makeError(ErrorCode::kInvalidArgument, "parameter '" + key + "' is empty");
  }
  Result<LoadedPlatform> loaded = loadPlatformFile(path);
  if (!loaded) {
    return makeError(loaded.error().code, "parameter '" + key + "': " + loaded.error().message);
  }
  return loaded;
}

Result<ControlParams> loadControlFromRos(const ros::NodeHandle& pnh) {
  std::string file = defaultControlFile();
  pnh.param("control_file", file, file);
  Result<ControlParams> c = loadControlFile(file);
  if (!c) {
    return makeError(c.error().code,
                     "parameter '" + pnh.resolveName("control_file") + "': " + c.error().message);
  }
  ControlParams params = c.value();
  std::string mode;
  if (pnh.getParam("mode", mode)) {
    Result<RateMode> m = parseRateMode(mode);
    if (!m)
      return makeError(m.error().code,
                       "parameter '" + pnh.resolveName("mode") + "': " + m.error().message);
    params.mode = *m;
  }
  // The position loop's body-rate feed-forward (position.rate_feedforward) for one run.
  pnh.param("rate_feedforward", params.position.rate_feedforward, params.position.rate_feedforward);
  pnh.param("integral_mass_handover", params.position.integral_mass_handover,
            params.position.integral_mass_handover);
  pnh.param("integral_handover_min_step_kg", params.position.integral_handover_min_step_kg,
            params.position.integral_handover_min_step_kg);
  if (const std::string e = params.position.validate(); !e.empty())
    return makeError(ErrorCode::kInvalidArgument,
                     "parameter '" + pnh.resolveName("integral_handover_min_step_kg") + "': " + e);
  return params;
}

}  // namespace flyaware
