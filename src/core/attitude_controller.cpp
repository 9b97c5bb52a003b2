#include "flyaware/core/attitude_controller.h"

#include <Eigen/Dense>

namespace flyaware {

std::string AttitudeControlParams::validate() const {
  if (!P.allFinite() || (P.array() < 0.0).any())
    return "attitude.P must be non-negative";
  if (!rate_limit_rad_s.allFinite() || (rate_limit_rad_s.array() <= 0.0).any()) {
    return "attitude.rate_limit_rad_s must be positive";
  }
  return {};
}

Eigen::Vector3d AttitudeController::update(const Eigen::Quaterniond& q,
                                           const Eigen::Quaterniond& q_des,
                                           const Eigen::Vector3d& rate_ff, bool* ok) {
  const bool finite = q.coeffs().allFinite() && q_des.coeffs().allFinite() && rate_ff.allFinite() &&
                      q.norm() > 1e-6 && q_des.norm() > 1e-6;
  if (ok)
    *ok = finite;
  if (!finite)
    return last_;
  const Eigen::Matrix3d R = q.normalized().toRotationMatrix();
  const Eigen::Matrix3d Rd = q_des.normalized().toRotationMatrix();
  const Eigen::Matrix3d E = 0.5 * (Rd.transpose() * R - R.transpose() * Rd);
  error_ = Eigen::Vector3d(E(2, 1), E(0, 2), E(1, 0));
  // The desired rate, expressed in the current body axes.
  const Eigen::Vector3d ff = R.transpose() * Rd * rate_ff;
  last_ = (-params_.P.cwiseProduct(error_) + ff)
              .cwiseMax(-params_.rate_limit_rad_s)
              .cwiseMin(params_.rate_limit_rad_s);
  return last_;
}

}  // namespace flyaware
