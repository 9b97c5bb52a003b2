// px4_bridge: the onboard stack to a PX4 v1.14 flight controller over MAVLink 2 (~url: UDP or a
// serial port, flyaware/mavlink/transport.h). The link itself is flyaware::px4::Px4Link; this
// node moves its bytes and converts messages:
//   in:  flight/attitude_target -> SET_ATTITUDE_TARGET: ~setpoint_mode "rates" (default): the
//        body rates of our attitude loop (AttitudeController, control.yaml, with the position
//        loop's rate feed-forward) on the motion capture of the target's stamp, PX4 flying its
//        rate loop; "attitude": the attitude, PX4 flying its own attitude loop (PX4 takes no
//        roll/pitch rate feed-forward with it); both with the collective thrust
//        system_inertia (K_k_diag) -> MC_ROLLRATE_K, MC_PITCHRATE_K, MC_YAWRATE_K (PARAM_SET), with
//        ~mode iags (with ~mode px4 PX4 keeps its gains)
//        mocap/odom -> ODOMETRY (PX4's EKF)
//        px4/offboard (Bool): true arms and switches to OFFBOARD (refused unless every input is
//        alive), false lands (MAV_CMD_NAV_LAND)
//   out: imu/data_raw (HIGHRES_IMU), esc/rotor_speeds (ESC_STATUS), px4/odom (PX4's ODOMETRY),
//        px4/attitude (ATTITUDE_QUATERNION, as sensor_msgs/Imu), px4/status (Px4Status)
// Telemetry is stamped with the time it arrives (ROS time). On exit the gains PX4 had are
// written back (up to ~restore_timeout_s).
#include <geometry_msgs/Vector3.h>
#include <nav_msgs/Odometry.h>
#include <ros/ros.h>
#include <sensor_msgs/Imu.h>
#include <std_msgs/Bool.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <thread>

#include "flyaware/AttitudeTarget.h"
#include "flyaware/MotorSpeeds.h"
#include "flyaware/Px4Status.h"
#include "flyaware/SystemInertia.h"
#include "flyaware/mavlink/offboard_rates.h"
#include "flyaware/mavlink/px4_link.h"
#include "flyaware/mavlink/transport.h"
#include "flyaware/ros/conversions.h"
#include "flyaware/ros/node_main.h"
#include "flyaware/ros/params_ros.h"

namespace flyaware {
namespace {

double wallNow() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

// An integer parameter in [lo, hi] (default `def`), or a ConfigError naming it.
int intParam(const ros::NodeHandle& pnh, const std::string& key, int def, int lo, int hi) {
  int v = def;
  pnh.param(key, v, def);
  if (v < lo || v > hi)
    throw ConfigError(pnh.resolveName(key) + " must be in [" + std::to_string(lo) + ", " +
                      std::to_string(hi) + "], got " + std::to_string(v));
  return v;
}
double positiveParam(const ros::NodeHandle& pnh, const std::string& key, double def) {
  double v = def;
  pnh.param(key, v, def);
  if (!(std::isfinite(v) && v > 0.0))
    throw ConfigError(pnh.resolveName(key) + " must be a positive number, got " +
                      std::to_string(v));
  return v;
}

px4::LinkConfig linkConfig(const ros::NodeHandle& pnh, const PlatformParams& platform,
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

class Px4BridgeNode {
 public:
  Px4BridgeNode(ros::NodeHandle& nh, ros::NodeHandle& pnh)
      : Px4BridgeNode(nh, pnh, orConfigError(loadPlatformFromRos(pnh)).params) {}
  Px4BridgeNode(ros::NodeHandle& nh, ros::NodeHandle& pnh, const PlatformParams& platform)
      : Px4BridgeNode(nh, pnh, platform, orConfigError(loadControlFromRos(pnh, platform))) {}
  Px4BridgeNode(ros::NodeHandle& nh, ros::NodeHandle& pnh, const PlatformParams& platform,
                const ControlParams& control)
      : link_(linkConfig(pnh, platform, control)), rates_(control.attitude) {
    std::string mode = "rates";
    pnh.param("setpoint_mode", mode, mode);
    if (mode != "rates" && mode != "attitude")
      throw ConfigError(pnh.resolveName("setpoint_mode") + " must be rates or attitude, got \"" +
                        mode + "\"");
    rates_mode_ = mode == "rates";
    // The controller PX4 flies: its own rate PID (px4), or IAGS with K_k as MC_*RATE_K (iags).
    std::string controller = "iags";
    pnh.param("mode", controller, controller);
    if (controller != "iags" && controller != "px4")
      throw ConfigError(pnh.resolveName("mode") + " must be iags or px4 (PX4 has no " + controller +
                        " augmentation), got \"" + controller + "\"");
    write_gains_ = controller == "iags";
    std::string url = "udp://:14540@127.0.0.1:14580";  // PX4 SITL's offboard link
    pnh.param("url", url, url);
    auto t = mavlink::openTransport(url);
    if (!t)
      throw ConfigError(pnh.resolveName("url") + ": " + t.error().message);
    transport_ = std::move(t).value();
    const double rate = positiveParam(pnh, "rate_hz", 250.0);
    restore_timeout_s_ = positiveParam(pnh, "restore_timeout_s", 3.0);
    imu_pub_ = nh.advertise<sensor_msgs::Imu>("imu/data_raw", 50);
    esc_pub_ = nh.advertise<MotorSpeeds>("esc/rotor_speeds", 50);
    odom_pub_ = nh.advertise<nav_msgs::Odometry>("px4/odom", 20);
    attitude_pub_ = nh.advertise<sensor_msgs::Imu>("px4/attitude", 20);
    status_pub_ = nh.advertise<Px4Status>("px4/status", 10, true);
    const auto fast = ros::TransportHints().tcpNoDelay();
    att_sub_ = nh.subscribe("flight/attitude_target", 20, &Px4BridgeNode::onAttitude, this, fast);
    inertia_sub_ = nh.subscribe("system_inertia", 20, &Px4BridgeNode::onInertia, this);
    mocap_sub_ = nh.subscribe("mocap/odom", 20, &Px4BridgeNode::onMocap, this, fast);
    offboard_sub_ = nh.subscribe("px4/offboard", 2, &Px4BridgeNode::onOffboard, this);
    timer_ = nh.createWallTimer(ros::WallDuration(1.0 / rate),
                                [this](const ros::WallTimerEvent&) { step(); });
    ROS_INFO("px4_bridge: MAVLink 2 on %s", transport_->describe().c_str());
  }

  // The gains PX4 had, written back before the bridge goes.
  ~Px4BridgeNode() {
    timer_.stop();
    const double start = wallNow();
    link_.restoreGains(start);
    while (!link_.restoreDone() && wallNow() - start < restore_timeout_s_) {
      exchange(wallNow());
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    if (link_.status().gains_known && !link_.restoreDone())
      ROS_ERROR("px4_bridge: MC_*RATE_K not restored within %.1f s (PX4 keeps %.3f %.3f %.3f)",
                restore_timeout_s_, link_.status().kk_written.x(), link_.status().kk_written.y(),
                link_.status().kk_written.z());
  }

 private:
  void send(const std::vector<std::uint8_t>& bytes) {
    if (bytes.empty())
      return;
    const Result<bool> r = transport_->write(bytes);
    if (!r)
      ROS_WARN_THROTTLE(1.0, "px4_bridge: %s", r.error().message.c_str());
  }

  // Reads what has come, lets the link answer, sends what is due.
  void exchange(double now) {
    const auto in = transport_->read();
    if (!in)
      ROS_WARN_THROTTLE(1.0, "px4_bridge: %s", in.error().message.c_str());
    else if (!in.value().empty())
      link_.receive(in.value(), now);
    send(link_.poll(now));
    for (const std::string& e : link_.takeErrors())
      ROS_ERROR("px4_bridge: %s", e.c_str());
  }

  void step() {
    const double now = wallNow();
    exchange(now);
    const ros::Time stamp = ros::Time::now();
    for (const px4::Imu& s : link_.takeImu()) {
      sensor_msgs::Imu m;
      m.header.stamp = stamp;
      m.header.frame_id = "base_link";
      m.orientation_covariance[0] = -1.0;  // no orientation in this message
      m.linear_acceleration = toVector3Msg(s.accel_flu);
      m.angular_velocity = toVector3Msg(s.gyro_flu);
      imu_pub_.publish(m);
    }
    for (const px4::EscSpeeds& e : link_.takeEsc()) {
      MotorSpeeds m;
      m.header.stamp = stamp;
      m.speed_rad_s.assign(e.speed_rad_s.begin(), e.speed_rad_s.end());
      esc_pub_.publish(m);
    }
    for (const px4::Odometry& o : link_.takeOdometry()) {
      nav_msgs::Odometry m;  // PX4's estimate; the twist in the body (REP-105's child frame)
      m.header.stamp = stamp;
      m.header.frame_id = "px4_odom";
      m.child_frame_id = "base_link";
      m.pose.pose.position = toPointMsg(o.p_enu);
      m.pose.pose.orientation = toQuaternionMsg(o.q_enu_flu);
      m.twist.twist.linear = toVector3Msg(o.v_flu);
      m.twist.twist.angular = toVector3Msg(o.w_flu);
      odom_pub_.publish(m);
    }
    for (const px4::Attitude& a : link_.takeAttitude()) {
      sensor_msgs::Imu m;  // PX4's attitude estimate and body rates
      m.header.stamp = stamp;
      m.header.frame_id = "base_link";
      m.orientation = toQuaternionMsg(a.q_enu_flu);
      m.angular_velocity = toVector3Msg(a.rates_flu);
      m.linear_acceleration_covariance[0] = -1.0;  // no acceleration in this message
      attitude_pub_.publish(m);
    }
    const px4::LinkStatus& s = link_.status();
    const bool changed = s.link_alive != last_.link_alive || s.armed != last_.armed ||
                         s.offboard != last_.offboard || s.error != last_.error;
    if (changed || now - last_status_s_ >= 0.5) {
      publishStatus(stamp);
      last_status_s_ = now;
      last_ = s;
    }
  }

  void publishStatus(const ros::Time& stamp) {
    const px4::LinkStatus& s = link_.status();
    const auto& c = link_.counters();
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
    status_pub_.publish(m);
  }

  void onAttitude(const AttitudeTarget& m) {
    const double stamp = m.header.stamp.toSec();
    if (!rates_mode_) {
      send(link_.attitudeTarget(toEigen(m.orientation), m.thrust_n, stamp, wallNow()));
      return;
    }
    // The attitude the position loop computed this target from: the mocap sample of its stamp.
    const auto sp = rates_.rates(stamp, toEigen(m.orientation), toEigen(m.body_rate));
    if (!sp)
      return;
    if (sp->attitude_t_s != stamp)
      ROS_WARN_THROTTLE(1.0, "px4_bridge: no motion capture at t = %.3f s; the attitude of %.3f s",
                        stamp, sp->attitude_t_s);
    send(link_.rateTarget(sp->rates_flu, m.thrust_n, stamp, wallNow()));
  }
  void onInertia(const SystemInertia& m) {
    if (write_gains_)
      link_.setRateGains(Eigen::Vector3d(m.K_k_diag.x, m.K_k_diag.y, m.K_k_diag.z), wallNow());
  }
  void onMocap(const nav_msgs::Odometry& m) {
    if (rates_mode_)
      rates_.addAttitude(m.header.stamp.toSec(), toEigen(m.pose.pose.orientation));
    px4::Odometry o;
    o.t_s = m.header.stamp.toSec();
    o.p_enu = toEigen(m.pose.pose.position);
    o.q_enu_flu = toEigen(m.pose.pose.orientation);
    o.v_flu = toEigen(m.twist.twist.linear);
    o.w_flu = toEigen(m.twist.twist.angular);
    send(link_.mocapOdometry(o, wallNow()));
  }
  void onOffboard(const std_msgs::Bool& m) {
    if (m.data) {
      if (link_.requestOffboard(wallNow()))
        ROS_INFO("px4_bridge: arming and switching to OFFBOARD");
    } else {
      ROS_WARN("px4_bridge: landing (operator)");
      link_.requestLand(wallNow());
    }
  }

  px4::Px4Link link_;
  px4::OffboardRates rates_;
  bool rates_mode_ = true, write_gains_ = true;
  std::unique_ptr<mavlink::Transport> transport_;
  double restore_timeout_s_ = 3.0, last_status_s_ = -1e9;
  px4::LinkStatus last_;
  ros::Publisher imu_pub_, esc_pub_, odom_pub_, attitude_pub_, status_pub_;
  ros::Subscriber att_sub_, inertia_sub_, mocap_sub_, offboard_sub_;
  ros::WallTimer timer_;
};

}  // namespace
}  // namespace flyaware

int main(int argc, char** argv) {
  return flyaware::runNode<flyaware::Px4BridgeNode>(argc, argv, "px4_bridge");
}
