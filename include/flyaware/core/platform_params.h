// Parameters of the unloaded aerial manipulator (paper Table I): the struct with defaults,
// independent of how it is loaded (YAML loader in flyaware/config/platform_yaml.h).
#pragma once

#include <Eigen/Core>
#include <string>

#include "flyaware/core/delta_kinematics.h"

namespace flyaware {

/// Lumped masses of the delta arm's moving parts, for the optional arm-mass term of the
/// system inertia. The paper neglects them (< 3 % of the mass), so `include` is off by default.
/// They are part of m_a, J_a and ^M p_B as measured at `reference_theta_rad`; when included,
/// the model moves them from there to the current configuration.
struct ArmMassModel {
  bool include = false;
  double end_effector_kg = 0.020;  ///< moving platform with suction cups, at O_E [kg]
  double upper_arm_kg = 0.010;     ///< each upper arm, at its midpoint [kg]
  double forearm_kg = 0.008;  ///< each parallelogram, half at the elbow, half at the platform [kg]
  Eigen::Vector3d reference_theta_rad = Eigen::Vector3d::Constant(0.5);  ///< where J_a was measured

  /// Empty when valid, else a message naming the offending field.
  std::string validate(const DeltaGeometry& delta) const;
};

/// The unloaded aerial manipulator: mass, inertia, CoM offset, gain bounds and arm geometry.
struct PlatformParams {
  double mass_kg = 1.379;  ///< m_a: unloaded AM (quadrotor + arm) [kg]
  /// J_a: about O_B in body axes [kg m^2].
  Eigen::Matrix3d inertia_kg_m2 = Eigen::Vector3d(0.0092, 0.0105, 0.0147).asDiagonal();
  Eigen::Vector3d p_mb_m = Eigen::Vector3d(0.0, 0.0, 0.06);  ///< ^M p_B: O_M to O_B [m]
  /// Upper clamp of diag(K_k) verified by the robustness analysis (paper's values) [-].
  Eigen::Vector3d kk_bounds = Eigen::Vector3d(3.52, 3.79, 1.61);
  /// c_T: each rotor's thrust T = c_T w^2 [N/(rad/s)^2]. The mixer and the DOB use it; the
  /// in-situ calibration refines the DOB's in flight.
  double thrust_coefficient = 1.81712e-6;
  DeltaGeometry delta;
  /// The suction face below O_E: where the object's top is when it is held [m].
  double suction_depth_m = 0.012;
  ArmMassModel arm_mass;

  /// Empty when valid, else a message naming the offending key (as in platform.yaml).
  std::string validate() const;
};

/// True when M is finite, symmetric (relative tolerance 1e-9) and positive definite.
bool isSymmetricPositiveDefinite(const Eigen::Matrix3d& M);

/// True when R is finite, orthonormal and right-handed (tolerance 1e-6).
bool isRotation(const Eigen::Matrix3d& R);

}  // namespace flyaware
