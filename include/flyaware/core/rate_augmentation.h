// The rotational baselines the paper compares IAGS with: L1 adaptive augmentation (L1Quad,
// rotational dynamics only) and disturbance-observer (DOB) compensation. Both add a torque to
// the PX4 rate loop's output and model the vehicle with its unloaded inertia J_a.
#pragma once

#include <Eigen/Core>
#include <string>

namespace flyaware {

struct L1Params {
  Eigen::Vector3d A_s =
      Eigen::Vector3d::Constant(-10.0);  ///< Hurwitz predictor matrix (diag) [1/s]
  double cutoff1_rad_s = 5.0;            ///< first moment low-pass
  double cutoff2_rad_s = 10.0;           ///< second moment low-pass (cascaded)
  std::string validate() const;
};

/// L1 adaptive augmentation of J w_dot = tau + sigma: state predictor, piecewise-constant
/// adaptation, low-pass filtered compensation -C(s) sigma^.
class L1RotationalAugmentation {
 public:
  L1RotationalAugmentation(const Eigen::Matrix3d& J_nominal, const L1Params& params = {});
  /// w: measured body rate; tau_applied: torque delivered last cycle [N m]. Returns the
  /// compensation torque to add [N m]; holds it on non-finite input or a bad dt.
  Eigen::Vector3d update(const Eigen::Vector3d& w, const Eigen::Vector3d& tau_applied, double dt);
  const Eigen::Vector3d& disturbance() const { return sigma_m_; }  ///< sigma^ in N m
  void reset();

 private:
  Eigen::Matrix3d J_, J_inv_;
  L1Params p_;
  Eigen::Vector3d w_hat_ = Eigen::Vector3d::Zero(), sigma_m_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d lpf1_ = Eigen::Vector3d::Zero(), lpf2_ = Eigen::Vector3d::Zero();
  bool init_ = false;
};

struct DobParams {
  double cutoff_rad_s = 15.0;        ///< Q-filter bandwidth
  double accel_cutoff_rad_s = 60.0;  ///< low-pass of the differentiated rate
  std::string validate() const;
};

/// Rotational DOB: d^ = Q(s) [J_a w_dot - tau_applied]; compensation -d^.
class RotationalDisturbanceObserver {
 public:
  RotationalDisturbanceObserver(const Eigen::Matrix3d& J_nominal, const DobParams& params = {});
  Eigen::Vector3d update(const Eigen::Vector3d& w, const Eigen::Vector3d& tau_applied, double dt);
  const Eigen::Vector3d& disturbance() const { return d_hat_; }
  void reset();

 private:
  Eigen::Matrix3d J_;
  DobParams p_;
  Eigen::Vector3d last_w_ = Eigen::Vector3d::Zero(), accel_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d d_hat_ = Eigen::Vector3d::Zero();
  bool init_ = false;
};

}  // namespace flyaware
