// Quad-X mixer: rotor speeds from collective thrust [N] and body torque [N m], T_i = c_T w_i^2,
// yaw torque c_Q w_i^2. Saturation is resolved as PX4's sequential desaturation does: roll and
// pitch are kept before yaw and collective thrust.
#pragma once

#include <Eigen/Core>
#include <array>
#include <string>

namespace flyaware {

struct MixerParams {
  double arm_xy_m = 0.0849;                ///< |x| = |y| of each rotor in base_link [m]
  double thrust_coefficient = 1.81712e-6;  ///< c_T [N/(rad/s)^2]
  double torque_coefficient = 2.9074e-8;   ///< c_Q [N m/(rad/s)^2]
  double min_speed_rad_s = 100.0;
  double max_speed_rad_s = 2500.0;

  std::string validate() const;
};

/// Mixer output: rotor speeds (PX4 quad X order) and which torque axes saturated.
struct MixerOutput {
  std::array<double, 4> speed_rad_s{};
  Eigen::Vector3d saturated_positive = Eigen::Vector3d::Zero();  ///< 1 where the demand was cut
  Eigen::Vector3d saturated_negative = Eigen::Vector3d::Zero();
  bool thrust_saturated = false;
  Eigen::Vector4d achieved = Eigen::Vector4d::Zero();  ///< thrust [N] and torque [N m] delivered
};

/// Rotors 1 (+a,-a) CCW, 2 (-a,+a) CCW, 3 (+a,+a) CW, 4 (-a,-a) CW in FLU axes.
class Mixer {
 public:
  explicit Mixer(const MixerParams& params = {});

  /// Holds the last output on non-finite input.
  MixerOutput mix(double thrust_n, const Eigen::Vector3d& torque_nm);

  /// Thrust [N] and torque [N m] produced by the given rotor speeds.
  Eigen::Vector4d wrench(const std::array<double, 4>& speed_rad_s) const;
  /// Largest |torque| per axis with the others zero, at half of the thrust range [N m].
  Eigen::Vector3d torqueAuthority() const;

 private:
  MixerParams params_;
  Eigen::Matrix4d A_;      // rotor thrusts -> [T, tau]
  Eigen::Matrix4d A_inv_;  // [T, tau] -> rotor thrusts
  double t_min_, t_max_;
  MixerOutput last_;
};

}  // namespace flyaware
