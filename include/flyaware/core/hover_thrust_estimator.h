// A hover-thrust estimator in the manner of PX4's mc_hover_thrust_estimator (a one-state
// Kalman filter on the vertical specific force), for the baselines that fly without the
// paper's mass adaptation (Table IV "Baseline": PX4 as shipped meets an unknown load with its
// hover-thrust estimate, not with m^_t). Here in mass terms: the state is the mass m the
// position loop should use, the measurement the vertical acceleration,
//   a_z = T (b3 . e3) / m - g,
// with T the collective thrust commanded. Both the acceleration (a finite difference of the
// velocity) and the thrust are low-passed by the same filter so that their phases match.
#pragma once

#include <Eigen/Core>
#include <string>

namespace flyaware {

struct HoverThrustParams {
  double process_noise_kg = 0.007;  ///< random-walk std of the mass [kg / sqrt(s)]
  double accel_noise_m_s2 = 0.5;    ///< std of the filtered vertical acceleration [m/s^2]
  double accel_cutoff_hz = 5.0;     ///< low-pass of a_z and of the thrust
  double gate_sigma = 3.0;          ///< innovations beyond this many std are not fused...
  double gate_reset_s = 0.3;        ///< ...unless they persist this long: a load changed, P reopens
  double max_vertical_speed_m_s = 2.0;  ///< fuse only while |v_z| is below this (PX4 HTE_VZ_THR)
  double min_mass_kg = 0.3, max_mass_kg = 10.0;
  double initial_std_kg = 0.2;
  double g = 9.81;

  std::string validate() const;
};

class HoverThrustEstimator {
 public:
  HoverThrustEstimator(const HoverThrustParams& params, double initial_mass_kg);

  /// One sample: the world velocity now and dt since the last, the thrust commanded at the last
  /// sample and the body z axis's vertical component (b3 . e3) then. Non-finite input is
  /// ignored (the estimate holds). Returns the mass estimate.
  double update(const Eigen::Vector3d& velocity_world, double dt_s, double thrust_n, double b3_z);
  double mass() const { return mass_; }
  double stddev() const;
  int rejected() const { return rejected_; }

 private:
  HoverThrustParams params_;
  double mass_, P_;
  double acc_lp_ = 0.0, thrust_lp_ = 0.0;
  double last_vz_ = 0.0;
  bool have_v_ = false, have_lp_ = false;
  int rejected_ = 0;
  double rejected_for_s_ = 0.0;
};

}  // namespace flyaware
