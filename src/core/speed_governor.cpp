#include "flyaware/core/speed_governor.h"

#include <algorithm>
#include <cmath>

namespace flyaware {

namespace {
bool finite4(const std::array<double, 4>& v) {
  return std::all_of(v.begin(), v.end(), [](double x) { return std::isfinite(x); });
}
}  // namespace

std::string SpeedGovernorParams::validate() const {
  if (!(std::isfinite(time_constant_s) && time_constant_s > 0.0))
    return "speed_governor_time_constant_s must be positive";
  if (!(std::isfinite(averaging_s) && averaging_s > 0.0))
    return "speed_governor_averaging_s must be positive";
  if (!(std::isfinite(min_speed_rad_s) && min_speed_rad_s > 0.0))
    return "speed_governor_min_speed_rad_s must be positive";
  if (!(max_correction >= 0.0 && max_correction < 0.5))
    return "speed_governor_max_correction must lie in [0, 0.5)";
  return {};
}

bool SpeedGovernor::command(std::int64_t t_ns, const std::array<double, 4>& speed_rad_s) {
  if (!finite4(speed_rad_s) || (have_cmd_ && t_ns <= last_cmd_ns_))
    return false;
  if (!have_cmd_) {
    speed_ = speed_rad_s;  // the first command: the rotors taken as there
  } else {
    // The exact first-order step over the interval the last command acted.
    const double a =
        1.0 - std::exp(-1e-9 * static_cast<double>(t_ns - last_cmd_ns_) / p_.time_constant_s);
    for (int i = 0; i < 4; ++i)
      speed_[i] += a * (last_cmd_[i] - speed_[i]);
  }
  model_.push_back({t_ns, speed_});
  while (model_.size() > 64)
    model_.pop_front();
  last_cmd_ = speed_rad_s;
  last_cmd_ns_ = t_ns;
  have_cmd_ = true;
  return true;
}

bool SpeedGovernor::telemetry(std::int64_t t_ns, const std::array<double, 4>& speed_rad_s) {
  if (!p_.enabled || !finite4(speed_rad_s) || t_ns <= last_telemetry_ns_)
    return false;
  const auto it = std::find_if(model_.begin(), model_.end(),
                               [t_ns](const Modelled& m) { return m.t_ns == t_ns; });
  if (it == model_.end())
    return false;
  const double dt =
      last_telemetry_ns_ == 0 ? 0.0 : 1e-9 * static_cast<double>(t_ns - last_telemetry_ns_);
  last_telemetry_ns_ = t_ns;
  const double k = std::min(1.0, dt / p_.averaging_s);
  for (int i = 0; i < 4; ++i) {
    if (it->speed[i] < p_.min_speed_rad_s)
      continue;
    const double ratio =
        std::clamp(speed_rad_s[i] / it->speed[i], 1.0 - p_.max_correction, 1.0 + p_.max_correction);
    scale_[i] += k * (ratio - scale_[i]);
  }
  return true;
}

std::optional<std::array<double, 4>> SpeedGovernor::expectedSpeed(std::int64_t t_ns,
                                                                  double max_age_s) const {
  const double age = 1e-9 * static_cast<double>(t_ns - last_cmd_ns_);
  if (!have_cmd_ || !(age >= 0.0 && age <= max_age_s))
    return std::nullopt;
  // The exact first-order step from the model's speed at the last command, which acts since.
  const double a = 1.0 - std::exp(-age / p_.time_constant_s);
  std::array<double, 4> w{};
  for (int i = 0; i < 4; ++i)
    w[i] = (speed_[i] + a * (last_cmd_[i] - speed_[i])) * scale_[i];
  return w;
}

std::array<double, 4> SpeedGovernor::apply(const std::array<double, 4>& speed_rad_s,
                                           const std::array<double, 4>& scale,
                                           double min_speed_rad_s, double max_speed_rad_s,
                                           double max_correction) {
  std::array<double, 4> out = speed_rad_s;
  for (int i = 0; i < 4; ++i) {
    if (std::fabs(scale[i] - 1.0) <= max_correction)
      out[i] = std::clamp(speed_rad_s[i] / scale[i], min_speed_rad_s, max_speed_rad_s);
  }
  return out;
}

}  // namespace flyaware
