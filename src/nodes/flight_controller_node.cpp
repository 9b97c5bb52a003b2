// flight_controller: the differential-flatness position loop (paper Sec. IV-B). Answers each
// odometry sample with an AttitudeTarget (thrust + attitude) stamped with that sample's time,
// which the rate controller waits for in lockstep. The reference is ~hold_position (default:
// where the vehicle starts) until a TrajectorySetpoint arrives on flight/setpoint. The mass is
// m^_t from SystemInertia once one is stamped before the sample (m_a until then).
#include <nav_msgs/Odometry.h>
#include <ros/ros.h>

#include <deque>

#include "flyaware/AttitudeTarget.h"
#include "flyaware/SystemInertia.h"
#include "flyaware/TrajectorySetpoint.h"
#include "flyaware/config/control_yaml.h"
#include "flyaware/ros/params_ros.h"

namespace flyaware {
namespace {

class FlightNode {
 public:
  FlightNode(ros::NodeHandle& nh, ros::NodeHandle& pnh, const PlatformParams& platform,
             const ControlParams& c)
      : mass_(platform.mass_kg), ctl_(c.position) {
    std::vector<double> hold;
    if (pnh.getParam("hold_position", hold) && hold.size() == 3) {
      ref_.p = Eigen::Vector3d(hold[0], hold[1], hold[2]);
      have_ref_ = true;
    }
    pnh.param("hold_yaw", ref_.yaw, 0.0);
    std::string inertia_topic = "system_inertia";
    pnh.param("inertia_topic", inertia_topic, inertia_topic);
    pub_ = nh.advertise<AttitudeTarget>("flight/attitude_target", 20);
    const auto nodelay = ros::TransportHints().tcpNoDelay();
    inertia_sub_ = nh.subscribe<SystemInertia>(
        inertia_topic, 20, [this](const SystemInertiaConstPtr& m) { inertia_q_.push_back(*m); }, {},
        nodelay);
    setpoint_sub_ = nh.subscribe("flight/setpoint", 10, &FlightNode::onSetpoint, this);
    odom_sub_ = nh.subscribe("mocap/odom", 20, &FlightNode::onOdom, this, nodelay);
  }

 private:
  void onSetpoint(const TrajectorySetpoint& s) {
    ref_.p = Eigen::Vector3d(s.position_m.x, s.position_m.y, s.position_m.z);
    ref_.v = Eigen::Vector3d(s.velocity_m_s.x, s.velocity_m_s.y, s.velocity_m_s.z);
    ref_.a = Eigen::Vector3d(s.acceleration_m_s2.x, s.acceleration_m_s2.y, s.acceleration_m_s2.z);
    ref_.yaw = s.yaw_rad;
    have_ref_ = true;
  }

  void onOdom(const nav_msgs::Odometry& m) {
    const ros::Time t = m.header.stamp;
    while (!inertia_q_.empty() && inertia_q_.front().header.stamp < t) {
      if (std::isfinite(inertia_q_.front().mass_kg) && inertia_q_.front().mass_kg > 0.0) {
        mass_ = inertia_q_.front().mass_kg;
      }
      inertia_q_.pop_front();
    }
    const auto& pp = m.pose.pose.position;
    const auto& qq = m.pose.pose.orientation;
    const auto& vv = m.twist.twist.linear;
    const Eigen::Vector3d p(pp.x, pp.y, pp.z);
    const Eigen::Quaterniond q(qq.w, qq.x, qq.y, qq.z);
    const Eigen::Vector3d v =
        q * Eigen::Vector3d(vv.x, vv.y, vv.z);  // odometry twist is in the child frame
    if (!have_ref_) {
      ref_.p = p;
      have_ref_ = true;
    }
    const double dt = last_t_.isZero() ? 0.0 : (t - last_t_).toSec();
    last_t_ = t;
    const ThrustAttitude out = ctl_.update(p, v, q, ref_, mass_, dt);
    if (!out.valid)
      ROS_WARN_THROTTLE(1.0, "flight_controller: invalid input, holding the last setpoint");
    AttitudeTarget target;
    target.header.stamp = t;
    target.header.frame_id = "world";
    target.orientation.w = out.q_des.w();
    target.orientation.x = out.q_des.x();
    target.orientation.y = out.q_des.y();
    target.orientation.z = out.q_des.z();
    target.thrust_n = out.thrust_n;
    pub_.publish(target);
  }

  double mass_;
  PositionController ctl_;
  FlatReference ref_;
  bool have_ref_ = false;
  ros::Time last_t_;
  std::deque<SystemInertia> inertia_q_;
  ros::Publisher pub_;
  ros::Subscriber inertia_sub_, setpoint_sub_, odom_sub_;
};

}  // namespace
}  // namespace flyaware

int main(int argc, char** argv) {
  ros::init(argc, argv, "flight_controller");
  ros::NodeHandle nh, pnh("~");
  auto platform = flyaware::loadPlatformFromRos(pnh);
  if (!platform) {
    ROS_FATAL("flight_controller: %s", platform.error().message.c_str());
    return 1;
  }
  auto control = flyaware::loadControlFromRos(pnh);
  if (!control) {
    ROS_FATAL("flight_controller: %s", control.error().message.c_str());
    return 1;
  }
  flyaware::FlightNode node(nh, pnh, platform->params, *control);
  ros::spin();
  return 0;
}
