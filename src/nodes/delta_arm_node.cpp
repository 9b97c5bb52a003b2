// delta_arm: the arm control law of Eq. (9) at the joint-state rate (100 Hz). Answers each
// JointState with a ServoCommand stamped with its time (lockstep with the simulator). The
// end-effector reference is arm/setpoint (EndEffectorSetpoint) or the built-in ~trajectory:
// "hold" at ~center_m, or "sweep": ~cycles back-and-forth moves of +-~amplitude_m along
// ~axis at ~speed_m_s from ~start_time_s (the hover benchmark of Table II).
#include <ros/ros.h>
#include <sensor_msgs/JointState.h>

#include <map>

#include "flyaware/EndEffectorSetpoint.h"
#include "flyaware/ServoCommand.h"
#include "flyaware/core/delta_kinematics.h"
#include "flyaware/ros/conversions.h"
#include "flyaware/ros/log_throttle.h"
#include "flyaware/ros/node_nodelet.h"
#include "flyaware/ros/params_ros.h"
#include "flyaware/ros/stamped_queue.h"

namespace flyaware {
namespace {

class ArmNode {
 public:
  ArmNode(ros::NodeHandle& nh, ros::NodeHandle& pnh)
      : ArmNode(nh, pnh, orConfigError(loadPlatformFromRos(pnh)).params) {
    std::string why;
    if (!valid(&why))
      throw ConfigError(why);
  }
  ArmNode(ros::NodeHandle& nh, ros::NodeHandle& pnh, const PlatformParams& platform)
      : kin_(platform.delta) {
    center_ = kin_.forward(Eigen::Vector3d::Constant(0.5)).value();
    std::vector<double> v;
    if (pnh.getParam("center_m", v) && v.size() == 3)
      center_ = Eigen::Vector3d(v[0], v[1], v[2]);
    if (pnh.getParam("axis", v) && v.size() == 3)
      axis_ = Eigen::Vector3d(v[0], v[1], v[2]).normalized();
    pnh.param("trajectory", trajectory_, std::string("hold"));
    pnh.param("amplitude_m", amplitude_, 0.05);
    pnh.param("speed_m_s", speed_, 0.10);
    pnh.param("cycles", cycles_, 5);
    pnh.param("start_time_s", start_, 2.0);
    double k = 20.0;
    pnh.param("K_theta", k, k);  // paper Table I: diag(20, 20, 20)
    K_theta_ = k * Eigen::Matrix3d::Identity();
    pub_ = nh.advertise<ServoCommand>("arm/servo_command", 10);
    setpoint_sub_ = nh.subscribe("arm/setpoint", 10, &ArmNode::onSetpoint, this);
    joint_sub_ = nh.subscribe("joint_states", 10, &ArmNode::onJoints, this,
                              ros::TransportHints().tcpNoDelay());
  }

  bool valid(std::string* why) const {
    if (trajectory_ != "hold" && trajectory_ != "sweep") {
      *why = "~trajectory must be hold or sweep";
      return false;
    }
    if (!(amplitude_ >= 0.0 && speed_ > 0.0 && cycles_ >= 0)) {
      *why = "~amplitude_m, ~speed_m_s and ~cycles must be non-negative (speed positive)";
      return false;
    }
    return true;
  }

 private:
  // A setpoint stamped ahead of the joint states takes effect at the first sample at or after
  // its stamp (the same tick in every run); one stamped zero at once, and one stamped at or before
  // a sample already answered at once with a warning (a run that depends on when it came).
  void onSetpoint(const EndEffectorSetpoint& s) {
    if (!s.header.stamp.isZero() && s.header.stamp > last_joint_stamp_) {
      pending_[s.header.stamp] = s;
      return;
    }
    if (!s.header.stamp.isZero())
      ROS_WARN("delta_arm: setpoint for t = %.4f s came in late (t = %.4f s); used now",
               s.header.stamp.toSec(), last_joint_stamp_.toSec());
    useSetpoint(s);
  }
  void useSetpoint(const EndEffectorSetpoint& s) {
    external_p_ = toEigen(s.position_m);
    external_v_ = toEigen(s.velocity_m_s);
    external_ = true;
  }

  // The built-in reference at time t: a triangle wave 0 -> +A -> -A -> 0 per cycle.
  void reference(double t, Eigen::Vector3d* p, Eigen::Vector3d* v) const {
    *p = center_;
    v->setZero();
    if (trajectory_ != "sweep" || amplitude_ <= 0.0)
      return;
    const double period = 4.0 * amplitude_ / speed_;
    const double tau = t - start_;
    if (tau < 0.0 || tau >= cycles_ * period)
      return;
    const double s = std::fmod(tau, period) * speed_;  // distance along this cycle
    double offset, dir;
    if (s < amplitude_) {
      offset = s, dir = 1.0;
    } else if (s < 3.0 * amplitude_) {
      offset = 2.0 * amplitude_ - s, dir = -1.0;
    } else {
      offset = s - 4.0 * amplitude_, dir = 1.0;
    }
    *p += offset * axis_;
    *v = dir * speed_ * axis_;
  }

  void onJoints(const sensor_msgs::JointState& js) {
    if (js.position.size() < 3)
      return;
    last_joint_stamp_ = js.header.stamp;
    applyDue(pending_, js.header.stamp, [this](const EndEffectorSetpoint& s) { useSetpoint(s); });
    const Eigen::Vector3d theta(js.position[0], js.position[1], js.position[2]);
    Eigen::Vector3d p, v;
    reference(js.header.stamp.toSec(), &p, &v);
    if (external_) {
      p = external_p_;
      v = external_v_;
    }
    Result<ArmCommand> cmd = armControlLaw(kin_, p, v, theta, K_theta_);  // Eq. (9)
    if (cmd) {
      last_ = *cmd;
      have_last_ = true;
    } else {
      FLYAWARE_WARN_THROTTLE(1.0, "delta_arm: %s; holding the last good command",
                             cmd.error().message.c_str());
      if (!have_last_) {
        last_.theta_des_rad = theta;
        last_.theta_dot_des_rad_s.setZero();
      }
      last_.theta_dot_des_rad_s.setZero();
    }
    ServoCommand out;
    out.header.stamp = js.header.stamp;
    for (int i = 0; i < 3; ++i) {
      out.position_rad[i] = last_.theta_des_rad[i];
      out.velocity_rad_s[i] = last_.theta_dot_des_rad_s[i];
    }
    pub_.publish(out);
  }

  DeltaKinematics kin_;
  Eigen::Vector3d center_, axis_ = Eigen::Vector3d::UnitY();
  std::string trajectory_;
  double amplitude_ = 0.05, speed_ = 0.1, start_ = 2.0;
  int cycles_ = 5;
  Eigen::Matrix3d K_theta_;
  bool external_ = false, have_last_ = false;
  Eigen::Vector3d external_p_ = Eigen::Vector3d::Zero(), external_v_ = Eigen::Vector3d::Zero();
  ArmCommand last_;
  ros::Publisher pub_;
  std::map<ros::Time, EndEffectorSetpoint> pending_;
  ros::Time last_joint_stamp_;
  ros::Subscriber setpoint_sub_, joint_sub_;
};

}  // namespace
}  // namespace flyaware

FLYAWARE_NODE(flyaware::ArmNode, DeltaArm, "delta_arm", 1)
