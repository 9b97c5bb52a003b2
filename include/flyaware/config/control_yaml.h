// Loads the flight-control parameters from config/control.yaml. Errors name the key.
#pragma once

#include <string>

#include "flyaware/core/attitude_controller.h"
#include "flyaware/core/mixer.h"
#include "flyaware/core/platform_params.h"
#include "flyaware/core/position_controller.h"
#include "flyaware/core/rate_augmentation.h"
#include "flyaware/core/rate_controller.h"
#include "flyaware/core/rate_loop.h"
#include "flyaware/core/result.h"
#include "flyaware/core/robustness.h"

namespace flyaware {

Result<RateMode> parseRateMode(const std::string& name);
const char* rateModeName(RateMode mode);
/// rate.iags_form by its name in control.yaml ("paper", "px4_param"); an error lists the names.
Result<IagsForm> parseIagsForm(const std::string& name);
const char* iagsFormName(IagsForm form);

struct ControlParams {
  RateMode mode = RateMode::kIags;
  PositionControlParams position;
  AttitudeControlParams attitude;
  RateControlParams rate;
  MixerParams mixer;
  L1Params l1;
  DobParams dob;
  ActuatorModel plant;  ///< G_m of Eq. (12), from system identification
};

/// The control parameters of config/control.yaml for the vehicle `platform`: the mixer's c_T is
/// the platform's (a mixer.thrust_coefficient in the file is an error naming platform.yaml).
Result<ControlParams> loadControlFile(const std::string& path, const PlatformParams& platform);
Result<ControlParams> parseControlYaml(const std::string& text, const std::string& source_name,
                                       const PlatformParams& platform);
std::string defaultControlFile();

}  // namespace flyaware
