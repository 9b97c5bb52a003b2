// sim_hover_harness: the simulator's test-harness controller (not flight control). Answers each
// IMU sample with a MotorCommand stamped with its time (lockstep), flying the harness
// HoverController on mocap odometry and the gyro to ~setpoint, climbing at ~climb_rate_m_s.
#include <nav_msgs/Odometry.h>
#include <ros/ros.h>
#include <sensor_msgs/Imu.h>

#include <deque>
#include <optional>

#include "flyaware/MotorCommand.h"
#include "flyaware/ros/params_ros.h"
#include "flyaware/sim/hover_controller.h"
#include "flyaware/sim/sim_config_yaml.h"

namespace {

class Harness {
 public:
  Harness(ros::NodeHandle& nh, const flyaware::sim::HoverController& ctl,
          const Eigen::Vector3d& setpoint, double climb_rate)
      : ctl_(ctl), setpoint_(setpoint), climb_rate_(climb_rate) {
    pub_ = nh.advertise<flyaware::MotorCommand>("motor_command", 10);
    odom_sub_ =
        nh.subscribe("mocap/odom", 10, &Harness::onOdom, this, ros::TransportHints().tcpNoDelay());
    imu_sub_ =
        nh.subscribe("imu/data_raw", 10, &Harness::onImu, this, ros::TransportHints().tcpNoDelay());
  }

 private:
  void onOdom(const nav_msgs::Odometry& m) { pending_.push_back(m); }

  // Odometry is used one tick late: a sample stamped before the IMU sample being answered has
  // surely arrived (a whole lockstep round trip ago), so every run sees the same data.
  void useOdometryBefore(const ros::Time& t) {
    while (!pending_.empty() && pending_.front().header.stamp < t) {
      useOdom(pending_.front());
      pending_.pop_front();
    }
  }

  void useOdom(const nav_msgs::Odometry& m) {
    const auto& p = m.pose.pose.position;
    const auto& q = m.pose.pose.orientation;
    const auto& v = m.twist.twist.linear;
    p_ = Eigen::Vector3d(p.x, p.y, p.z);
    q_ = Eigen::Quaterniond(q.w, q.x, q.y, q.z);
    v_ = q_ * Eigen::Vector3d(v.x, v.y, v.z);
    if (!start_)
      start_ = std::make_pair(p_, m.header.stamp.toSec());
  }

  void onImu(const sensor_msgs::Imu& imu) {
    // Answer nothing until the first odometry: in lockstep the simulator holds its first
    // tick (and repeats its data) until then, so every run starts alike.
    useOdometryBefore(imu.header.stamp);
    if (!start_) {
      // The first tick: in lockstep the simulator repeats it until answered; start from it.
      if (pending_.empty() || pending_.front().header.stamp != imu.header.stamp)
        return;
      useOdom(pending_.front());
      pending_.pop_front();
    }
    flyaware::MotorCommand cmd;
    cmd.header.stamp = imu.header.stamp;
    {
      // Climb from the start position to the setpoint at climb_rate.
      const double t = imu.header.stamp.toSec() - start_->second;
      Eigen::Vector3d target = setpoint_;
      const double climbed = start_->first.z() + climb_rate_ * std::max(0.0, t);
      target.z() = std::min(setpoint_.z(), std::max(start_->first.z(), climbed));
      const Eigen::Vector3d w(imu.angular_velocity.x, imu.angular_velocity.y,
                              imu.angular_velocity.z);
      const std::array<double, 4> speeds = ctl_.update(p_, v_, q_, w, target, 0.0);
      cmd.speed_rad_s.assign(speeds.begin(), speeds.end());
    }
    pub_.publish(cmd);
  }

  flyaware::sim::HoverController ctl_;
  Eigen::Vector3d setpoint_;
  double climb_rate_;
  Eigen::Vector3d p_ = Eigen::Vector3d::Zero(), v_ = Eigen::Vector3d::Zero();
  Eigen::Quaterniond q_ = Eigen::Quaterniond::Identity();
  std::optional<std::pair<Eigen::Vector3d, double>> start_;
  std::deque<nav_msgs::Odometry> pending_;
  ros::Publisher pub_;
  ros::Subscriber odom_sub_, imu_sub_;
};

}  // namespace

int main(int argc, char** argv) {
  ros::init(argc, argv, "sim_hover_harness");
  ros::NodeHandle nh, pnh("~");
  auto platform = flyaware::loadPlatformFromRos(pnh);
  if (!platform) {
    ROS_FATAL("sim_hover_harness: %s", platform.error().message.c_str());
    return 1;
  }
  std::vector<double> sp{0.0, 0.0, 1.0};
  pnh.param("setpoint", sp, sp);
  if (sp.size() != 3) {
    ROS_FATAL("sim_hover_harness: parameter '%s' must be [x, y, z]",
              pnh.resolveName("setpoint").c_str());
    return 1;
  }
  double payload = 0.0, climb = 0.5;
  pnh.param("payload_kg", payload, payload);
  pnh.param("climb_rate_m_s", climb, climb);
  const flyaware::sim::MotorParams motor =
      flyaware::sim::loadSimConfigFile(flyaware::sim::defaultSimConfigFile()).value().motor;
  const flyaware::sim::HoverController ctl(platform->params.mass_kg + payload,
                                           platform->params.inertia_kg_m2, motor);
  Harness harness(nh, ctl, Eigen::Vector3d(sp[0], sp[1], sp[2]), climb);
  ros::spin();
  return 0;
}
