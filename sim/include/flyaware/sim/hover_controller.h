// A minimal geometric position + attitude controller with a quad-X mixer, for the simulator's
// own test harness and `scripts/experiment sim-check` only. Flight control proper lives in the
// core (flight-control issue); this exists so the simulator can be judged in closed loop.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>

#include "flyaware/sim/sim_config.h"

namespace flyaware::sim {

/// Gains of the harness controller (position PD on acceleration, SO(3) PD on attitude).
struct HoverGains {
  Eigen::Vector3d kp_pos = Eigen::Vector3d(4.0, 4.0, 3.0);  ///< [1/s^2] (paper's K_pos)
  Eigen::Vector3d kd_pos = Eigen::Vector3d(3.5, 3.4, 3.0);  ///< [1/s] (paper's K_vel)
  double k_att = 60.0;                                      ///< [1/s^2]
  double k_rate = 12.0;                                     ///< [1/s]
};

/// Quad-X rotor geometry as in the MJCF: rotor i at (x_i, y_i), yaw torque sign s_i.
struct QuadGeometry {
  double arm_xy_m = 0.0849;    ///< |x| = |y| of every rotor [m]
  double yaw_ratio_m = 0.016;  ///< c_Q / c_T [m]
};

class HoverController {
 public:
  HoverController(double mass_kg, const Eigen::Matrix3d& inertia_kg_m2, const MotorParams& motor,
                  const QuadGeometry& geometry = {}, const HoverGains& gains = {});

  /// Rotor speeds [rad/s] that hold p_des with yaw_des, from the state (world position and
  /// velocity, attitude world <- base, body rates).
  std::array<double, 4> update(const Eigen::Vector3d& p, const Eigen::Vector3d& v,
                               const Eigen::Quaterniond& q, const Eigen::Vector3d& w_body,
                               const Eigen::Vector3d& p_des, double yaw_des) const;

  /// Rotor speed that carries mass_kg in hover [rad/s].
  double hoverSpeed() const;

 private:
  double mass_;
  Eigen::Matrix3d inertia_;
  MotorParams motor_;
  HoverGains gains_;
  Eigen::Matrix4d allocation_inv_;  // [T, tau] -> rotor thrusts
};

}  // namespace flyaware::sim
