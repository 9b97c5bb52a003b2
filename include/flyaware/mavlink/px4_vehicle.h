// The vehicle's side of the MAVLink link, as a PX4 v1.14 autopilot holds it (ROS-free), for the
// simulator to stand in for PX4 (the px4_sitl node): it answers HEARTBEAT with its own (armed,
// custom mode), keeps MC_ROLLRATE_K, MC_PITCHRATE_K and MC_YAWRATE_K and answers
// PARAM_REQUEST_READ and PARAM_SET with PARAM_VALUE, takes COMMAND_LONG (arm/disarm, set mode
// OFFBOARD, land) with COMMAND_ACK, takes SET_ATTITUDE_TARGET and the offboard computer's
// ODOMETRY (the motion capture its EKF would fuse), and encodes its telemetry (HIGHRES_IMU,
// ATTITUDE_QUATERNION, ODOMETRY, ESC_STATUS). Frames convert as in px4_link.h.
#pragma once

#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "flyaware/mavlink/mavlink.h"
#include "flyaware/mavlink/px4_link.h"

namespace flyaware::px4 {

struct VehicleConfig {
  std::uint8_t sysid = 1, compid = 1;
  double max_thrust_n = 1.0;                 ///< collective thrust at a normalized thrust of 1
  std::array<int, 4> esc_order{0, 1, 2, 3};  ///< ESC_STATUS index of each mixer rotor
  bool armed_at_start = false, offboard_at_start = false;
  double heartbeat_period_s = 1.0;
  double param_min = 0.01, param_max = 5.0;  ///< PX4's range of MC_*RATE_K
};

/// The setpoint in force: SET_ATTITUDE_TARGET's attitude (or, with the attitude ignored, its
/// body rates) and thrust, and its time_boot_ms.
struct VehicleSetpoint {
  bool valid = false;
  double t_s = 0.0;
  bool rates = false;  ///< body rates given: the attitude loop is the offboard computer's
  Eigen::Quaterniond q_enu_flu = Eigen::Quaterniond::Identity();
  Eigen::Vector3d rates_flu = Eigen::Vector3d::Zero();
  double thrust_n = 0.0;
};

class Px4Vehicle {
 public:
  explicit Px4Vehicle(VehicleConfig config);

  /// Bytes from the offboard computer; answers (PARAM_VALUE, COMMAND_ACK) are queued for poll().
  void receive(const std::uint8_t* data, std::size_t n, double now_s);
  void receive(const std::vector<std::uint8_t>& d, double now_s) {
    receive(d.data(), d.size(), now_s);
  }
  /// The queued answers and the HEARTBEAT when due.
  std::vector<std::uint8_t> poll(double now_s);

  std::vector<std::uint8_t> imu(double t_s, const Eigen::Vector3d& accel_flu,
                                const Eigen::Vector3d& gyro_flu);
  std::vector<std::uint8_t> attitude(double t_s, const Eigen::Quaterniond& q_enu_flu,
                                     const Eigen::Vector3d& rates_flu);
  /// ODOMETRY as PX4 streams its estimate: MAV_FRAME_LOCAL_NED, velocity in MAV_FRAME_BODY_FRD.
  std::vector<std::uint8_t> odometry(const Odometry& o);
  std::vector<std::uint8_t> esc(double t_s, const std::array<double, 4>& speed_rad_s);

  const VehicleSetpoint& setpoint() const { return setpoint_; }
  /// The latest motion-capture ODOMETRY received (valid once one has come).
  const Odometry& mocap() const { return mocap_; }
  bool haveMocap() const { return have_mocap_; }
  /// diag(MC_ROLLRATE_K, MC_PITCHRATE_K, MC_YAWRATE_K).
  Eigen::Vector3d rateGains() const { return gains_; }
  bool armed() const { return armed_; }
  bool offboard() const { return main_mode_ == kPx4MainModeOffboard; }
  std::uint64_t paramWrites() const { return param_writes_; }
  const mavlink::FrameParser::Counters& counters() const { return parser_.counters(); }

 private:
  std::vector<std::uint8_t> frame(const char* name, const mavlink::Fields& f);
  void handle(const mavlink::Frame& f, double now_s);
  void paramValue(int index);

  VehicleConfig config_;
  mavlink::FrameParser parser_;
  std::uint8_t seq_ = 0;
  std::vector<std::uint8_t> out_;
  double last_heartbeat_s_ = -1e9;
  VehicleSetpoint setpoint_;
  Odometry mocap_;
  bool have_mocap_ = false;
  Eigen::Vector3d gains_{1.0, 1.0, 1.0};
  bool armed_ = false;
  std::uint32_t main_mode_ = 1;  // PX4 custom main mode: 1 manual, 4 auto, 6 offboard
  std::uint64_t param_writes_ = 0;
};

}  // namespace flyaware::px4
