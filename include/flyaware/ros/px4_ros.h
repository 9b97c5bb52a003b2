// ROS side of the PX4 link (flyaware/mavlink/px4_link.h): the px4_bridge node's parameters and
// the conversions between the link's decoded telemetry and ROS messages.
#pragma once

#include <nav_msgs/Odometry.h>
#include <ros/node_handle.h>
#include <sensor_msgs/Imu.h>

#include <string>

#include "flyaware/MotorSpeeds.h"
#include "flyaware/Px4Status.h"
#include "flyaware/config/control_yaml.h"
#include "flyaware/mavlink/px4_link.h"

namespace flyaware {

/// The link's configuration from the private parameters ~sysid, ~compid, ~target_sysid,
/// ~target_compid, ~link_timeout_s, ~input_timeout_s, ~param_timeout_s, ~param_tries,
/// ~command_timeout_s, ~kk_threshold, ~kk_min_period_s, ~max_thrust_n and ~esc_order, with the
/// K_k bounds of the platform and the mixer's full thrust as max_thrust_n's default. Throws
/// ConfigError naming the parameter.
px4::LinkConfig loadPx4LinkFromRos(const ros::NodeHandle& pnh, const PlatformParams& platform,
                                   const ControlParams& control);

/// The bridge's own parameters.
struct Px4BridgeParams {
  bool rates_mode = true;   ///< ~setpoint_mode rates (body rates) or attitude
  bool write_gains = true;  ///< ~mode iags (K_k as MC_*RATE_K) or px4 (PX4 keeps its gains)
  std::string url = "udp://:14540@127.0.0.1:14580";  ///< ~url: PX4 SITL's offboard link
  double rate_hz = 250.0;                            ///< ~rate_hz: the exchange's rate
  double restore_timeout_s = 3.0;                    ///< ~restore_timeout_s
};
/// Throws ConfigError naming the parameter.
Px4BridgeParams loadPx4BridgeFromRos(const ros::NodeHandle& pnh);

/// HIGHRES_IMU as sensor_msgs/Imu in base_link (no orientation), stamped `stamp`.
sensor_msgs::Imu toImuMsg(const px4::Imu& s, const ros::Time& stamp);
/// ATTITUDE_QUATERNION as sensor_msgs/Imu: attitude and body rates (no acceleration).
sensor_msgs::Imu toAttitudeMsg(const px4::Attitude& a, const ros::Time& stamp);
/// PX4's ODOMETRY in px4_odom, the twist in base_link (REP-105's child frame).
nav_msgs::Odometry toOdometryMsg(const px4::Odometry& o, const ros::Time& stamp);
/// ESC_STATUS in the mixer's rotor order.
MotorSpeeds toMotorSpeedsMsg(const px4::EscSpeeds& e, const ros::Time& stamp);
/// The link's state and frame counters.
Px4Status toPx4StatusMsg(const px4::LinkStatus& s, const mavlink::FrameParser::Counters& c,
                         const ros::Time& stamp);
/// The motion capture's odometry (twist in the body) for PX4's ODOMETRY.
px4::Odometry fromOdometryMsg(const nav_msgs::Odometry& m);

}  // namespace flyaware
