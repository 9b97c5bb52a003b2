// Loads PlatformParams from config/platform.yaml (schema in INTERFACES.md). Used by the nodes,
// the tests and the CLI alike, so all read the platform from the same file the same way.
#pragma once

#include <string>
#include <vector>

#include "flyaware/core/platform_params.h"
#include "flyaware/core/result.h"

namespace flyaware {

/// A loaded platform and the optional keys that fell back to their defaults.
struct LoadedPlatform {
  PlatformParams params;
  std::vector<std::string> defaulted_keys;
};

/// Parses platform YAML text. Required: mass_kg, inertia_kg_m2, p_MB_m; optional with
/// defaults: kk_bounds, delta.*, arm_mass.*; unknown keys are allowed. Errors name the key
/// and the source, and the result is validated (PlatformParams::validate()).
Result<LoadedPlatform> parsePlatformYaml(const std::string& yaml_text,
                                         const std::string& source_name);

/// Reads and parses a platform file; a missing or unreadable file is an error naming it.
Result<LoadedPlatform> loadPlatformFile(const std::string& path);

/// The platform.yaml installed with the package source (compiled-in path).
std::string defaultPlatformFile();

/// The package's config/<name> (config/presensing.yaml, config/knowledge_base.yaml, ...).
std::string packageConfigFile(const std::string& name);

}  // namespace flyaware
