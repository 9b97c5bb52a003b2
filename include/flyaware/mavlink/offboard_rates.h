// The offboard attitude loop of px4_bridge's body-rate mode (ROS-free): the rate setpoint of an
// attitude target from the motion-capture attitude of the target's stamp (the sample the position
// loop computed it from), through the attitude controller of control.yaml with the position loop's
// rate feed-forward. PX4 then flies its rate loop on it.
#pragma once

#include <Eigen/Geometry>
#include <deque>
#include <optional>
#include <utility>

#include "flyaware/core/attitude_controller.h"

namespace flyaware::px4 {

class OffboardRates {
 public:
  explicit OffboardRates(const AttitudeControlParams& params) : attitude_(params) {}

  /// A motion-capture attitude at t [s] (kept for the targets of the next samples).
  void addAttitude(double t_s, const Eigen::Quaterniond& q_enu_flu);

  struct Setpoint {
    Eigen::Vector3d rates_flu;  ///< [rad/s]
    double attitude_t_s;        ///< the stamp of the attitude used (the target's if exact)
  };
  /// The body rates for the target (q_des, feed-forward `rate_ff`) stamped t: from the latest
  /// attitude at or before t; none before the first attitude or for a non-finite input.
  std::optional<Setpoint> rates(double t_s, const Eigen::Quaterniond& q_des,
                                const Eigen::Vector3d& rate_ff);

 private:
  static constexpr std::size_t kKept = 50;  // 0.5 s of 100 Hz motion capture
  AttitudeController attitude_;
  std::deque<std::pair<double, Eigen::Quaterniond>> attitudes_;
};

}  // namespace flyaware::px4
