#include "flyaware/core/sensor_failsafe.h"

#include <cmath>
#include <cstdio>

namespace flyaware {
namespace {

constexpr double kG = 9.81;
constexpr double kSlackS = 1e-6;    // the nanosecond rounding of simulated stamps
constexpr double kMaxStepS = 0.05;  // a longer gap between IMU samples is not integrated over

bool finite(const FailsafeOdometry& o) {
  return std::isfinite(o.t_s) && o.p_w.allFinite() && o.v_w.allFinite() &&
         o.q_wb.coeffs().allFinite() && o.w_b.allFinite() && o.q_wb.norm() > 0.5;
}

double yawOf(const Eigen::Quaterniond& q) {
  return std::atan2(2.0 * (q.w() * q.z() + q.x() * q.y()),
                    1.0 - 2.0 * (q.y() * q.y() + q.z() * q.z()));
}

}  // namespace

std::string SensorFailsafeParams::validate() const {
  const auto pos = [](double v) { return std::isfinite(v) && v > 0.0; };
  if (!pos(imu_timeout_s))
    return "imu_timeout_s must be a positive number";
  if (imu_stuck_samples < 2)
    return "imu_stuck_samples must be at least 2";
  if (!pos(odom_stale_s) || !pos(odom_lost_s) || !pos(odom_descend_s))
    return "odom_stale_s, odom_lost_s and odom_descend_s must be positive numbers";
  if (!(odom_stale_s < odom_lost_s && odom_lost_s <= odom_descend_s))
    return "need odom_stale_s < odom_lost_s <= odom_descend_s";
  if (!(std::isfinite(descent_speed_m_s) && descent_speed_m_s >= 0.0))
    return "descent_speed_m_s must be a number >= 0";
  if (!pos(odom_latency_warn_s) ||
      !(std::isfinite(odom_latency_confirm_s) && odom_latency_confirm_s >= 0.0))
    return "odom_latency_warn_s must be a positive number and odom_latency_confirm_s one >= 0";
  if (const std::string e = latency.validate(); !e.empty())
    return e;
  return hold.validate();
}

SensorFailsafe::SensorFailsafe(const SensorFailsafeParams& p)
    : p_(p), latency_(p.latency), hold_(p.hold) {}

bool SensorFailsafe::odometry(const FailsafeOdometry& o) {
  if (!finite(o) || (odom_ && o.t_s <= odom_->t_s))
    return false;
  odom_ = o;
  odom_->q_wb.normalize();
  latency_.reference(o.t_s, o.w_b);
  if (const LatencyEstimator::Estimate e = latency_.estimate(); e.valid) {
    latency_s_ = e.lag_s;  // without the motion to tell, the last verdict stands
    if (e.lag_s <= p_.odom_latency_warn_s)
      late_since_.reset();
    else if (!late_since_)
      late_since_ = o.t_s;
  }
  mocap_used_ = false;
  dr_t_ = o.t_s;
  dr_p_ = o.p_w;
  dr_v_ = o.v_w;
  dr_q_ = odom_->q_wb;
  hold_ref_.reset();
  return true;
}

bool SensorFailsafe::imu(double t_s, const Eigen::Vector3d& gyro, const Eigen::Vector3d& accel) {
  if (!std::isfinite(t_s))
    return false;
  if (seen_t_ && t_s <= *seen_t_)
    return last_valid_;  // a sample seen already (a repeated tick): its verdict, nothing counted
  seen_t_ = t_s;
  last_valid_ = false;
  if (!gyro.allFinite() || !accel.allFinite())
    return false;
  repeats_ =
      (repeats_ > 0 && gyro == last_raw_gyro_ && accel == last_raw_accel_) ? repeats_ + 1 : 1;
  last_raw_gyro_ = gyro;
  last_raw_accel_ = accel;
  if (repeats_ >= p_.imu_stuck_samples)
    return false;
  last_valid_ = true;
  imu_t_ = t_s;
  gyro_ = gyro;
  latency_.gyro(t_s, gyro);
  if (odom_ && t_s > dr_t_) {
    const double dt = t_s - dr_t_;
    if (dt <= kMaxStepS) {
      // Strapdown: the attitude with the body rates, then the specific force in world axes.
      const Eigen::Vector3d dtheta = gyro * dt;
      const double angle = dtheta.norm();
      if (angle > 0.0)
        dr_q_ = (dr_q_ * Eigen::Quaterniond(Eigen::AngleAxisd(angle, dtheta / angle))).normalized();
      const Eigen::Vector3d a_w = dr_q_ * accel - Eigen::Vector3d(0.0, 0.0, kG);
      dr_p_ += dr_v_ * dt + 0.5 * a_w * dt * dt;
      dr_v_ += a_w * dt;
    }
    dr_t_ = t_s;
  }
  return true;
}

SensorFailsafe::Inputs SensorFailsafe::at(double t_s) const {
  Inputs in;
  in.imu_lost = !imu_t_ || t_s - *imu_t_ > p_.imu_timeout_s + kSlackS;
  if (imu_t_)
    in.imu_lost_since_s = *imu_t_;
  if (!in.imu_lost) {
    in.rates_from = RateSource::kImu;
    in.rates_rad_s = gyro_;
  } else if (odom_) {
    in.rates_from = RateSource::kMocap;
    in.rates_rad_s = odom_->w_b;
    in.fresh_mocap = !mocap_used_;
  }
  if (!odom_)
    return in;
  const double age = t_s - odom_->t_s;
  in.odom_stale = age > p_.odom_stale_s + kSlackS;
  in.odom_lost = age > p_.odom_lost_s + kSlackS;
  in.descending = age > p_.odom_descend_s + kSlackS;
  in.odom_lost_since_s = odom_->t_s;
  if (latency_s_)
    in.odom_latency_s = *latency_s_;
  in.odom_late = late_since_ && odom_->t_s - *late_since_ >= p_.odom_latency_confirm_s - kSlackS;
  in.attitude = in.odom_stale && !in.imu_lost ? dr_q_ : odom_->q_wb;
  return in;
}

void SensorFailsafe::usedMocap() {
  mocap_used_ = true;
}

ThrustAttitude SensorFailsafe::holdTarget(double t_s, double mass_kg, double dt_s) {
  if (!hold_ref_) {
    FlatReference r;
    r.p = dr_p_;
    r.yaw = yawOf(dr_q_);
    hold_ref_ = r;
  }
  FlatReference ref = *hold_ref_;
  if (odom_) {
    const double descending_s = t_s - (odom_->t_s + p_.odom_descend_s);
    if (descending_s > 0.0) {
      ref.p.z() -= p_.descent_speed_m_s * descending_s;
      ref.v.z() = -p_.descent_speed_m_s;
    }
  }
  return hold_.update(dr_p_, dr_v_, dr_q_, ref, mass_kg, dt_s, false);
}

bool SensorFailsafe::loopRuns(const Inputs& in) {
  return !in.imu_lost || (in.rates_from == RateSource::kMocap && in.fresh_mocap);
}

ThrustAttitude SensorFailsafe::loopTarget(double t_s, const Inputs& in,
                                          const ThrustAttitude& commanded, double mass_kg,
                                          double dt_s) {
  if (!in.odom_lost)
    return commanded;
  ThrustAttitude h = holdTarget(t_s, mass_kg, dt_s);
  h.rate_ff.setZero();
  return h;
}

std::string SensorFailsafe::describe(const Inputs& in) {
  std::string s;
  if (in.imu_lost)
    s = in.rates_from == RateSource::kMocap ? "IMU lost: flying on the motion capture's body rates"
                                            : "IMU and odometry lost: holding the last output";
  if (in.odom_lost) {
    if (!s.empty())
      s += "; ";
    s += in.descending ? "odometry lost: controlled descent on dead reckoning"
                       : "odometry lost: position hold on dead reckoning";
  } else if (in.odom_late) {
    if (!s.empty())
      s += "; ";
    char buf[96];
    std::snprintf(buf, sizeof buf, "odometry %.0f ms behind the IMU: flying on it as it is",
                  1e3 * in.odom_latency_s);
    s += buf;
  }
  return s;
}

}  // namespace flyaware
