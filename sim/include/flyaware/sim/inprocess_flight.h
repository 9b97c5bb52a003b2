// The onboard flight stack (position, attitude and rate loops with the mixer, as the
// flight_controller and rate_controller nodes run it) flying a Simulator in process, without
// ROS: for closed-loop tests and tools (system identification). Inertia comes from the
// simulator's ground truth (an oracle) unless set.
#pragma once

#include <Eigen/Core>
#include <optional>

#include "flyaware/config/control_yaml.h"
#include "flyaware/sim/simulator.h"

namespace flyaware::sim {

class InProcessFlight {
 public:
  InProcessFlight(Simulator& sim, const PlatformParams& platform, const ControlParams& control);

  void setReference(const FlatReference& ref) { ref_ = ref; }
  /// A torque added to the rate loop's demand before the mixer [N m] (identification input).
  void setTorqueInjection(const Eigen::Vector3d& tau) { injection_ = tau; }
  /// Runs the controllers on this tick's sensors, commands the motors and steps the simulator.
  void tick();

  /// The torque demanded of the mixer in the last tick (rate loop + injection) [N m].
  const Eigen::Vector3d& torqueDemand() const { return demand_; }
  /// The schedule diag(K_k) in use (ones unless IAGS).
  const Eigen::Vector3d& gainSchedule() const { return kk_; }

 private:
  Simulator& sim_;
  PlatformParams platform_;
  ControlParams control_;
  PositionController pos_;
  RateLoop loop_;
  FlatReference ref_;
  ThrustAttitude target_;
  Eigen::Vector3d injection_ = Eigen::Vector3d::Zero(), demand_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d kk_ = Eigen::Vector3d::Ones();
};

}  // namespace flyaware::sim
