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
  if (!(gyro_rate_hz > 0.0 && std::isfinite(gyro_rate_hz)))
    return "rate.gyro_rate_hz must be positive";
  return {};
}

void RateControlParams::usePx4Semantics() {
  dt_handling = DtHandling::kPx4Clamp;
  nan_handling = NanHandling::kPx4PerAxis;
  derivative = DerivativeFilter::kPx4;
  startup = Startup::kPx4Zero;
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
  const bool px4_nan = params_.nan_handling == NanHandling::kPx4PerAxis;
  // Checks before anything touches the state.
  bool bad = !kk.allFinite() || !std::isfinite(dt);
  if (!px4_nan)
    bad = bad || !rate.allFinite() || !rate_sp.allFinite();
  const double sample_dt = dt;  // the sample interval, before the loop's clamp
  if (!bad && params_.dt_handling == DtHandling::kPx4Clamp)
    dt = std::clamp(dt, 0.000125, 0.02);  // mc_rate_control's guard
  else if (!bad)
    bad = dt < params_.min_dt_s || dt > params_.max_dt_s;
  if (bad) {
    status_.holding = true;
    ++status_.invalid_inputs;
    return last_output_;
  }
  status_.holding = false;
  status_.zeroed_axes = 0;
  unsigned valid = 0;  // axes with a finite rate and setpoint
  for (int i = 0; i < 3; ++i)
    if (std::isfinite(rate[i]) && std::isfinite(rate_sp[i]))
      valid |= 1u << i;
  if (valid != 0x7u)
    ++status_.invalid_inputs;

  // D on the measurement: low-passed finite difference of the measured rate (a non-finite rate
  // sample leaves its axis's filter as it was).
  if (params_.startup == Startup::kPx4Zero)
    have_rate_ = true;  // last_rate_ starts at 0: the first sample is differentiated against it
  const bool px4 = params_.derivative == DerivativeFilter::kPx4;
  const double rc = 1.0 / (2.0 * kPi * params_.dgyro_cutoff_hz);
  const double dt0 = 1.0 / params_.gyro_rate_hz;
  const double a = px4 ? dt0 / (dt0 + rc) : dt / (rc + dt);
  const double inv_dt = px4 ? 1.0 / std::clamp(sample_dt, 0.00002, 0.02) : 0.0;
  for (int i = 0; i < 3; ++i) {
    if (!std::isfinite(rate[i]))
      continue;
    if (have_rate_) {
      const double diff = rate[i] - last_rate_[i];
      accel_[i] += a * ((px4 ? diff * inv_dt : diff / dt) - accel_[i]);
    }
    last_rate_[i] = rate[i];
  }
  have_rate_ = true;

  const Eigen::Vector3d err = rate_sp - rate;
  // Eq. (11) (paper): the whole PID, integral included, times K_k. px4_param: K_k times the
  // gains, as MC_*RATE_K; the integral holds int(K_k K I e) and is limited as it is.
  const Eigen::Vector3d gain_k =
      params_.iags_form == IagsForm::kPx4Param ? params_.K.cwiseProduct(kk) : params_.K;
  const Eigen::Vector3d out_k =
      params_.iags_form == IagsForm::kPx4Param ? Eigen::Vector3d::Ones() : kk;
  const Eigen::Vector3d P = gain_k.cwiseProduct(params_.P);
  const Eigen::Vector3d D = gain_k.cwiseProduct(params_.D);
  const Eigen::Vector3d pid = P.cwiseProduct(err) + integral_ - D.cwiseProduct(accel_);
  Eigen::Vector3d normalized = pid.cwiseProduct(out_k) + params_.FF.cwiseProduct(rate_sp);
  for (int i = 0; i < 3; ++i) {
    if (!std::isfinite(normalized[i])) {  // px4_per_axis only: the axis is sent as 0
      normalized[i] = 0.0;
      status_.zeroed_axes |= 1u << i;
    }
  }

  if (!landed) {
    const Eigen::Vector3d I = gain_k.cwiseProduct(params_.I);
    for (int i = 0; i < 3; ++i) {
      if (!(valid & (1u << i)))
        continue;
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
