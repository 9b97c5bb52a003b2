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

}  // namespace flyaware
