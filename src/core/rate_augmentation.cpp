#include "flyaware/core/rate_augmentation.h"

#include <Eigen/Dense>
#include <cmath>

namespace flyaware {
namespace {

bool goodDt(double dt) {
  return std::isfinite(dt) && dt > 0.0 && dt < 0.1;
}

// One step of a first-order low-pass at `cutoff` [rad/s] (exact discretization).
void lowPass(Eigen::Vector3d& state, const Eigen::Vector3d& input, double cutoff, double dt) {
  state += (1.0 - std::exp(-cutoff * dt)) * (input - state);
}

}  // namespace

std::string L1Params::validate() const {
  if (!A_s.allFinite() || (A_s.array() >= 0.0).any())
    return "l1.A_s must be negative (Hurwitz)";
  if (!(cutoff1_rad_s > 0.0 && cutoff2_rad_s > 0.0))
    return "l1.cutoff1/2_rad_s must be positive";
  return {};
}

std::string DobParams::validate() const {
  if (!(cutoff_rad_s > 0.0 && accel_cutoff_rad_s > 0.0))
    return "dob cut-offs must be positive";
  return {};
}

L1RotationalAugmentation::L1RotationalAugmentation(const Eigen::Matrix3d& J, const L1Params& p)
    : J_(J), J_inv_(J.inverse()), p_(p) {}

void L1RotationalAugmentation::reset() {
  init_ = false;
  sigma_m_.setZero();
  lpf1_.setZero();
  lpf2_.setZero();
}

Eigen::Vector3d L1RotationalAugmentation::update(const Eigen::Vector3d& w,
                                                 const Eigen::Vector3d& tau, double dt) {
  if (!w.allFinite() || !tau.allFinite() || !goodDt(dt))
    return -lpf2_;
  if (!init_) {
    w_hat_ = w;
    init_ = true;
  }
  // Piecewise-constant adaptation: sigma^ = -Phi^-1 mu e, Phi = A_s^-1 (e^{A_s T} - I), mu = e^{A_s
  // T}.
  const Eigen::Vector3d e = w_hat_ - w;
  Eigen::Vector3d sigma_acc;
  for (int i = 0; i < 3; ++i) {
    const double a = p_.A_s[i], ex = std::exp(a * dt);
    const double phi = (ex - 1.0) / a;
    sigma_acc[i] = -(ex / phi) * e[i];
  }
  sigma_m_ = J_ * sigma_acc;
  // Predictor: w^_dot = J^-1 (tau + sigma^) + A_s (w^ - w).
  w_hat_ += dt * (J_inv_ * (tau + sigma_m_) + p_.A_s.cwiseProduct(e));
  // Compensation: the disturbance through the cascaded moment low-passes, negated.
  lowPass(lpf1_, sigma_m_, p_.cutoff1_rad_s, dt);
  lowPass(lpf2_, lpf1_, p_.cutoff2_rad_s, dt);
  return -lpf2_;
}

RotationalDisturbanceObserver::RotationalDisturbanceObserver(const Eigen::Matrix3d& J,
                                                             const DobParams& p)
    : J_(J), p_(p) {}

void RotationalDisturbanceObserver::reset() {
  init_ = false;
  accel_.setZero();
  d_hat_.setZero();
}

Eigen::Vector3d RotationalDisturbanceObserver::update(const Eigen::Vector3d& w,
                                                      const Eigen::Vector3d& tau, double dt) {
  if (!w.allFinite() || !tau.allFinite() || !goodDt(dt))
    return -d_hat_;
  if (!init_) {
    last_w_ = w;
    init_ = true;
    return -d_hat_;
  }
  lowPass(accel_, (w - last_w_) / dt, p_.accel_cutoff_rad_s, dt);
  last_w_ = w;
  // What the nominal model cannot explain (gyroscopic term included) is the disturbance.
  const Eigen::Vector3d residual = J_ * accel_ + w.cross(J_ * w) - tau;
  lowPass(d_hat_, residual, p_.cutoff_rad_s, dt);
  return -d_hat_;
}

}  // namespace flyaware
