#include "flyaware/config/platform_yaml.h"

#include <yaml-cpp/yaml.h>

#include <fstream>
#include <sstream>

#include "yaml_fields.h"

#ifndef FLYAWARE_SOURCE_DIR
#define FLYAWARE_SOURCE_DIR "."
#endif

namespace flyaware {

std::string packageConfigFile(const std::string& name) {
  return std::string(FLYAWARE_SOURCE_DIR) + "/config/" + name;
}

std::string defaultPlatformFile() {
  return packageConfigFile("platform.yaml");
}

Result<LoadedPlatform> parsePlatformYaml(const std::string& yaml_text,
                                         const std::string& source_name) {
  Result<YAML::Node> parsed = parseYamlMapping(yaml_text, source_name);
  if (!parsed)
    return parsed.error();
  const YAML::Node root = parsed.value();
  LoadedPlatform out;
  PlatformParams& p = out.params;
  YamlFields f(root, source_name);
  f.number("mass_kg", true, &p.mass_kg);
  f.matrix3("inertia_kg_m2", true, &p.inertia_kg_m2);
  f.vector3("p_MB_m", true, &p.p_mb_m);
  f.vector3("kk_bounds", false, &p.kk_bounds);
  f.number("thrust_coefficient", false, &p.thrust_coefficient);
  f.number("delta.base_radius_m", false, &p.delta.base_radius_m);
  f.number("delta.platform_radius_m", false, &p.delta.platform_radius_m);
  f.number("delta.upper_arm_m", false, &p.delta.upper_arm_m);
  f.number("delta.forearm_m", false, &p.delta.forearm_m);
  f.number("delta.theta_min_rad", false, &p.delta.theta_min_rad);
  f.number("delta.theta_max_rad", false, &p.delta.theta_max_rad);
  f.number("delta.suction_depth_m", false, &p.suction_depth_m);
  f.boolean("arm_mass.include", false, &p.arm_mass.include);
  f.number("arm_mass.end_effector_kg", false, &p.arm_mass.end_effector_kg);
  f.number("arm_mass.upper_arm_kg", false, &p.arm_mass.upper_arm_kg);
  f.number("arm_mass.forearm_kg", false, &p.arm_mass.forearm_kg);
  f.vector3("arm_mass.reference_theta_rad", false, &p.arm_mass.reference_theta_rad);
  if (!f.ok())
    return makeError(ErrorCode::kInvalidArgument, f.error());
  const std::string invalid = p.validate();
  if (!invalid.empty()) {
    return makeError(ErrorCode::kInvalidArgument, source_name + ": " + invalid);
  }
  out.defaulted_keys = f.defaulted();
  return out;
}

Result<LoadedPlatform> loadPlatformFile(const std::string& path) {
  Result<std::string> text = readTextFile(path, "platform file");
  if (!text)
    return text.error();
  return parsePlatformYaml(text.value(), path);
}

}  // namespace flyaware
