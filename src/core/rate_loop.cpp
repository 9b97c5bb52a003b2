#include "flyaware/core/rate_loop.h"

namespace flyaware {

RateLoop::RateLoop(RateMode mode, const Eigen::Matrix3d& J_a, const AttitudeControlParams& attitude,
                   const RateControlParams& rate, const MixerParams& mixer, const L1Params& l1,
                   const DobParams& dob)
    : mode_(mode), att_(attitude), rate_(rate), mixer_(mixer), l1_(J_a, l1), dob_(J_a, dob) {}

RateLoopOutput RateLoop::update(const Eigen::Quaterniond& q, const Eigen::Quaterniond& q_des,
                                double thrust, const Eigen::Vector3d& gyro,
                                const Eigen::Vector3d& kk_diag, double dt, bool landed,
                                const Eigen::Vector3d& injection, const Eigen::Vector3d& rate_ff) {
  RateLoopOutput out;
  bool att_ok = true;
  out.rate_sp_rad_s = att_.update(q, q_des, rate_ff, &att_ok);
  out = rates(out, thrust, gyro, kk_diag, dt, landed, injection);
  out.holding = out.holding || !att_ok;
  return out;
}

RateLoopOutput RateLoop::updateRates(const Eigen::Vector3d& rate_sp, double thrust,
                                     const Eigen::Vector3d& gyro, const Eigen::Vector3d& kk_diag,
                                     double dt, bool landed) {
  RateLoopOutput out;
  out.rate_sp_rad_s = rate_sp;
  return rates(out, thrust, gyro, kk_diag, dt, landed, Eigen::Vector3d::Zero());
}

RateLoopOutput RateLoop::rates(RateLoopOutput out, double thrust, const Eigen::Vector3d& gyro,
                               const Eigen::Vector3d& kk_diag, double dt, bool landed,
                               const Eigen::Vector3d& injection) {
  const Eigen::Vector3d kk = schedulesInertia(mode_) ? kk_diag : Eigen::Vector3d::Ones();
  Eigen::Vector3d tau = rate_.update(gyro, out.rate_sp_rad_s, dt, landed, kk);  // Eq. (11)
  if (mode_ == RateMode::kL1)
    tau += l1_.update(gyro, applied_, dt);
  if (usesDob(mode_))
    tau += dob_.update(gyro, applied_, dt);
  out.torque_demand_nm = tau + injection;
  out.mixer = mixer_.mix(thrust, out.torque_demand_nm);
  rate_.setSaturation(out.mixer.saturated_positive, out.mixer.saturated_negative);
  applied_ = out.mixer.achieved.tail<3>();
  out.holding = rate_.status().holding;
  return out;
}

}  // namespace flyaware
