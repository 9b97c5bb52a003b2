// Inertia of the object and of the loaded system (core types avoid the names of the
// package's ROS messages, which share the flyaware:: namespace): the pre-sensing prior (Eq. 3), MoI
// scaling after mass adaptation (Eq. 5), system mass, CoM and MoI (Eq. 6-8), and the
// inertia-aware gain K_k (Eq. 14).
#pragma once

#include <Eigen/Core>
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "flyaware/core/delta_kinematics.h"
#include "flyaware/core/platform_params.h"
#include "flyaware/core/result.h"

namespace flyaware {

/// Shape class of an object relative to its fitted bounding box.
enum class ShapeClass { kBox, kCylinder, kSphere };

/// "box", "cylinder" or "sphere".
const char* shapeName(ShapeClass shape);
/// Parses "box", "cylinder" or "sphere".
Result<ShapeClass> parseShape(const std::string& name);

/// Volume factor beta and MoI factors alpha relative to the box of the same l, w, h.
struct ShapeFactors {
  double beta = 1.0;                                ///< V^ = beta l w h [-]
  Eigen::Vector3d alpha = Eigen::Vector3d::Ones();  ///< diag of alpha in Eq. (3) [-]
};

/// Analytic beta and alpha for a box, a cylinder (axis along h, diameter (l + w) / 2) or a
/// sphere (diameter the mean of l, w, h), for a fitted box of size (l, w, h) [m].
Result<ShapeFactors> analyticShapeFactors(ShapeClass shape, const Eigen::Vector3d& size_lwh_m);

/// The object's prior from pre-sensing.
struct ObjectPrior {
  double box_volume_m3 = 0.0;                               ///< V~ = l w h [m^3]
  double volume_m3 = 0.0;                                   ///< V^ = beta V~ [m^3]
  double mass_kg = 0.0;                                     ///< m~ = rho~ V^ [kg]
  Eigen::Matrix3d inertia_kg_m2 = Eigen::Matrix3d::Zero();  ///< J~_o about O_O, box axes
};

/// Eq. (3): volume, mass and MoI of the object from its box size (l, w, h) [m], density
/// rho~ [kg/m^3], beta and alpha. Fails on non-finite or non-positive input.
Result<ObjectPrior> objectPrior(const Eigen::Vector3d& size_lwh_m, double density_kg_m3,
                                double beta, const Eigen::Vector3d& alpha);

/// Eq. (5): J^_o = J~_o (m^_o / m~_o). Fails unless both masses are positive and finite.
Result<Eigen::Matrix3d> scaleInertiaToMass(const Eigen::Matrix3d& inertia_prior_kg_m2,
                                           double mass_prior_kg, double mass_estimate_kg);

/// A grasped object as the system model sees it.
struct Payload {
  double mass_kg = 0.0;                                     ///< m^_o [kg]
  Eigen::Matrix3d inertia_kg_m2 = Eigen::Matrix3d::Zero();  ///< about O_O, object axes
  Eigen::Matrix3d R_eo = Eigen::Matrix3d::Identity();       ///< object axes in end-effector axes
  Eigen::Vector3d p_eo_m = Eigen::Vector3d::Zero();         ///< ^E p_O: O_E to O_O [m]

  /// Empty when valid, else what is wrong.
  std::string validate() const;
};

/// Mass, CoM and MoI of the loaded system.
struct SystemMassProperties {
  double mass_kg = 0.0;                               ///< m^_t, Eq. (6) [kg]
  Eigen::Vector3d com_m_m = Eigen::Vector3d::Zero();  ///< c_t in the manipulator frame, Eq. (7)
  Eigen::Matrix3d inertia_kg_m2 = Eigen::Matrix3d::Zero();  ///< J^_t about c_t, body axes, Eq. (8)
  Eigen::Vector3d p_m_e_m = Eigen::Vector3d::Zero();        ///< ^M p_E used [m]
};

/// The inertia-aware gain of Eq. (14).
struct InertiaAwareGain {
  Eigen::Matrix3d K_k = Eigen::Matrix3d::Identity();   ///< J_a^-1 J^_t, unclamped
  Eigen::Vector3d diag_raw = Eigen::Vector3d::Ones();  ///< diag(K_k) before clamping
  Eigen::Vector3d diag = Eigen::Vector3d::Ones();      ///< clamped to [1, kk_bounds]
  bool clamped = false;                                ///< any element was clamped
};

/// Eq. (14): K_k = J_a^-1 J^_t, with its diagonal clamped to [1, bounds].
InertiaAwareGain inertiaAwareGain(const Eigen::Matrix3d& J_a, const Eigen::Matrix3d& J_t,
                                  const Eigen::Vector3d& bounds);

/// System mass, CoM and MoI of the AM with an optional payload (Eq. 6-8), and K_k (Eq. 14).
/// Holds the platform and the arm kinematics; update() is allocation-free.
class InertiaModel {
 public:
  /// The result of one update.
  struct Update {
    SystemMassProperties system;
    InertiaAwareGain gain;
  };

  /// Expects platform.validate() to be empty.
  explicit InertiaModel(const PlatformParams& platform);

  const PlatformParams& platform() const { return platform_; }
  const DeltaKinematics& kinematics() const { return kinematics_; }

  /// Eq. (6-8) and (14) at joint angles theta; no payload means the unloaded AM.
  Result<Update> update(const Eigen::Vector3d& theta_rad,
                        const std::optional<Payload>& payload) const;

  /// Eq. (6-8) when ^M p_E is already known.
  Result<SystemMassProperties> systemInertiaAt(const Eigen::Vector3d& theta_rad,
                                               const Eigen::Vector3d& p_m_e,
                                               const std::optional<Payload>& payload) const;

 private:
  struct PointMass {
    double mass_kg;
    Eigen::Vector3d p_m_m;
  };
  // The arm's lumped moving masses at a configuration (used only with arm_mass.include).
  std::array<PointMass, 7> armPointMasses(const Eigen::Vector3d& theta_rad,
                                          const Eigen::Vector3d& p_m_e) const;

  PlatformParams platform_;
  DeltaKinematics kinematics_;
  std::array<PointMass, 7> arm_reference_{};
};

/// Largest diag(K_k) over a grid of joint angles in [theta_lo, theta_hi]^3 with a cube of
/// `mass_kg` and edge `edge_m` hanging below the end effector (its centre edge/2 below O_E):
/// how the paper's bounds (3.52, 3.79, 1.61) are derived. Unreachable grid points are skipped.
Result<Eigen::Vector3d> sweepGainBounds(const PlatformParams& platform, double mass_kg,
                                        double edge_m, double theta_lo_rad, double theta_hi_rad,
                                        int steps_per_joint);

}  // namespace flyaware
