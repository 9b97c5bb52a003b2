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
#include <nav_msgs/Odometry.h>
#include <ros/ros.h>
#include <sensor_msgs/Imu.h>
#include <std_msgs/Bool.h>

#include <chrono>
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
#include "flyaware/ros/px4_ros.h"

namespace flyaware {
namespace {

double wallNow() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

class Px4BridgeNode {
 public:
  Px4BridgeNode(ros::NodeHandle& nh, ros::NodeHandle& pnh)
      : Px4BridgeNode(nh, pnh, orConfigError(loadPlatformFromRos(pnh)).params) {}
  Px4BridgeNode(ros::NodeHandle& nh, ros::NodeHandle& pnh, const PlatformParams& platform)
      : Px4BridgeNode(nh, pnh, platform, orConfigError(loadControlFromRos(pnh, platform))) {}
  Px4BridgeNode(ros::NodeHandle& nh, ros::NodeHandle& pnh, const PlatformParams& platform,
                const ControlParams& control)
      : link_(loadPx4LinkFromRos(pnh, platform, control)),
        rates_(control.attitude),
        params_(loadPx4BridgeFromRos(pnh)) {
    auto t = mavlink::openTransport(params_.url);
    if (!t)
      throw ConfigError(pnh.resolveName("url") + ": " + t.error().message);
    transport_ = std::move(t).value();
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
    timer_ = nh.createWallTimer(ros::WallDuration(1.0 / params_.rate_hz),
                                [this](const ros::WallTimerEvent&) { step(); });
    ROS_INFO("px4_bridge: MAVLink 2 on %s", transport_->describe().c_str());
  }

  // The gains PX4 had, written back before the bridge goes.
  ~Px4BridgeNode() {
    timer_.stop();
    const double start = wallNow();
    link_.restoreGains(start);
    while (!link_.restoreDone() && wallNow() - start < params_.restore_timeout_s) {
      exchange(wallNow());
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    if (link_.status().gains_known && !link_.restoreDone())
      ROS_ERROR("px4_bridge: MC_*RATE_K not restored within %.1f s (PX4 keeps %.3f %.3f %.3f)",
                params_.restore_timeout_s, link_.status().kk_written.x(),
                link_.status().kk_written.y(), link_.status().kk_written.z());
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
    for (const px4::Imu& s : link_.takeImu())
      imu_pub_.publish(toImuMsg(s, stamp));
    for (const px4::EscSpeeds& e : link_.takeEsc())
      esc_pub_.publish(toMotorSpeedsMsg(e, stamp));
    for (const px4::Odometry& o : link_.takeOdometry())
      odom_pub_.publish(toOdometryMsg(o, stamp));  // PX4's estimate
    for (const px4::Attitude& a : link_.takeAttitude())
      attitude_pub_.publish(toAttitudeMsg(a, stamp));  // PX4's attitude estimate and body rates
    const px4::LinkStatus& s = link_.status();
    const bool changed = s.link_alive != last_.link_alive || s.armed != last_.armed ||
                         s.offboard != last_.offboard || s.error != last_.error;
    if (changed || now - last_status_s_ >= 0.5) {
      status_pub_.publish(toPx4StatusMsg(s, link_.counters(), stamp));
      last_status_s_ = now;
      last_ = s;
    }
  }

  void onAttitude(const AttitudeTarget& m) {
    const double stamp = m.header.stamp.toSec();
    if (!params_.rates_mode) {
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
    if (params_.write_gains)
      link_.setRateGains(Eigen::Vector3d(m.K_k_diag.x, m.K_k_diag.y, m.K_k_diag.z), wallNow());
  }
  void onMocap(const nav_msgs::Odometry& m) {
    if (params_.rates_mode)
      rates_.addAttitude(m.header.stamp.toSec(), toEigen(m.pose.pose.orientation));
    send(link_.mocapOdometry(fromOdometryMsg(m), wallNow()));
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
  Px4BridgeParams params_;
  std::unique_ptr<mavlink::Transport> transport_;
  double last_status_s_ = -1e9;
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
