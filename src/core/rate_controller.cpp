#include "flyaware/core/rate_controller.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace flyaware {
namespace {
constexpr double kPi = 3.14159265358979323846;
}

std::string RateControlParams::validate() const {
  const auto nonneg = [](const Eigen::Vector3d& v) {
    return v.allFinite() && (v.array() >= 0.0).all();
  };
  if (!nonneg(P))
    return "rate.P must be non-negative";
  if (!nonneg(I))
    return "rate.I must be non-negative";
  if (!nonneg(D))
    return "rate.D must be non-negative";
  if (!FF.allFinite())
    return "rate.FF must be finite";
  if (!nonneg(K))
    return "rate.K must be non-negative";
  if (!nonneg(integrator_limit))
    return "rate.integrator_limit must be non-negative";
  if (!torque_scale_nm.allFinite() || (torque_scale_nm.array() <= 0.0).any()) {
    return "rate.torque_scale_nm must be positive";
  }
  if (!(dgyro_cutoff_hz > 0.0))
    return "rate.dgyro_cutoff_hz must be positive";
  if (!(min_dt_s > 0.0 && max_dt_s > min_dt_s))
    return "rate.min_dt_s/max_dt_s must satisfy 0 < min < max";
  return {};
}

RateController::RateController(const RateControlParams& params) : params_(params) {}

void RateController::setSaturation(const Eigen::Vector3d& positive,
                                   const Eigen::Vector3d& negative) {
  sat_pos_ = positive;
  sat_neg_ = negative;
}

void RateController::resetIntegral() {
  integral_.setZero();
}

Eigen::Vector3d RateController::update(const Eigen::Vector3d& rate, const Eigen::Vector3d& rate_sp,
                                       double dt, bool landed, const Eigen::Vector3d& kk) {
  // Finite checks before anything touches the state; a bad dt is refused too.
  if (!rate.allFinite() || !rate_sp.allFinite() || !kk.allFinite() || !std::isfinite(dt) ||
      dt < params_.min_dt_s || dt > params_.max_dt_s) {
    status_.holding = true;
    ++status_.invalid_inputs;
    return last_output_;
  }
  status_.holding = false;
  // D on the measurement: low-passed finite difference of the measured rate.
  if (have_rate_) {
    const double rc = 1.0 / (2.0 * kPi * params_.dgyro_cutoff_hz);
    const double a = dt / (rc + dt);
    accel_ += a * ((rate - last_rate_) / dt - accel_);
  }
  last_rate_ = rate;
  have_rate_ = true;

  const Eigen::Vector3d err = rate_sp - rate;
  const Eigen::Vector3d P = params_.K.cwiseProduct(params_.P);
  const Eigen::Vector3d D = params_.K.cwiseProduct(params_.D);
  // Eq. (11): the whole PID, integral included, is multiplied by the schedule K_k.
  const Eigen::Vector3d pid = P.cwiseProduct(err) + integral_ - D.cwiseProduct(accel_);
  const Eigen::Vector3d normalized = pid.cwiseProduct(kk) + params_.FF.cwiseProduct(rate_sp);

  if (!landed) {
    const Eigen::Vector3d I = params_.K.cwiseProduct(params_.I);
    for (int i = 0; i < 3; ++i) {
      double e = err[i];
      if (sat_pos_[i] > 0.0)
        e = std::min(e, 0.0);  // do not wind further into saturation
      if (sat_neg_[i] > 0.0)
        e = std::max(e, 0.0);
      const double x = e / (400.0 * kPi / 180.0);
      const double factor = std::max(0.0, 1.0 - x * x);
      const double next = integral_[i] + factor * I[i] * e * dt;
      if (std::isfinite(next)) {
        integral_[i] = std::clamp(next, -params_.integrator_limit[i], params_.integrator_limit[i]);
      }
    }
  }
  status_.integral = integral_;
  last_output_ = normalized.cwiseProduct(params_.torque_scale_nm);
  return last_output_;
}

}  // namespace flyaware
