#include "flyaware/sim/hover_controller.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

namespace flyaware::sim {

HoverController::HoverController(double mass_kg, const Eigen::Matrix3d& inertia_kg_m2,
                                 const MotorParams& motor, const QuadGeometry& geometry,
                                 const HoverGains& gains)
    : mass_(mass_kg), inertia_(inertia_kg_m2), motor_(motor), gains_(gains) {
  const double a = geometry.arm_xy_m, k = geometry.yaw_ratio_m;
  // Rotors 1 (+a,-a) CCW, 2 (-a,+a) CCW, 3 (+a,+a) CW, 4 (-a,-a) CW (PX4 quad X, FLU axes):
  // tau_x = sum y_i T_i, tau_y = -sum x_i T_i, tau_z = sum s_i k T_i.
  Eigen::Matrix4d A;
  A << 1, 1, 1, 1,   //
      -a, a, a, -a,  //
      -a, a, -a, a,  //
      -k, -k, k, k;
  allocation_inv_ = A.inverse();
}

double HoverController::hoverSpeed() const {
  return std::sqrt(mass_ * 9.81 / (4.0 * motor_.thrust_coefficient));
}

std::array<double, 4> HoverController::update(const Eigen::Vector3d& p, const Eigen::Vector3d& v,
                                              const Eigen::Quaterniond& q,
                                              const Eigen::Vector3d& w_body,
                                              const Eigen::Vector3d& p_des, double yaw_des) const {
  const Eigen::Vector3d a_des = gains_.kp_pos.cwiseProduct(p_des - p) -
                                gains_.kd_pos.cwiseProduct(v) + Eigen::Vector3d(0.0, 0.0, 9.81);
  const Eigen::Matrix3d R = q.toRotationMatrix();
  const double thrust = mass_ * a_des.dot(R.col(2));
  const Eigen::Vector3d b3 = a_des.normalized();
  const Eigen::Vector3d b1c(std::cos(yaw_des), std::sin(yaw_des), 0.0);
  const Eigen::Vector3d b2 = b3.cross(b1c).normalized();
  Eigen::Matrix3d Rd;
  Rd << b2.cross(b3), b2, b3;
  const Eigen::Matrix3d E = 0.5 * (Rd.transpose() * R - R.transpose() * Rd);
  const Eigen::Vector3d e_R(E(2, 1), E(0, 2), E(1, 0));
  const Eigen::Vector3d tau =
      inertia_ * (-gains_.k_att * e_R - gains_.k_rate * w_body) + w_body.cross(inertia_ * w_body);
  const Eigen::Vector4d T = allocation_inv_ * Eigen::Vector4d(thrust, tau.x(), tau.y(), tau.z());
  std::array<double, 4> w{};
  for (int i = 0; i < 4; ++i) {
    w[i] = std::clamp(std::sqrt(std::max(T[i], 0.0) / motor_.thrust_coefficient),
                      motor_.min_speed_rad_s, motor_.max_speed_rad_s);
  }
  return w;
}

}  // namespace flyaware::sim
