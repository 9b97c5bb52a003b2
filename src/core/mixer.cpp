#include "flyaware/core/mixer.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

namespace flyaware {

std::string MixerParams::validate() const {
  if (!(arm_xy_m > 0.0))
    return "mixer.arm_xy_m must be positive";
  if (!(thrust_coefficient > 0.0))
    return "mixer.thrust_coefficient must be positive";
  if (!(torque_coefficient > 0.0))
    return "mixer.torque_coefficient must be positive";
  if (!(min_speed_rad_s >= 0.0 && max_speed_rad_s > min_speed_rad_s))
    return "mixer.min/max_speed_rad_s invalid";
  return {};
}

Mixer::Mixer(const MixerParams& p) : params_(p) {
  const double a = p.arm_xy_m, k = p.torque_coefficient / p.thrust_coefficient;
  A_ << 1, 1, 1, 1,  //
      -a, a, a, -a,  //
      -a, a, -a, a,  //
      -k, -k, k, k;
  A_inv_ = A_.inverse();
  t_min_ = p.thrust_coefficient * p.min_speed_rad_s * p.min_speed_rad_s;
  t_max_ = p.thrust_coefficient * p.max_speed_rad_s * p.max_speed_rad_s;
}

Eigen::Vector4d Mixer::wrench(const std::array<double, 4>& w) const {
  Eigen::Vector4d t;
  for (int i = 0; i < 4; ++i)
    t[i] = params_.thrust_coefficient * w[i] * w[i];
  return A_ * t;
}

Eigen::Vector3d Mixer::torqueAuthority() const {
  // Two rotors at the top and two at the bottom of the range.
  const double span = t_max_ - t_min_;
  const double k = params_.torque_coefficient / params_.thrust_coefficient;
  return Eigen::Vector3d(2.0 * params_.arm_xy_m * span, 2.0 * params_.arm_xy_m * span,
                         2.0 * k * span);
}

MixerOutput Mixer::mix(double thrust, const Eigen::Vector3d& tau) {
  if (!std::isfinite(thrust) || !tau.allFinite())
    return last_;
  MixerOutput out;
  const auto rotor = [&](double T, double tx, double ty, double tz) {
    return Eigen::Vector4d(A_inv_ * Eigen::Vector4d(T, tx, ty, tz));
  };
  // 1. Roll and pitch with the collective thrust: scale them only if their spread cannot fit.
  Eigen::Vector4d rp = rotor(0.0, tau.x(), tau.y(), 0.0);
  const double spread = rp.maxCoeff() - rp.minCoeff();
  double scale_rp = 1.0;
  if (spread > t_max_ - t_min_)
    scale_rp = (t_max_ - t_min_) / spread;
  rp *= scale_rp;
  // Collective: move it as little as needed for every rotor to fit.
  const double base = thrust / 4.0;
  const double lo = t_min_ - rp.minCoeff(), hi = t_max_ - rp.maxCoeff();
  const double base_fit = std::clamp(base, lo, hi);
  out.thrust_saturated = std::abs(base_fit - base) > 1e-12;
  Eigen::Vector4d T = rp + Eigen::Vector4d::Constant(base_fit);
  // 2. Yaw with what is left.
  const Eigen::Vector4d yaw = rotor(0.0, 0.0, 0.0, tau.z());
  double scale_yaw = 1.0;
  for (int i = 0; i < 4; ++i) {
    const double room = yaw[i] > 0 ? t_max_ - T[i] : T[i] - t_min_;
    if (std::abs(yaw[i]) > 1e-15)
      scale_yaw = std::min(scale_yaw, std::max(0.0, room) / std::abs(yaw[i]));
  }
  T += scale_yaw * yaw;
  for (int i = 0; i < 4; ++i) {
    out.speed_rad_s[i] = std::clamp(std::sqrt(std::max(T[i], 0.0) / params_.thrust_coefficient),
                                    params_.min_speed_rad_s, params_.max_speed_rad_s);
  }
  out.achieved = A_ * T;
  const Eigen::Vector3d cut(scale_rp < 1.0 ? 1.0 : 0.0, scale_rp < 1.0 ? 1.0 : 0.0,
                            scale_yaw < 1.0 ? 1.0 : 0.0);
  for (int i = 0; i < 3; ++i) {
    out.saturated_positive[i] = cut[i] > 0 && tau[i] > 0 ? 1.0 : 0.0;
    out.saturated_negative[i] = cut[i] > 0 && tau[i] < 0 ? 1.0 : 0.0;
  }
  last_ = out;
  return out;
}

}  // namespace flyaware
