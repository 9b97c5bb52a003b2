#include "flyaware/core/thrust_loss.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace flyaware {

std::string ThrustLossParams::validate() const {
  const std::pair<const char*, double> positive[] = {
      {"thrust_loss_arm_xy_m", arm_xy_m},
      {"thrust_loss_baseline_time_s", baseline_time_s},
      {"thrust_loss_averaging_s", averaging_s},
      {"thrust_loss_margin_nm", margin_nm},
      {"thrust_loss_max_offset_m", max_offset_m},
      {"thrust_loss_hold_s", hold_s},
      {"thrust_loss_max_tilt_rad", max_tilt_rad},
      {"thrust_loss_max_rate_rad_s", max_rate_rad_s},
      {"thrust_loss_max_accel_m_s2", max_accel_m_s2},
      {"thrust_loss_g", g}};
  for (const auto& [key, v] : positive)
    if (!(std::isfinite(v) && v > 0.0))
      return std::string(key) + " must be a positive number";
  return {};
}

std::string ThrustLoss::describe() const {
  if (!detected)
    return {};
  return "rotor " + std::to_string(rotor) + " short of thrust: about " +
         std::to_string(static_cast<int>(std::lround(100.0 * thrust_share))) +
         " % of its modelled thrust (torque shift " + std::to_string(shift_nm.norm()).substr(0, 5) +
         " N m)";
}

const ThrustLoss& ThrustLossMonitor::update(const Eigen::Vector3d& tau,
                                            const std::array<double, 4>& thrust_n,
                                            const Eigen::Matrix3d& R, const Eigen::Vector3d& w,
                                            const Eigen::Vector3d& acc, double held_mass_kg,
                                            bool unloaded, double dt) {
  const bool finite =
      tau.allFinite() && R.allFinite() && w.allFinite() && acc.allFinite() &&
      std::isfinite(held_mass_kg) && std::isfinite(dt) &&
      std::all_of(thrust_n.begin(), thrust_n.end(), [](double t) { return std::isfinite(t); });
  if (!p_.enabled || !finite || !(dt > 0.0))
    return out_;
  const bool quiet = std::acos(std::clamp(R(2, 2), -1.0, 1.0)) < p_.max_tilt_rad &&
                     w.norm() < p_.max_rate_rad_s && acc.norm() < p_.max_accel_m_s2;
  if (!quiet)
    return out_;
  const Eigen::Vector2d t = tau.head<2>();
  if (base_s_ < p_.baseline_time_s) {
    // The baseline: the first baseline_time_s of quiet unloaded hover, averaged, then frozen.
    if (unloaded) {
      base_s_ += dt;
      base_ += (dt / base_s_) * (t - base_);
      avg_ = base_;
    }
    return out_;
  }
  if (unloaded != last_unloaded_) {
    // A grasp or a release: the average restarts, so the torques before it (an object pressed on
    // a table, the old load's equilibrium) do not pass for a shift after it.
    last_unloaded_ = unloaded;
    avg_ = t;
    avg_s_ = 0.0;
    over_s_ = 0.0;
  }
  avg_s_ += dt;
  avg_ += std::min(1.0, dt / p_.averaging_s) * (t - avg_);
  out_.shift_nm = avg_ - base_;
  if (avg_s_ < 3.0 * p_.averaging_s)  // the restarted average has not settled yet
    return out_;
  out_.bound_nm = p_.margin_nm + std::max(0.0, held_mass_kg) * p_.g * p_.max_offset_m;
  const double shift = out_.shift_nm.norm();
  if (shift > out_.bound_nm)
    over_s_ += dt;
  else
    over_s_ = 0.0;
  if (over_s_ >= p_.hold_s) {  // (while it lasts, named from the latest average)
    // Rotor i at (x_i, y_i) adds (y_i, -x_i) T_i of torque: the lever the shift follows best.
    const double a = p_.arm_xy_m;
    const Eigen::Vector2d lever[4] = {{-a, -a}, {a, a}, {a, -a}, {-a, a}};  // 1 (+a,-a) ... 4
    int best = 0;
    for (int i = 1; i < 4; ++i)
      if (out_.shift_nm.dot(lever[i]) > out_.shift_nm.dot(lever[best]))
        best = i;
    const double loss_n = out_.shift_nm.dot(lever[best]) / lever[best].squaredNorm();
    out_.detected = true;
    out_.rotor = best + 1;
    out_.thrust_share =
        thrust_n[best] > 0.0 ? std::clamp(1.0 - loss_n / thrust_n[best], 0.0, 1.0) : 0.0;
  } else if (out_.detected && shift < 0.5 * out_.bound_nm) {
    out_.detected = false;
    out_.rotor = 0;
    out_.thrust_share = 1.0;
  }
  return out_;
}

}  // namespace flyaware
