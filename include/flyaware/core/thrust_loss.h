// A rotor short of thrust (a damaged propeller, a weak motor), ROS-free: the rate loop makes up
// for it by turning that rotor faster, so the rotor torque the mixer computes from the measured
// speeds (Mixer::wrench) moves along that rotor's lever (y_i, -x_i) by its missing thrust. The
// monitor averages that torque across the body over quiet hover only (level, slow,
// unaccelerated: no inertial torque), against its own baseline from the unloaded hover before
// (which holds the vehicle's own imbalance, the arm's CoM), frozen once it has seen enough. A
// shift larger than a held object's CoM could give (its weight times max_offset_m, plus
// margin_nm), kept for hold_s of quiet samples, is a thrust loss on the rotor whose lever it
// follows; its share comes from that rotor's modelled thrust. Cleared when the shift falls back
// under half the bound. A grasp or a release restarts the average, which is judged once it has
// run for three time constants.
#pragma once

#include <Eigen/Core>
#include <array>
#include <string>

namespace flyaware {

struct ThrustLossParams {
  bool enabled = true;
  double arm_xy_m = 0.0849;      ///< |x| = |y| of each rotor (the mixer's) [m]
  double baseline_time_s = 2.0;  ///< quiet unloaded hover averaged, then frozen [s]
  double averaging_s = 0.2;      ///< time constant of the torque's average [s]
  double margin_nm = 0.06;       ///< shift beyond what a held object explains [N m]
  double max_offset_m = 0.05;    ///< a held object's CoM up to this off the centre line [m]
  double hold_s = 0.3;           ///< quiet samples the shift must persist [s]
  double max_tilt_rad = 0.15;    ///< samples tilted more are not "level hover" [rad]
  double max_rate_rad_s = 0.2;   ///< ... nor those turning faster [rad/s]
  double max_accel_m_s2 = 0.6;   ///< ... nor those accelerating more [m/s^2]
  double g = 9.81;
  /// Empty when valid, else a message naming the offending key.
  std::string validate() const;
};

/// What the monitor says after a sample.
struct ThrustLoss {
  bool detected = false;
  int rotor = 0;              ///< 1-4 (the mixer's order) when detected
  double thrust_share = 1.0;  ///< that rotor's thrust over what the model gives it [-]
  Eigen::Vector2d shift_nm = Eigen::Vector2d::Zero();  ///< the averaged torque shift [N m]
  double bound_nm = 0.0;                               ///< what a held object could explain [N m]
  /// "" or e.g. "rotor 1 short of thrust: about 70 % of its modelled thrust".
  std::string describe() const;
};

class ThrustLossMonitor {
 public:
  explicit ThrustLossMonitor(const ThrustLossParams& p = {}) : p_(p) {}
  /// One sample: the rotor torque from the measured speeds (body) [N m], each rotor's modelled
  /// thrust [N], the attitude, body rates, world acceleration, the mass held (0: none) [kg],
  /// whether the sample is unloaded hover (the baseline may learn from it), and dt [s].
  /// Non-finite or non-quiet samples leave it as it is.
  const ThrustLoss& update(const Eigen::Vector3d& torque_b, const std::array<double, 4>& thrust_n,
                           const Eigen::Matrix3d& R_wb, const Eigen::Vector3d& omega_b,
                           const Eigen::Vector3d& accel_w, double held_mass_kg, bool unloaded,
                           double dt_s);
  const ThrustLoss& state() const { return out_; }

 private:
  ThrustLossParams p_;
  Eigen::Vector2d base_ = Eigen::Vector2d::Zero(), avg_ = Eigen::Vector2d::Zero();
  double base_s_ = 0.0, avg_s_ = 0.0, over_s_ = 0.0;
  bool last_unloaded_ = true;  ///< the load of the last quiet sample averaged
  ThrustLoss out_;
};

}  // namespace flyaware
