// Loads SimConfig from config/sim.yaml. Errors name the file and the key.
#pragma once

#include <string>

#include "flyaware/core/result.h"
#include "flyaware/sim/sim_config.h"

namespace flyaware::sim {

/// Parses sim YAML text; a relative model_file is resolved against `base_dir`.
Result<SimConfig> parseSimConfigYaml(const std::string& yaml_text, const std::string& source_name,
                                     const std::string& base_dir);

/// Reads a sim config file; a relative model_file is taken relative to the package root.
Result<SimConfig> loadSimConfigFile(const std::string& path);

/// The package's config/sim.yaml (compiled-in path).
std::string defaultSimConfigFile();

/// The package root (compiled-in path), where sim/models lives.
std::string packageRoot();

}  // namespace flyaware::sim
