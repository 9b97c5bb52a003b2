// The inner loops as they run on the vehicle at the IMU rate: attitude -> rate (PX4 PID with the
// IAGS schedule, or with the L1 / DOB augmentation) -> mixer. Shared by the rate_controller node
// and the in-process flight stack so both fly the same code.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "flyaware/core/attitude_controller.h"
#include "flyaware/core/mixer.h"
#include "flyaware/core/rate_augmentation.h"
#include "flyaware/core/rate_controller.h"

namespace flyaware {

/// The rate-loop variant: the PX4 baseline, L1 or DOB augmentation, or IAGS (Eq. 11, 14).
enum class RateMode { kPx4, kL1, kDob, kIags, kIagsDob };

/// IAGS: the rate gains scheduled on the inertia (Eq. 14): iags and iags_dob.
inline bool schedulesInertia(RateMode m) {
  return m == RateMode::kIags || m == RateMode::kIagsDob;
}
/// The DOB torque compensation of the baseline of Table IV's group 2: dob and iags_dob.
inline bool usesDob(RateMode m) {
  return m == RateMode::kDob || m == RateMode::kIagsDob;
}

/// One cycle's result.
struct RateLoopOutput {
  MixerOutput mixer;
  Eigen::Vector3d torque_demand_nm = Eigen::Vector3d::Zero();
  Eigen::Vector3d rate_sp_rad_s = Eigen::Vector3d::Zero();
  bool holding = false;  ///< an input was invalid: the last good output was held
};

class RateLoop {
 public:
  RateLoop(RateMode mode, const Eigen::Matrix3d& J_a, const AttitudeControlParams& attitude,
           const RateControlParams& rate, const MixerParams& mixer, const L1Params& l1,
           const DobParams& dob);

  /// Attitude q (world <- base), target q_des and thrust [N], gyro [rad/s], schedule diag(K_k)
  /// (used in IAGS mode only), dt [s]; `injection_nm` is added to the torque demand; `rate_ff`
  /// is the feed-forward body rate in q_des's axes (AttitudeTarget.body_rate).
  RateLoopOutput update(const Eigen::Quaterniond& q, const Eigen::Quaterniond& q_des,
                        double thrust_n, const Eigen::Vector3d& gyro_rad_s,
                        const Eigen::Vector3d& kk_diag, double dt, bool landed,
                        const Eigen::Vector3d& injection_nm = Eigen::Vector3d::Zero(),
                        const Eigen::Vector3d& rate_ff = Eigen::Vector3d::Zero());

  /// The same below the attitude loop: a body-rate setpoint [rad/s] given (an offboard attitude
  /// loop's, as PX4 takes SET_ATTITUDE_TARGET with body rates).
  RateLoopOutput updateRates(const Eigen::Vector3d& rate_sp_rad_s, double thrust_n,
                             const Eigen::Vector3d& gyro_rad_s, const Eigen::Vector3d& kk_diag,
                             double dt, bool landed);
  RateMode mode() const { return mode_; }
  const RateController& rate() const { return rate_; }

 private:
  RateLoopOutput rates(RateLoopOutput out, double thrust, const Eigen::Vector3d& gyro,
                       const Eigen::Vector3d& kk_diag, double dt, bool landed,
                       const Eigen::Vector3d& injection);
  RateMode mode_;
  AttitudeController att_;
  RateController rate_;
  Mixer mixer_;
  L1RotationalAugmentation l1_;
  RotationalDisturbanceObserver dob_;
  Eigen::Vector3d applied_ = Eigen::Vector3d::Zero();
};

}  // namespace flyaware
