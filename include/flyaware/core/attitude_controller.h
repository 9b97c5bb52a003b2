// Geometric attitude controller on SO(3) (paper Sec. IV-B, after Lyu et al. 2017): the rate
// setpoint from the attitude error e_R = 1/2 vee(R_d^T R - R^T R_d), PX4 gains and rate limits.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>

namespace flyaware {

struct AttitudeControlParams {
  Eigen::Vector3d P = Eigen::Vector3d(6.5, 6.5, 2.8);  ///< MC_ROLL_P, MC_PITCH_P, MC_YAW_P [1/s]
  /// MC_ROLLRATE_MAX, MC_PITCHRATE_MAX, MC_YAWRATE_MAX: 220, 220, 200 deg/s [rad/s]
  Eigen::Vector3d rate_limit_rad_s = Eigen::Vector3d(3.8397, 3.8397, 3.4907);

  std::string validate() const;
};

/// Rate setpoint [rad/s, body] that turns R towards R_d, plus the feed-forward body rate.
class AttitudeController {
 public:
  explicit AttitudeController(const AttitudeControlParams& params = {}) : params_(params) {}

  /// Holds the last output (and returns false in `ok`) on non-finite input.
  Eigen::Vector3d update(const Eigen::Quaterniond& q, const Eigen::Quaterniond& q_des,
                         const Eigen::Vector3d& rate_ff_rad_s = Eigen::Vector3d::Zero(),
                         bool* ok = nullptr);

  /// The geometric attitude error e_R (body axes) of the last update.
  const Eigen::Vector3d& error() const { return error_; }

 private:
  AttitudeControlParams params_;
  Eigen::Vector3d error_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d last_ = Eigen::Vector3d::Zero();
};

}  // namespace flyaware
