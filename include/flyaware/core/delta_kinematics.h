// Kinematics of the 3-RSS delta arm (paper Sec. II-C, Eq. 2a/2b) and its control law (Eq. 9).
//
// Conventions (frame `manipulator`, origin O_M at the centre of the three servo axes):
// joint i sits at azimuth phi_i = 0, 120, 240 deg about z_M; theta_i = 0 when the upper arm
// is horizontal and points outward, positive theta_i turns it downward (towards -z_M).
#pragma once

#include <Eigen/Core>
#include <array>
#include <string>

#include "flyaware/core/result.h"

namespace flyaware {

/// Geometry and joint range of the delta arm.
struct DeltaGeometry {
  double base_radius_m = 0.067;      ///< R: O_M to a servo axis [m]
  double platform_radius_m = 0.024;  ///< r: O_E to a platform joint [m]
  double upper_arm_m = 0.100;        ///< L: servo axis to elbow [m]
  double forearm_m = 0.160;          ///< l: elbow to platform joint (parallelogram) [m]
  double theta_min_rad = -0.5;       ///< lower joint limit [rad]
  double theta_max_rad = 1.5;        ///< upper joint limit [rad]

  /// Empty when valid, else a message naming the offending field.
  std::string validate() const;
};

/// Closed-form forward/inverse kinematics, Jacobian and arm control law of the delta arm.
/// Stateless apart from the geometry and cached arm directions; every query is O(1).
class DeltaKinematics {
 public:
  explicit DeltaKinematics(const DeltaGeometry& geometry);

  const DeltaGeometry& geometry() const { return geometry_; }

  /// Eq. (2a): ^M p_E = h_E(theta) by intersecting three spheres (Codourey) [m].
  /// Fails on non-finite input, a joint beyond its limit, or spheres that do not meet.
  Result<Eigen::Vector3d> forward(const Eigen::Vector3d& theta_rad) const;

  /// theta = h_E^-1(^M p_E), per arm in closed form, elbow-out branch [rad].
  /// Fails when the target is outside the workspace or needs a joint beyond its limit.
  Result<Eigen::Vector3d> inverse(const Eigen::Vector3d& p_m_e) const;

  /// Eq. (2b): the Jacobian in ^M v_E = Jac(theta) theta_dot.
  Result<Eigen::Matrix3d> jacobian(const Eigen::Vector3d& theta_rad) const;

  /// Eq. (2b) when ^M p_E = FK(theta) is already known (saves one FK).
  Result<Eigen::Matrix3d> jacobianAt(const Eigen::Vector3d& theta_rad,
                                     const Eigen::Vector3d& p_m_e) const;

  /// Jac^-1: theta_dot = Jac^-1 ^M v_E; fails near a singularity.
  Result<Eigen::Matrix3d> inverseJacobianAt(const Eigen::Vector3d& theta_rad,
                                            const Eigen::Vector3d& p_m_e) const;

  /// True when every joint is within [theta_min, theta_max] (and finite).
  bool withinJointLimits(const Eigen::Vector3d& theta_rad) const;

  /// Elbow i in the manipulator frame [m]: R_z(phi_i) [R + L cos th, 0, -L sin th].
  Eigen::Vector3d elbow(int arm, double theta_rad) const;

  /// Unit vector along arm i's azimuth in the x-y plane of the manipulator frame.
  const Eigen::Vector3d& armDirection(int arm) const { return u_[arm]; }

 private:
  // Differentiated loop-closure constraints: A v_E = diag(b) theta_dot (rows of A: forearms).
  void constraints(const Eigen::Vector3d& theta_rad, const Eigen::Vector3d& p_m_e,
                   Eigen::Matrix3d& A, Eigen::Vector3d& b) const;
  // The same for finite theta and p_E; false (A and b untouched) otherwise.
  bool finiteConstraints(const Eigen::Vector3d& theta_rad, const Eigen::Vector3d& p_m_e,
                         Eigen::Matrix3d* A, Eigen::Vector3d* b) const;

  DeltaGeometry geometry_;
  std::array<Eigen::Vector3d, 3> u_;  // radial unit vectors at phi_i
  std::array<Eigen::Vector3d, 3> t_;  // tangential unit vectors (z_M x u_i)
};

/// Output of one step of the arm control law.
struct ArmCommand {
  Eigen::Vector3d theta_des_rad = Eigen::Vector3d::Zero();        ///< IK of the target [rad]
  Eigen::Vector3d theta_dot_des_rad_s = Eigen::Vector3d::Zero();  ///< servo velocity [rad/s]
};

/// Eq. (9): theta_des = IK(p_des); theta_dot_des = Jac^-1(theta_des) v_des + K_theta (theta_des -
/// theta). Fails (never clamps) when p_des is unreachable or the Jacobian is singular there.
Result<ArmCommand> armControlLaw(const DeltaKinematics& kinematics, const Eigen::Vector3d& p_des_m,
                                 const Eigen::Vector3d& v_des_m_s, const Eigen::Vector3d& theta_rad,
                                 const Eigen::Matrix3d& K_theta);

}  // namespace flyaware
