// Loads the flight-control parameters from config/control.yaml. Errors name the key.
#pragma once

#include <string>

#include "flyaware/core/attitude_controller.h"
#include "flyaware/core/mixer.h"
#include "flyaware/core/position_controller.h"
#include "flyaware/core/rate_augmentation.h"
#include "flyaware/core/rate_controller.h"
#include "flyaware/core/result.h"

namespace flyaware {

/// The rate-loop variant: the PX4 baseline, L1 or DOB augmentation, or IAGS (Eq. 11, 14).
enum class RateMode { kPx4, kL1, kDob, kIags };

Result<RateMode> parseRateMode(const std::string& name);
const char* rateModeName(RateMode mode);

struct ControlParams {
  RateMode mode = RateMode::kIags;
  PositionControlParams position;
  AttitudeControlParams attitude;
  RateControlParams rate;
  MixerParams mixer;
  L1Params l1;
  DobParams dob;
};

Result<ControlParams> loadControlFile(const std::string& path);
Result<ControlParams> parseControlYaml(const std::string& text, const std::string& source_name);
std::string defaultControlFile();

}  // namespace flyaware
