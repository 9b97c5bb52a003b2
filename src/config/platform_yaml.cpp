#include "flyaware/config/platform_yaml.h"

#include <yaml-cpp/yaml.h>

#include <fstream>
#include <sstream>

#include "yaml_fields.h"

#ifndef FLYAWARE_SOURCE_DIR
#define FLYAWARE_SOURCE_DIR "."
#endif

namespace flyaware {

std::string defaultPlatformFile() {
  return std::string(FLYAWARE_SOURCE_DIR) + "/config/platform.yaml";
}

Result<LoadedPlatform> parsePlatformYaml(const std::string& yaml_text,
                                         const std::string& source_name) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::Exception& e) {
    return makeError(ErrorCode::kInvalidArgument,
                     source_name + ": malformed YAML: " + std::string(e.what()));
  }
  if (!root.IsMap()) {
    return makeError(ErrorCode::kInvalidArgument, source_name + ": expected a YAML mapping");
  }
  LoadedPlatform out;
  PlatformParams& p = out.params;
  YamlFields f(root, source_name);
  f.number("mass_kg", true, &p.mass_kg);
  f.matrix3("inertia_kg_m2", true, &p.inertia_kg_m2);
  f.vector3("p_MB_m", true, &p.p_mb_m);
  f.vector3("kk_bounds", false, &p.kk_bounds);
  f.number("delta.base_radius_m", false, &p.delta.base_radius_m);
  f.number("delta.platform_radius_m", false, &p.delta.platform_radius_m);
  f.number("delta.upper_arm_m", false, &p.delta.upper_arm_m);
  f.number("delta.forearm_m", false, &p.delta.forearm_m);
  f.number("delta.theta_min_rad", false, &p.delta.theta_min_rad);
  f.number("delta.theta_max_rad", false, &p.delta.theta_max_rad);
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
  std::ifstream in(path);
  if (!in) {
    return makeError(ErrorCode::kInvalidArgument, "cannot read platform file '" + path + "'");
  }
  std::stringstream buffer;
  buffer << in.rdbuf();
  return parsePlatformYaml(buffer.str(), path);
}

}  // namespace flyaware
