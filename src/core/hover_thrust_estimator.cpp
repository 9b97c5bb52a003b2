#include "flyaware/core/hover_thrust_estimator.h"

#include <algorithm>
#include <cmath>

namespace flyaware {

std::string HoverThrustParams::validate() const {
  if (!(process_noise_kg > 0.0 && std::isfinite(process_noise_kg)))
    return "hover_thrust.process_noise_kg must be positive";
  if (!(accel_noise_m_s2 > 0.0 && std::isfinite(accel_noise_m_s2)))
    return "hover_thrust.accel_noise_m_s2 must be positive";
  if (!(accel_cutoff_hz > 0.0 && std::isfinite(accel_cutoff_hz)))
    return "hover_thrust.accel_cutoff_hz must be positive";
  if (!(gate_sigma > 0.0))
    return "hover_thrust.gate_sigma must be positive";
  if (!(gate_reset_s > 0.0))
    return "hover_thrust.gate_reset_s must be positive";
  if (!(max_vertical_speed_m_s > 0.0))
    return "hover_thrust.max_vertical_speed_m_s must be positive";
  if (!(min_mass_kg > 0.0 && max_mass_kg > min_mass_kg && std::isfinite(max_mass_kg)))
    return "hover_thrust.min_mass_kg/max_mass_kg must satisfy 0 < min < max";
  if (!(initial_std_kg > 0.0 && std::isfinite(initial_std_kg)))
    return "hover_thrust.initial_std_kg must be positive";
  return {};
}

HoverThrustEstimator::HoverThrustEstimator(const HoverThrustParams& params, double initial_mass_kg)
    : params_(params),
      mass_(std::clamp(initial_mass_kg, params.min_mass_kg, params.max_mass_kg)),
      P_(params.initial_std_kg * params.initial_std_kg) {}

double HoverThrustEstimator::stddev() const {
  return std::sqrt(P_);
}

double HoverThrustEstimator::update(const Eigen::Vector3d& v, double dt, double thrust_n,
                                    double b3_z) {
  if (!v.allFinite() || !std::isfinite(dt) || dt <= 0.0 || !std::isfinite(thrust_n) ||
      !std::isfinite(b3_z)) {
    return mass_;
  }
  if (!have_v_) {
    last_vz_ = v.z();
    have_v_ = true;
    return mass_;
  }
  const double acc = (v.z() - last_vz_) / dt;
  last_vz_ = v.z();
  const double force = thrust_n * b3_z;  // vertical part of the commanded thrust
  const double a = dt / (1.0 / (2.0 * M_PI * params_.accel_cutoff_hz) + dt);
  if (!have_lp_) {
    acc_lp_ = acc;
    thrust_lp_ = force;
    have_lp_ = true;
  } else {
    acc_lp_ += a * (acc - acc_lp_);
    thrust_lp_ += a * (force - thrust_lp_);
  }
  // Predict: a random walk of the mass.
  P_ += params_.process_noise_kg * params_.process_noise_kg * dt;
  if (std::abs(v.z()) > params_.max_vertical_speed_m_s || thrust_lp_ <= 0.0)
    return mass_;
  // Fuse a_z = F / m - g, H = d a_z / d m = -F / m^2. The discrete measurement noise is the
  // filtered acceleration's std.
  const double pred = thrust_lp_ / mass_ - params_.g;
  const double H = -thrust_lp_ / (mass_ * mass_);
  const double R = params_.accel_noise_m_s2 * params_.accel_noise_m_s2;
  const double S = H * P_ * H + R;
  const double innov = acc_lp_ - pred;
  if (innov * innov > params_.gate_sigma * params_.gate_sigma * S) {
    ++rejected_;
    rejected_for_s_ += dt;
    // A spike is skipped; a persistent one is a new load (a grasp): reopen the covariance as
    // PX4's estimator does when its innovation test ratio stays high.
    if (rejected_for_s_ >= params_.gate_reset_s) {
      P_ = std::max(P_, params_.initial_std_kg * params_.initial_std_kg);
      rejected_for_s_ = 0.0;
    }
    return mass_;
  }
  rejected_for_s_ = 0.0;
  const double K = P_ * H / S;
  mass_ = std::clamp(mass_ + K * innov, params_.min_mass_kg, params_.max_mass_kg);
  P_ = std::max((1.0 - K * H) * P_, 1e-12);
  return mass_;
}

}  // namespace flyaware
