#include "flyaware/core/post_grasp.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace flyaware {
namespace {

constexpr double kPi = 3.14159265358979323846;

bool finite(const ThrustSample& s) {
  if (!s.specific_force_b.allFinite() || !s.R_wb.allFinite() || !std::isfinite(s.time_s))
    return false;
  for (double w : s.rotor_speed_rad_s) {
    if (!std::isfinite(w))
      return false;
  }
  return true;
}

}  // namespace

double collectiveThrust(const std::array<double, 4>& w, double c_T) {
  double sum = 0.0;
  for (double v : w)
    sum += v * v;
  return c_T * sum;
}

std::string ExternalForceParams::validate() const {
  if (!(mass_kg > 0.0))
    return "dob.mass_kg must be positive";
  if (!(thrust_coefficient > 0.0))
    return "dob.thrust_coefficient must be positive";
  if (!(cutoff_hz > 0.0))
    return "dob.cutoff_hz must be positive";
  return {};
}

bool ExternalForceObserver::update(const ThrustSample& s) {
  if (!finite(s) || (init_ && s.time_s <= last_time_))
    return false;
  const double T = collectiveThrust(s.rotor_speed_rad_s, p_.thrust_coefficient);
  const Eigen::Vector3d raw =
      s.R_wb * (p_.mass_kg * s.specific_force_b - T * Eigen::Vector3d::UnitZ());
  if (!init_) {
    force_ = raw;
    init_ = true;
  } else {
    const double dt = s.time_s - last_time_;
    const double rc = 1.0 / (2.0 * kPi * p_.cutoff_hz);
    force_ += dt / (rc + dt) * (raw - force_);
  }
  last_time_ = s.time_s;
  return true;
}

std::string GraspDetectorParams::validate() const {
  if (!(grasp_threshold_n > 0.0 && release_threshold_n >= 0.0 &&
        release_threshold_n < grasp_threshold_n)) {
    return "grasp.release_threshold_n must lie in [0, grasp_threshold_n)";
  }
  if (!(hold_time_s >= 0.0))
    return "grasp.hold_time_s must be non-negative";
  return {};
}

GraspState GraspDetector::update(double t, const Eigen::Vector3d& force_w) {
  if (!force_w.allFinite() || !std::isfinite(t))
    return state_;
  const double down = -force_w.z();
  switch (state_) {
    case GraspState::kFree:
      if (down > p_.grasp_threshold_n) {
        state_ = GraspState::kContact;
        since_ = t;
      }
      break;
    case GraspState::kContact:
      if (down <= p_.grasp_threshold_n) {
        state_ = GraspState::kFree;
      } else if (t - since_ >= p_.hold_time_s) {
        state_ = GraspState::kGrasped;
        grasp_time_ = since_;
      }
      break;
    case GraspState::kGrasped:
      if (down < p_.release_threshold_n) {
        state_ = GraspState::kReleasing;
        since_ = t;
      }
      break;
    case GraspState::kReleasing:
      if (down >= p_.release_threshold_n) {
        state_ = GraspState::kGrasped;
      } else if (t - since_ >= p_.hold_time_s) {
        state_ = GraspState::kFree;
      }
      break;
  }
  return state_;
}

std::string MassObserverParams::validate() const {
  if (!(mass_kg > 0.0))
    return "dobm.mass_kg must be positive";
  if (!(gain > 0.0))
    return "dobm.gain must be positive";
  if (!(max_payload_kg > 0.0))
    return "dobm.max_payload_kg must be positive";
  return {};
}

bool MassObserver::update(const ThrustSample& s, double c_T, double dt) {
  if (!finite(s) || !std::isfinite(c_T) || !(dt > 0.0) || !std::isfinite(dt))
    return false;
  const Eigen::Vector3d f_w = s.R_wb * s.specific_force_b;  // a + g e3
  const double T = collectiveThrust(s.rotor_speed_rad_s, c_T);
  // Eq. (4), consistent form: the vertical residual of R T e3 - (m_a + m^_o)(a + g e3).
  const double residual =
      (s.R_wb * (T * Eigen::Vector3d::UnitZ())).z() - (p_.mass_kg + m_) * f_w.z();
  m_ += dt * p_.gain / (p_.mass_kg * p_.g) * residual;
  m_ = std::clamp(m_, 0.0, p_.max_payload_kg);
  return true;
}

std::string MassFusionParams::validate() const {
  if (!(mass_kg > 0.0 && min_vertical_accel > 0.0 && process_noise_kg2_s >= 0.0 &&
        initial_meas_var_kg2 > 0.0 && meas_var_time_s > 0.0 && max_payload_kg > 0.0 &&
        load_ramp_s >= 0.0 && hold_arm_speed_rad_s > 0.0 && hold_settle_s >= 0.0))
    return "mass_fusion parameters must be positive (process noise, ramp and settle "
           "non-negative)";
  return {};
}

void MassFusion::reset(double prior_mass_kg, double prior_stddev_kg, double load_on_for_s) {
  m_ = std::clamp(prior_mass_kg, 0.0, p_.max_payload_kg);
  const double sd = std::isfinite(prior_stddev_kg) && prior_stddev_kg > 0.0
                        ? prior_stddev_kg
                        : 0.25 * std::max(prior_mass_kg, 0.05);
  P_ = sd * sd;
  P0_ = P_;
  t_ = std::isfinite(load_on_for_s) ? std::max(0.0, load_on_for_s) : 0.0;
  hold_until_s_ = -1e300;
  R_ = p_.initial_meas_var_kg2;
  prev_m_ = m_, prev_P_ = P_, prev_R_ = R_;
  held_ = false;
}

bool MassFusion::update(const ThrustSample& s, double c_T, double dt) {
  if (!finite(s) || !std::isfinite(c_T) || !(dt > 0.0) || !std::isfinite(dt))
    return false;
  const Eigen::Vector3d f_w = s.R_wb * s.specific_force_b;
  if (f_w.z() < p_.min_vertical_accel)
    return false;
  const double T = collectiveThrust(s.rotor_speed_rad_s, c_T);
  // The mass that zeroes the consistent residual of Eq. (4).
  const double z = (s.R_wb * (T * Eigen::Vector3d::UnitZ())).z() / f_w.z() - p_.mass_kg;
  t_ += dt;
  P_ += p_.process_noise_kg2_s * dt;
  if (!(s.arm_speed_rad_s <= p_.hold_arm_speed_rad_s))  // (unknown: taken as moving)
    hold_until_s_ = s.time_s + p_.hold_settle_s;
  if (s.time_s < hold_until_s_) {
    // The arm moves the payload against the body: no measurement of its mass. The joint state
    // that shows it is a sample old, so the sample before went in already: take it back.
    if (!held_) {
      m_ = prev_m_, P_ = prev_P_, R_ = prev_R_;
      held_ = true;
    }
    return false;
  }
  held_ = false;
  prev_m_ = m_, prev_P_ = P_, prev_R_ = R_;
  if (t_ < p_.load_ramp_s)
    P_ = std::max(P_, P0_);  // the load is still coming on: keep following it
  const double innovation = z - m_;
  const double nu2 = innovation * innovation;
  if (nu2 > 16.0 * (P_ + R_)) {
    // A 4-sigma innovation is a change of the load, not noise: reopen the state's variance
    // (and keep it out of the noise estimate).
    P_ = std::max(P_, 0.25 * nu2);
  } else {
    // Online R: the innovation variance is P + R; average it, R above a floor.
    const double a = std::min(1.0, dt / p_.meas_var_time_s);
    R_ = std::max(1e-8, (1.0 - a) * R_ + a * std::max(0.0, nu2 - P_));
  }
  const double K = P_ / (P_ + R_);
  m_ = std::clamp(m_ + K * innovation, 0.0, p_.max_payload_kg);
  P_ *= 1.0 - K;
  return true;
}

std::string ComOffsetParams::validate() const {
  // (Named as config/onboard.yaml names the two it sets.)
  if (!(std::isfinite(settle_s) && settle_s >= 0.0))
    return "com_offset_settle_s must be a non-negative number";
  if (!(std::isfinite(loaded_time_s) && loaded_time_s > 0.0))
    return "com_offset_loaded_time_s must be a positive number";
  const std::pair<const char*, double> positive[] = {{"baseline_time_s", baseline_time_s},
                                                     {"max_tilt_rad", max_tilt_rad},
                                                     {"max_rate_rad_s", max_rate_rad_s},
                                                     {"max_accel_m_s2", max_accel_m_s2},
                                                     {"freeze_after_s", freeze_after_s},
                                                     {"max_offset_m", max_offset_m},
                                                     {"min_mass_kg", min_mass_kg},
                                                     {"min_offset_m", min_offset_m},
                                                     {"g", g}};
  for (const auto& [key, v] : positive)
    if (!(std::isfinite(v) && v > 0.0))
      return std::string("com_offset.") + key + " must be a positive number";
  return {};
}

bool ComOffsetEstimator::quiet(const Eigen::Matrix3d& R, const Eigen::Vector3d& w,
                               const Eigen::Vector3d& a) const {
  return R.allFinite() && w.allFinite() && a.allFinite() &&
         std::acos(std::clamp(R(2, 2), -1.0, 1.0)) < p_.max_tilt_rad &&
         w.norm() < p_.max_rate_rad_s && a.norm() < p_.max_accel_m_s2;
}

bool ComOffsetEstimator::updateUnloaded(const Eigen::Vector3d& tau, const Eigen::Matrix3d& R,
                                        const Eigen::Vector3d& w, const Eigen::Vector3d& acc,
                                        double dt) {
  if (!tau.allFinite() || !(dt > 0.0) || !quiet(R, w, acc))
    return false;
  base_s_ += dt;
  const double a = std::min(1.0, std::max(dt / p_.baseline_time_s, dt / base_s_));
  base_ += a * (tau.head<2>() - base_);
  return true;
}

void ComOffsetEstimator::startLoaded() {
  loaded_s_ = 0.0;
  since_grasp_s_ = 0.0;
  loaded_.setZero();
  ready_ = false;
}

bool ComOffsetEstimator::updateLoaded(const Eigen::Vector3d& tau, const Eigen::Matrix3d& R,
                                      const Eigen::Vector3d& omega, const Eigen::Vector3d& acc,
                                      double m, double dt) {
  if (!tau.allFinite() || !(dt > 0.0) || !std::isfinite(m) || base_s_ <= 0.0)
    return false;
  since_grasp_s_ += dt;
  // After the lift transient, quiet hover only, and frozen once it has seen enough.
  if (since_grasp_s_ <= p_.settle_s || !quiet(R, omega, acc) || loaded_s_ >= p_.freeze_after_s)
    return false;
  loaded_s_ += dt;
  const double a = std::min(1.0, std::max(dt / p_.loaded_time_s, dt / loaded_s_));
  loaded_ += a * (tau.head<2>() - loaded_);
  if (m < p_.min_mass_kg || loaded_s_ < p_.loaded_time_s)
    return false;
  const Eigen::Vector2d d = loaded_ - base_;
  const double weight = m * p_.g;
  offset_ = Eigen::Vector2d(-d.y() / weight, d.x() / weight);
  const double n = offset_.norm();
  if (n > p_.max_offset_m)
    offset_ *= p_.max_offset_m / n;
  ready_ = true;
  return true;
}

std::string ThrustCalibrationParams::validate() const {
  if (!(mass_kg > 0.0 && max_speed_m_s > 0.0 && max_accel_m_s2 > 0.0 && time_constant_s > 0.0)) {
    return "thrust_calibration parameters must be positive";
  }
  return {};
}

bool ThrustCalibrator::update(const ThrustSample& s, const Eigen::Vector3d& v,
                              const Eigen::Vector3d& a, double dt) {
  if (!finite(s) || !v.allFinite() || !a.allFinite() || !(dt > 0.0))
    return false;
  if (v.norm() > p_.max_speed_m_s || a.norm() > p_.max_accel_m_s2)
    return false;
  double sum = 0.0;
  for (double w : s.rotor_speed_rad_s)
    sum += w * w;
  if (sum <= 0.0)
    return false;
  // Thrust along body z balances m_a times the specific force along body z.
  const double sample = p_.mass_kg * s.specific_force_b.z() / sum;
  if (!(sample > 0.0))
    return false;
  hover_s_ += dt;
  // Running mean first, then an exponential average with the configured time constant.
  const double weight = std::max(dt / hover_s_, dt / p_.time_constant_s);
  c_T_ += std::min(1.0, weight) * (sample - c_T_);
  return true;
}

}  // namespace flyaware
