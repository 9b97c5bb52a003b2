#include "flyaware/mavlink/offboard_rates.h"

namespace flyaware::px4 {

void OffboardRates::addAttitude(double t_s, const Eigen::Quaterniond& q_enu_flu) {
  attitudes_.emplace_back(t_s, q_enu_flu);
  if (attitudes_.size() > kKept)
    attitudes_.pop_front();
}

std::optional<OffboardRates::Setpoint> OffboardRates::rates(double t_s,
                                                            const Eigen::Quaterniond& q_des,
                                                            const Eigen::Vector3d& rate_ff) {
  while (attitudes_.size() > 1 && attitudes_[1].first <= t_s)
    attitudes_.pop_front();
  if (attitudes_.empty() || attitudes_.front().first > t_s)
    return std::nullopt;  // no attitude yet
  bool ok = true;
  const Eigen::Vector3d w = attitude_.update(attitudes_.front().second, q_des, rate_ff, &ok);
  if (!ok)
    return std::nullopt;
  return Setpoint{w, attitudes_.front().first};
}

}  // namespace flyaware::px4
