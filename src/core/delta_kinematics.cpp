#include "flyaware/core/delta_kinematics.h"

#include <Eigen/Dense>
#include <cmath>
#include <sstream>

namespace flyaware {
namespace {

constexpr double kPi = 3.14159265358979323846;

bool positiveFinite(double v) {
  return std::isfinite(v) && v > 0.0;
}

std::string vecStr(const Eigen::Vector3d& v) {
  std::ostringstream os;
  os << "[" << v.x() << ", " << v.y() << ", " << v.z() << "]";
  return os.str();
}

}  // namespace

std::string DeltaGeometry::validate() const {
  if (!positiveFinite(base_radius_m))
    return "delta.base_radius_m must be a positive number";
  if (!positiveFinite(platform_radius_m)) {
    return "delta.platform_radius_m must be a positive number";
  }
  if (!positiveFinite(upper_arm_m))
    return "delta.upper_arm_m must be a positive number";
  if (!positiveFinite(forearm_m))
    return "delta.forearm_m must be a positive number";
  if (!std::isfinite(theta_min_rad))
    return "delta.theta_min_rad must be finite";
  if (!std::isfinite(theta_max_rad))
    return "delta.theta_max_rad must be finite";
  if (theta_min_rad >= theta_max_rad) {
    return "delta.theta_min_rad must be smaller than delta.theta_max_rad";
  }
  if (theta_min_rad < -kPi || theta_max_rad > kPi) {
    return "delta.theta_min_rad/theta_max_rad must lie in [-pi, pi]";
  }
  return {};
}

DeltaKinematics::DeltaKinematics(const DeltaGeometry& geometry) : geometry_(geometry) {
  for (int i = 0; i < 3; ++i) {
    const double phi = 2.0 * kPi * i / 3.0;
    u_[i] = Eigen::Vector3d(std::cos(phi), std::sin(phi), 0.0);
    t_[i] = Eigen::Vector3d(-std::sin(phi), std::cos(phi), 0.0);
  }
}

bool DeltaKinematics::withinJointLimits(const Eigen::Vector3d& theta_rad) const {
  return theta_rad.allFinite() && (theta_rad.array() >= geometry_.theta_min_rad).all() &&
         (theta_rad.array() <= geometry_.theta_max_rad).all();
}

Eigen::Vector3d DeltaKinematics::elbow(int arm, double theta_rad) const {
  const DeltaGeometry& g = geometry_;
  return (g.base_radius_m + g.upper_arm_m * std::cos(theta_rad)) * u_[arm] -
         g.upper_arm_m * std::sin(theta_rad) * Eigen::Vector3d::UnitZ();
}

Result<Eigen::Vector3d> DeltaKinematics::forward(const Eigen::Vector3d& theta_rad) const {
  if (!theta_rad.allFinite()) {
    return makeError(ErrorCode::kInvalidArgument,
                     "joint angles must be finite, got " + vecStr(theta_rad));
  }
  if (!withinJointLimits(theta_rad)) {
    return makeError(ErrorCode::kJointLimit, "joint angles " + vecStr(theta_rad) +
                                                 " rad outside [" +
                                                 std::to_string(geometry_.theta_min_rad) + ", " +
                                                 std::to_string(geometry_.theta_max_rad) + "]");
  }
  // Codourey: the platform joints sit r outward of O_E, so O_E lies on three spheres of radius
  // l centred at the elbows shifted inward by r. Trilateration in the frame (ex, ey, ez).
  const double l = geometry_.forearm_m;
  std::array<Eigen::Vector3d, 3> c;
  for (int i = 0; i < 3; ++i) {
    c[i] = elbow(i, theta_rad[i]) - geometry_.platform_radius_m * u_[i];
  }
  const Eigen::Vector3d c21 = c[1] - c[0];
  const Eigen::Vector3d c31 = c[2] - c[0];
  const double d = c21.norm();
  const Eigen::Vector3d ex = c21 / d;
  const double i = ex.dot(c31);
  const Eigen::Vector3d ey_raw = c31 - i * ex;
  const double j = ey_raw.norm();
  if (d < 1e-12 || j < 1e-12) {
    return makeError(ErrorCode::kSingular,
                     "sphere centres are collinear at theta " + vecStr(theta_rad));
  }
  const Eigen::Vector3d ey = ey_raw / j;
  const Eigen::Vector3d ez = ex.cross(ey);
  // Equal radii: x = d/2, y = (i^2 + j^2 - 2 i x) / (2 j).
  const double x = 0.5 * d;
  const double y = (i * i + j * j - 2.0 * i * x) / (2.0 * j);
  const double z2 = l * l - x * x - y * y;
  if (z2 < 0.0) {
    return makeError(ErrorCode::kUnreachable,
                     "forearms cannot close at theta " + vecStr(theta_rad) + " rad");
  }
  const double z = std::sqrt(z2);
  const Eigen::Vector3d base = c[0] + x * ex + y * ey;
  const Eigen::Vector3d p1 = base + z * ez;
  const Eigen::Vector3d p2 = base - z * ez;
  return Eigen::Vector3d(p1.z() < p2.z() ? p1 : p2);  // the branch below the elbows
}

Result<Eigen::Vector3d> DeltaKinematics::inverse(const Eigen::Vector3d& p_m_e) const {
  if (!p_m_e.allFinite()) {
    return makeError(ErrorCode::kInvalidArgument,
                     "end-effector position must be finite, got " + vecStr(p_m_e));
  }
  const DeltaGeometry& g = geometry_;
  const double L = g.upper_arm_m;
  const double l = g.forearm_m;
  Eigen::Vector3d theta;
  for (int k = 0; k < 3; ++k) {
    // Arm k's plane: radial coordinate a, out-of-plane offset s, height z of its platform joint.
    const Eigen::Vector3d q = p_m_e + g.platform_radius_m * u_[k];
    const double a = q.dot(u_[k]) - g.base_radius_m;
    const double s = q.dot(t_[k]);
    const double z = q.z();
    // The forearm's projection on the arm plane has length l' = sqrt(l^2 - s^2).
    const double lp2 = l * l - s * s;
    const double d2 = a * a + z * z;
    const double d = std::sqrt(d2);
    if (lp2 <= 0.0 || d < 1e-12) {
      return makeError(ErrorCode::kUnreachable,
                       "end-effector target " + vecStr(p_m_e) + " m is outside the workspace");
    }
    // Closed form (equivalent to the tangent half-angle solution of
    // A cos th + B sin th + C = 0): law of cosines in the shoulder-elbow-joint triangle.
    const double cos_gamma = (L * L + d2 - lp2) / (2.0 * L * d);
    if (cos_gamma > 1.0 || cos_gamma < -1.0) {
      return makeError(ErrorCode::kUnreachable,
                       "end-effector target " + vecStr(p_m_e) + " m is outside the workspace");
    }
    const double psi = std::atan2(-z, a);    // direction to the platform joint, downward positive
    double th = psi - std::acos(cos_gamma);  // elbow-out branch
    if (th <= -kPi)
      th += 2.0 * kPi;
    if (th > kPi)
      th -= 2.0 * kPi;
    theta[k] = th;
  }
  if (!withinJointLimits(theta)) {
    return makeError(ErrorCode::kJointLimit,
                     "end-effector target " + vecStr(p_m_e) + " m needs joint angles " +
                         vecStr(theta) + " rad outside [" + std::to_string(g.theta_min_rad) + ", " +
                         std::to_string(g.theta_max_rad) + "]");
  }
  return theta;
}

void DeltaKinematics::constraints(const Eigen::Vector3d& theta_rad, const Eigen::Vector3d& p_m_e,
                                  Eigen::Matrix3d& A, Eigen::Vector3d& b) const {
  // |p + r u_i - elbow_i(theta_i)|^2 = l^2; differentiate: f_i . v = (f_i . elbow_i') theta_dot_i.
  const double L = geometry_.upper_arm_m;
  for (int i = 0; i < 3; ++i) {
    const Eigen::Vector3d f = p_m_e + geometry_.platform_radius_m * u_[i] - elbow(i, theta_rad[i]);
    const Eigen::Vector3d elbow_rate =
        -L * std::sin(theta_rad[i]) * u_[i] - L * std::cos(theta_rad[i]) * Eigen::Vector3d::UnitZ();
    A.row(i) = f.transpose();
    b[i] = f.dot(elbow_rate);
  }
}

Result<Eigen::Matrix3d> DeltaKinematics::jacobian(const Eigen::Vector3d& theta_rad) const {
  Result<Eigen::Vector3d> p = forward(theta_rad);
  if (!p)
    return p.error();
  return jacobianAt(theta_rad, *p);
}

bool DeltaKinematics::finiteConstraints(const Eigen::Vector3d& theta_rad,
                                        const Eigen::Vector3d& p_m_e, Eigen::Matrix3d* A,
                                        Eigen::Vector3d* b) const {
  if (!theta_rad.allFinite() || !p_m_e.allFinite())
    return false;
  constraints(theta_rad, p_m_e, *A, *b);
  return true;
}

Result<Eigen::Matrix3d> DeltaKinematics::jacobianAt(const Eigen::Vector3d& theta_rad,
                                                    const Eigen::Vector3d& p_m_e) const {
  Eigen::Matrix3d A;
  Eigen::Vector3d b;
  if (!finiteConstraints(theta_rad, p_m_e, &A, &b))
    return makeError(ErrorCode::kInvalidArgument, "Jacobian needs finite theta and p_E");
  const double l3 = std::pow(geometry_.forearm_m, 3);
  if (std::abs(A.determinant()) < 1e-6 * l3) {
    return makeError(ErrorCode::kSingular, "forearms are (nearly) coplanar at theta " +
                                               vecStr(theta_rad) + ": the Jacobian is singular");
  }
  // Eq. (2b): Jac = A^-1 diag(b).
  return Eigen::Matrix3d(A.inverse() * b.asDiagonal());
}

Result<Eigen::Matrix3d> DeltaKinematics::inverseJacobianAt(const Eigen::Vector3d& theta_rad,
                                                           const Eigen::Vector3d& p_m_e) const {
  Eigen::Matrix3d A;
  Eigen::Vector3d b;
  if (!finiteConstraints(theta_rad, p_m_e, &A, &b))
    return makeError(ErrorCode::kInvalidArgument, "Jacobian needs finite theta and p_E");
  const double scale = geometry_.forearm_m * geometry_.upper_arm_m;
  if ((b.array().abs() < 1e-6 * scale).any()) {
    return makeError(ErrorCode::kSingular, "a forearm is aligned with its upper arm at theta " +
                                               vecStr(theta_rad) +
                                               ": the inverse Jacobian is singular");
  }
  // Jac^-1 = diag(b)^-1 A.
  return Eigen::Matrix3d(b.cwiseInverse().asDiagonal() * A);
}

Result<ArmCommand> armControlLaw(const DeltaKinematics& kinematics, const Eigen::Vector3d& p_des_m,
                                 const Eigen::Vector3d& v_des_m_s, const Eigen::Vector3d& theta_rad,
                                 const Eigen::Matrix3d& K_theta) {
  if (!v_des_m_s.allFinite() || !theta_rad.allFinite() || !K_theta.allFinite()) {
    return makeError(ErrorCode::kInvalidArgument,
                     "arm control law needs finite v_des, theta and K_theta");
  }
  Result<Eigen::Vector3d> theta_des = kinematics.inverse(p_des_m);
  if (!theta_des)
    return theta_des.error();
  Result<Eigen::Matrix3d> jac_inv = kinematics.inverseJacobianAt(*theta_des, p_des_m);
  if (!jac_inv)
    return jac_inv.error();
  ArmCommand cmd;
  cmd.theta_des_rad = *theta_des;
  // Eq. (9): feed-forward through the inverse Jacobian plus proportional joint feedback.
  cmd.theta_dot_des_rad_s = *jac_inv * v_des_m_s + K_theta * (*theta_des - theta_rad);
  return cmd;
}

}  // namespace flyaware
