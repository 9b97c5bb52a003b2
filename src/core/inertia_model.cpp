#include "flyaware/core/inertia_model.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

namespace flyaware {
namespace {

constexpr double kPi = 3.14159265358979323846;

bool positiveFinite(double v) {
  return std::isfinite(v) && v > 0.0;
}

// Parallel-axis term m [(d.d) I - d d^T] of Eq. (8).
Eigen::Matrix3d parallelAxis(double mass_kg, const Eigen::Vector3d& d) {
  return mass_kg * (d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose());
}

}  // namespace

const char* shapeName(ShapeClass shape) {
  switch (shape) {
    case ShapeClass::kBox:
      return "box";
    case ShapeClass::kCylinder:
      return "cylinder";
    case ShapeClass::kSphere:
      return "sphere";
  }
  return "box";
}

Result<ShapeClass> parseShape(const std::string& name) {
  if (name == "box")
    return ShapeClass::kBox;
  if (name == "cylinder")
    return ShapeClass::kCylinder;
  if (name == "sphere")
    return ShapeClass::kSphere;
  return makeError(ErrorCode::kInvalidArgument,
                   "unknown shape '" + name + "' (expected box, cylinder or sphere)");
}

Result<ShapeFactors> analyticShapeFactors(ShapeClass shape, const Eigen::Vector3d& size_lwh_m) {
  if (!size_lwh_m.allFinite() || (size_lwh_m.array() <= 0.0).any()) {
    return makeError(ErrorCode::kInvalidArgument, "box size must be positive and finite");
  }
  const double l = size_lwh_m.x(), w = size_lwh_m.y(), h = size_lwh_m.z();
  // Box MoI of Eq. (3) without alpha, times 12/m: (w^2+h^2, l^2+h^2, l^2+w^2).
  const Eigen::Vector3d box(w * w + h * h, l * l + h * h, l * l + w * w);
  ShapeFactors f;
  switch (shape) {
    case ShapeClass::kBox:
      break;
    case ShapeClass::kCylinder: {
      // Axis along h: I_axis = m r^2 / 2, I_across = m (3 r^2 + h^2) / 12.
      const double r = 0.25 * (l + w);
      f.beta = kPi / 4.0;
      const double across = 3.0 * r * r + h * h;
      f.alpha = Eigen::Vector3d(across / box.x(), across / box.y(), 6.0 * r * r / box.z());
      break;
    }
    case ShapeClass::kSphere: {
      // I = 2/5 m r^2 about every axis.
      const double r = (l + w + h) / 6.0;
      f.beta = kPi / 6.0;
      const double twelve_i_over_m = 12.0 * 0.4 * r * r;
      f.alpha = Eigen::Vector3d(twelve_i_over_m / box.x(), twelve_i_over_m / box.y(),
                                twelve_i_over_m / box.z());
      break;
    }
  }
  return f;
}

Result<ObjectPrior> objectPrior(const Eigen::Vector3d& size_lwh_m, double density_kg_m3,
                                double beta, const Eigen::Vector3d& alpha) {
  if (!size_lwh_m.allFinite() || (size_lwh_m.array() <= 0.0).any()) {
    return makeError(ErrorCode::kInvalidArgument, "size must be three positive finite lengths");
  }
  if (!positiveFinite(density_kg_m3)) {
    return makeError(ErrorCode::kInvalidArgument, "density must be positive and finite");
  }
  if (!positiveFinite(beta)) {
    return makeError(ErrorCode::kInvalidArgument, "beta must be positive and finite");
  }
  if (!alpha.allFinite() || (alpha.array() <= 0.0).any()) {
    return makeError(ErrorCode::kInvalidArgument, "alpha must be three positive finite factors");
  }
  const double l = size_lwh_m.x(), w = size_lwh_m.y(), h = size_lwh_m.z();
  ObjectPrior prior;
  prior.box_volume_m3 = l * w * h;
  prior.volume_m3 = beta * prior.box_volume_m3;     // Eq. (3a): V^ = beta V~
  prior.mass_kg = density_kg_m3 * prior.volume_m3;  // Eq. (3a): m~ = rho~ V^
  // Eq. (3b): J~_o = (alpha / 12) m~ diag(w^2 + h^2, l^2 + h^2, l^2 + w^2).
  const Eigen::Vector3d box(w * w + h * h, l * l + h * h, l * l + w * w);
  prior.inertia_kg_m2 = (prior.mass_kg / 12.0 * alpha.cwiseProduct(box)).asDiagonal();
  return prior;
}

Result<Eigen::Matrix3d> scaleInertiaToMass(const Eigen::Matrix3d& inertia_prior_kg_m2,
                                           double mass_prior_kg, double mass_estimate_kg) {
  if (!inertia_prior_kg_m2.allFinite()) {
    return makeError(ErrorCode::kInvalidArgument, "prior inertia must be finite");
  }
  if (!positiveFinite(mass_prior_kg)) {
    return makeError(ErrorCode::kInvalidArgument, "prior mass must be positive and finite");
  }
  if (!std::isfinite(mass_estimate_kg) || mass_estimate_kg < 0.0) {
    return makeError(ErrorCode::kInvalidArgument, "estimated mass must be non-negative and finite");
  }
  return Eigen::Matrix3d(inertia_prior_kg_m2 * (mass_estimate_kg / mass_prior_kg));  // Eq. (5)
}

std::string Payload::validate() const {
  if (!positiveFinite(mass_kg))
    return "payload mass must be positive and finite";
  if (!isSymmetricPositiveDefinite(inertia_kg_m2)) {
    return "payload inertia must be symmetric positive definite";
  }
  if (!isRotation(R_eo))
    return "payload R_EO must be a rotation matrix";
  if (!p_eo_m.allFinite())
    return "payload p_EO must be finite";
  return {};
}

InertiaAwareGain inertiaAwareGain(const Eigen::Matrix3d& J_a, const Eigen::Matrix3d& J_t,
                                  const Eigen::Vector3d& bounds) {
  InertiaAwareGain g;
  g.K_k = J_a.ldlt().solve(J_t);  // Eq. (14): K_k = J_a^-1 J^_t
  g.diag_raw = g.K_k.diagonal();
  constexpr double kTol = 1e-9;
  for (int i = 0; i < 3; ++i) {
    const double k = g.diag_raw[i];
    g.diag[i] = std::clamp(k, 1.0, bounds[i]);
    if (k > bounds[i] * (1.0 + kTol) || k < 1.0 - kTol)
      g.clamped = true;
  }
  return g;
}

InertiaModel::InertiaModel(const PlatformParams& platform)
    : platform_(platform), kinematics_(platform.delta) {
  if (platform_.arm_mass.include) {
    const Eigen::Vector3d& th = platform_.arm_mass.reference_theta_rad;
    Result<Eigen::Vector3d> p = kinematics_.forward(th);
    if (p)
      arm_reference_ = armPointMasses(th, *p);
  }
}

std::array<InertiaModel::PointMass, 7> InertiaModel::armPointMasses(
    const Eigen::Vector3d& theta_rad, const Eigen::Vector3d& p_m_e) const {
  const ArmMassModel& a = platform_.arm_mass;
  const DeltaGeometry& g = platform_.delta;
  std::array<PointMass, 7> pts;
  pts[0] = {a.end_effector_kg + 1.5 * a.forearm_kg, p_m_e};  // half of each forearm at the platform
  for (int i = 0; i < 3; ++i) {
    const Eigen::Vector3d shoulder = g.base_radius_m * kinematics_.armDirection(i);
    const Eigen::Vector3d elbow = kinematics_.elbow(i, theta_rad[i]);
    pts[1 + i] = {a.upper_arm_kg, 0.5 * (shoulder + elbow)};
    pts[4 + i] = {0.5 * a.forearm_kg, elbow};
  }
  return pts;
}

Result<SystemMassProperties> InertiaModel::systemInertiaAt(
    const Eigen::Vector3d& theta_rad, const Eigen::Vector3d& p_m_e,
    const std::optional<Payload>& payload) const {
  if (!theta_rad.allFinite() || !p_m_e.allFinite()) {
    return makeError(ErrorCode::kInvalidArgument, "system inertia needs finite theta and p_E");
  }
  if (payload) {
    const std::string e = payload->validate();
    if (!e.empty())
      return makeError(ErrorCode::kInvalidArgument, e);
  }
  const double m_a = platform_.mass_kg;
  const double m_o = payload ? payload->mass_kg : 0.0;
  // ^M p_O = ^M p_E(theta) + ^E p_O (E is parallel to M).
  const Eigen::Vector3d p_mo = payload ? Eigen::Vector3d(p_m_e + payload->p_eo_m) : p_m_e;

  SystemMassProperties s;
  s.p_m_e_m = p_m_e;
  s.mass_kg = m_a + m_o;  // Eq. (6)
  Eigen::Vector3d first_moment = m_a * platform_.p_mb_m + m_o * p_mo;
  std::array<PointMass, 7> arm{};
  const bool with_arm = platform_.arm_mass.include;
  if (with_arm) {
    arm = armPointMasses(theta_rad, p_m_e);
    for (int k = 0; k < 7; ++k) {
      first_moment += arm[k].mass_kg * (arm[k].p_m_m - arm_reference_[k].p_m_m);
    }
  }
  s.com_m_m = first_moment / s.mass_kg;  // Eq. (7)

  // Eq. (8): parallel-axis shifts of J_a and J^_o to c_t; J^_o rotated into body axes.
  const Eigen::Vector3d d_a = s.com_m_m - platform_.p_mb_m;
  s.inertia_kg_m2 = platform_.inertia_kg_m2 + parallelAxis(m_a, d_a);
  if (payload) {
    const Eigen::Vector3d d_o = s.com_m_m - p_mo;
    s.inertia_kg_m2 +=
        payload->R_eo * payload->inertia_kg_m2 * payload->R_eo.transpose() + parallelAxis(m_o, d_o);
  }
  if (with_arm) {
    // The moving parts are inside m_a and J_a at the reference configuration: move them.
    for (int k = 0; k < 7; ++k) {
      s.inertia_kg_m2 +=
          parallelAxis(arm[k].mass_kg, s.com_m_m - arm[k].p_m_m) -
          parallelAxis(arm_reference_[k].mass_kg, s.com_m_m - arm_reference_[k].p_m_m);
    }
  }
  return s;
}

Result<InertiaModel::Update> InertiaModel::update(const Eigen::Vector3d& theta_rad,
                                                  const std::optional<Payload>& payload) const {
  Result<Eigen::Vector3d> p_m_e = kinematics_.forward(theta_rad);
  if (!p_m_e)
    return p_m_e.error();
  Result<SystemMassProperties> s = systemInertiaAt(theta_rad, *p_m_e, payload);
  if (!s)
    return s.error();
  Update u;
  u.system = *s;
  u.gain = inertiaAwareGain(platform_.inertia_kg_m2, u.system.inertia_kg_m2, platform_.kk_bounds);
  return u;
}

Result<Eigen::Vector3d> sweepGainBounds(const PlatformParams& platform, double mass_kg,
                                        double edge_m, double theta_lo_rad, double theta_hi_rad,
                                        int steps_per_joint) {
  if (!positiveFinite(mass_kg) || !positiveFinite(edge_m) || !std::isfinite(theta_lo_rad) ||
      !std::isfinite(theta_hi_rad) || theta_lo_rad > theta_hi_rad || steps_per_joint < 2) {
    return makeError(ErrorCode::kInvalidArgument, "bad gain-bound sweep arguments");
  }
  PlatformParams p = platform;
  // The sweep may go beyond the configured joint range on purpose.
  p.delta.theta_min_rad = std::min(p.delta.theta_min_rad, theta_lo_rad);
  p.delta.theta_max_rad = std::max(p.delta.theta_max_rad, theta_hi_rad);
  p.kk_bounds = Eigen::Vector3d::Constant(1e9);
  const InertiaModel model(p);
  Payload cube;
  cube.mass_kg = mass_kg;
  cube.inertia_kg_m2 = (mass_kg * edge_m * edge_m / 6.0) * Eigen::Matrix3d::Identity();
  cube.p_eo_m = Eigen::Vector3d(0.0, 0.0, -0.5 * edge_m);
  Eigen::Vector3d worst = Eigen::Vector3d::Zero();
  bool any = false;
  const double step = (theta_hi_rad - theta_lo_rad) / (steps_per_joint - 1);
  for (int i = 0; i < steps_per_joint; ++i) {
    for (int j = 0; j < steps_per_joint; ++j) {
      for (int k = 0; k < steps_per_joint; ++k) {
        const Eigen::Vector3d th(theta_lo_rad + i * step, theta_lo_rad + j * step,
                                 theta_lo_rad + k * step);
        Result<InertiaModel::Update> u = model.update(th, cube);
        if (!u)
          continue;
        worst = worst.cwiseMax(u->gain.diag_raw);
        any = true;
      }
    }
  }
  if (!any)
    return makeError(ErrorCode::kUnreachable, "no reachable configuration in the sweep");
  return worst;
}

}  // namespace flyaware
