#include "flyaware/core/platform_params.h"

#include <Eigen/Eigenvalues>
#include <cmath>

namespace flyaware {

bool isSymmetricPositiveDefinite(const Eigen::Matrix3d& M) {
  if (!M.allFinite())
    return false;
  const double scale = M.cwiseAbs().maxCoeff();
  if (scale <= 0.0)
    return false;
  if ((M - M.transpose()).cwiseAbs().maxCoeff() > 1e-9 * scale)
    return false;
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(M, Eigen::EigenvaluesOnly);
  return eig.info() == Eigen::Success && eig.eigenvalues().minCoeff() > 0.0;
}

bool isRotation(const Eigen::Matrix3d& R) {
  return R.allFinite() &&
         (R * R.transpose() - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() < 1e-6 &&
         std::abs(R.determinant() - 1.0) < 1e-6;
}

std::string ArmMassModel::validate(const DeltaGeometry& delta) const {
  const auto bad = [](double m) { return !std::isfinite(m) || m < 0.0; };
  if (bad(end_effector_kg))
    return "arm_mass.end_effector_kg must be a non-negative number";
  if (bad(upper_arm_kg))
    return "arm_mass.upper_arm_kg must be a non-negative number";
  if (bad(forearm_kg))
    return "arm_mass.forearm_kg must be a non-negative number";
  if (!reference_theta_rad.allFinite() ||
      (reference_theta_rad.array() < delta.theta_min_rad).any() ||
      (reference_theta_rad.array() > delta.theta_max_rad).any()) {
    return "arm_mass.reference_theta_rad must lie within the joint limits";
  }
  return {};
}

std::string PlatformParams::validate() const {
  if (!std::isfinite(mass_kg) || mass_kg <= 0.0)
    return "mass_kg must be a positive number";
  if (!isSymmetricPositiveDefinite(inertia_kg_m2)) {
    return "inertia_kg_m2 must be symmetric positive definite";
  }
  if (!p_mb_m.allFinite())
    return "p_MB_m must be finite";
  if (!kk_bounds.allFinite() || (kk_bounds.array() < 1.0).any()) {
    return "kk_bounds must be finite and at least 1 (K_k = I when unloaded)";
  }
  if (!std::isfinite(thrust_coefficient) || thrust_coefficient <= 0.0)
    return "thrust_coefficient must be a positive number";
  if (!std::isfinite(suction_depth_m) || suction_depth_m < 0.0 || suction_depth_m > 0.2)
    return "delta.suction_depth_m must be a number in [0, 0.2] m";
  std::string e = delta.validate();
  if (!e.empty())
    return e;
  return arm_mass.validate(delta);
}

}  // namespace flyaware
