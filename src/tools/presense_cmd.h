// `flyaware presense`: pre-sensing from files (INTERFACES.md).
#pragma once

#include <nlohmann/json.hpp>

#include "cli_args.h"

namespace flyaware::cli {

/// Runs pre-sensing on --color/--depth PNGs or a --cloud PCD with --prompt; the JSON result.
nlohmann::json presenseCmd(const Args& args);

}  // namespace flyaware::cli
