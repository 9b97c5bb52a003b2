#include "flyaware/ros/px4_ros.h"

#include <algorithm>
#include <vector>

#include "flyaware/ros/conversions.h"
#include "flyaware/ros/params_ros.h"

namespace flyaware {

px4::LinkConfig loadPx4LinkFromRos(const ros::NodeHandle& pnh, const PlatformParams& platform,
                                   const ControlParams& control) {
  px4::LinkConfig c;
  c.sysid = static_cast<std::uint8_t>(intParam(pnh, "sysid", 1, 1, 255));
  c.compid = static_cast<std::uint8_t>(intParam(pnh, "compid", 191, 1, 255));
  c.target_sysid = static_cast<std::uint8_t>(intParam(pnh, "target_sysid", 1, 1, 255));
  c.target_compid = static_cast<std::uint8_t>(intParam(pnh, "target_compid", 1, 1, 255));
  c.link_timeout_s = positiveParam(pnh, "link_timeout_s", c.link_timeout_s);
  c.input_timeout_s = positiveParam(pnh, "input_timeout_s", c.input_timeout_s);
  c.param_timeout_s = positiveParam(pnh, "param_timeout_s", c.param_timeout_s);
  c.param_tries = intParam(pnh, "param_tries", c.param_tries, 1, 100);
  c.command_timeout_s = positiveParam(pnh, "command_timeout_s", c.command_timeout_s);
  c.kk_threshold = positiveParam(pnh, "kk_threshold", c.kk_threshold);
  c.kk_min_period_s = positiveParam(pnh, "kk_min_period_s", c.kk_min_period_s);
  c.kk_upper = platform.kk_bounds;
  // time_boot_ms counts from the simulator's t = 0, or from the bridge's start on the vehicle.
  c.time_origin_s = ros::Time::isSimTime() ? 0.0 : ros::Time::now().toSec();
  // The mixer's full thrust: four rotors at their top speed (T = c_T w^2).
  const double w = control.mixer.max_speed_rad_s;
  c.max_thrust_n =
      positiveParam(pnh, "max_thrust_n", 4.0 * control.mixer.thrust_coefficient * w * w);
  std::vector<int> order;
  if (pnh.getParam("esc_order", order)) {
    std::vector<int> sorted = order;
    std::sort(sorted.begin(), sorted.end());
    if (sorted.size() != 4 || sorted.front() < 0 || sorted.back() > 7 ||
        std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end())
      throw ConfigError(pnh.resolveName("esc_order") +
                        " must list four different ESC indices (0-7), one per mixer rotor");
    std::copy(order.begin(), order.end(), c.esc_order.begin());
  }
  return c;
}

Px4BridgeParams loadPx4BridgeFromRos(const ros::NodeHandle& pnh) {
  Px4BridgeParams p;
  std::string mode = "rates";
  pnh.param("setpoint_mode", mode, mode);
  if (mode != "rates" && mode != "attitude")
    throw ConfigError(pnh.resolveName("setpoint_mode") + " must be rates or attitude, got \"" +
                      mode + "\"");
  p.rates_mode = mode == "rates";
  std::string controller = "iags";
  pnh.param("mode", controller, controller);
  if (controller != "iags" && controller != "px4")
    throw ConfigError(pnh.resolveName("mode") + " must be iags or px4 (PX4 has no " + controller +
                      " augmentation), got \"" + controller + "\"");
  p.write_gains = controller == "iags";
  pnh.param("url", p.url, p.url);
  p.rate_hz = positiveParam(pnh, "rate_hz", p.rate_hz);
  p.restore_timeout_s = positiveParam(pnh, "restore_timeout_s", p.restore_timeout_s);
  return p;
}

sensor_msgs::Imu toImuMsg(const px4::Imu& s, const ros::Time& stamp) {
  sensor_msgs::Imu m;
  m.header.stamp = stamp;
  m.header.frame_id = "base_link";
  m.orientation_covariance[0] = -1.0;  // no orientation in this message
  m.linear_acceleration = toVector3Msg(s.accel_flu);
  m.angular_velocity = toVector3Msg(s.gyro_flu);
  return m;
}

sensor_msgs::Imu toAttitudeMsg(const px4::Attitude& a, const ros::Time& stamp) {
  sensor_msgs::Imu m;
  m.header.stamp = stamp;
  m.header.frame_id = "base_link";
  m.orientation = toQuaternionMsg(a.q_enu_flu);
  m.angular_velocity = toVector3Msg(a.rates_flu);
  m.linear_acceleration_covariance[0] = -1.0;  // no acceleration in this message
  return m;
}

nav_msgs::Odometry toOdometryMsg(const px4::Odometry& o, const ros::Time& stamp) {
  nav_msgs::Odometry m;
  m.header.stamp = stamp;
  m.header.frame_id = "px4_odom";
  m.child_frame_id = "base_link";
  m.pose.pose.position = toPointMsg(o.p_enu);
  m.pose.pose.orientation = toQuaternionMsg(o.q_enu_flu);
  m.twist.twist.linear = toVector3Msg(o.v_flu);
  m.twist.twist.angular = toVector3Msg(o.w_flu);
  return m;
}

MotorSpeeds toMotorSpeedsMsg(const px4::EscSpeeds& e, const ros::Time& stamp) {
  MotorSpeeds m;
  m.header.stamp = stamp;
  m.speed_rad_s.assign(e.speed_rad_s.begin(), e.speed_rad_s.end());
  return m;
}

Px4Status toPx4StatusMsg(const px4::LinkStatus& s, const mavlink::FrameParser::Counters& c,
                         const ros::Time& stamp) {
  Px4Status m;
  m.header.stamp = stamp;
  m.link_alive = s.link_alive;
  m.armed = s.armed;
  m.offboard = s.offboard;
  m.px4_custom_mode = s.px4_custom_mode;
  m.gains_known = s.gains_known;
  m.kk_written = toVector3Msg(s.kk_written);
  m.kk_original = toVector3Msg(s.kk_original);
  m.param_writes = s.param_writes;
  m.param_retries = s.param_retries;
  m.param_failures = s.param_failures;
  m.link_losses = s.link_losses;
  m.frames_in = c.frames;
  m.crc_errors = c.crc_errors;
  m.unknown_ids = c.unknown_ids;
  m.malformed = c.malformed;
  m.error = s.error;
  return m;
}

px4::Odometry fromOdometryMsg(const nav_msgs::Odometry& m) {
  px4::Odometry o;
  o.t_s = m.header.stamp.toSec();
  o.p_enu = toEigen(m.pose.pose.position);
  o.q_enu_flu = toEigen(m.pose.pose.orientation);
  o.v_flu = toEigen(m.twist.twist.linear);
  o.w_flu = toEigen(m.twist.twist.angular);
  return o;
}

}  // namespace flyaware
