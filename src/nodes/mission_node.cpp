// mission: the grasp mission (GraspMission) on ROS. One step per odometry sample: it reads the
// inertia aggregator's MassEstimate and the joint states stamped before the sample, asks
// presensing/presense for ~prompt when the mission wants it (its own thread: the simulator goes
// on while it works), publishes the minimum-jerk reference on flight/setpoint stamped with the
// sample, the switch commands, mission/status and, for rviz, mission/path.
//
// Determinism (~lockstep, on in the simulator): the MassEstimate of the previous sample and the
// joint states before this one are waited for, the flight controller waits for this node's
// setpoint, and the pre-sensing answer is taken exactly ~presense_wait_s of sim time after the
// request (the simulator is held there until it is in). The switches (suction, c_T
// calibration, attached) are SwitchCommands stamped a sample ahead; in lockstep their state
// (off at first) goes out every sample announcing the next, so the simulator and the
// aggregator wait for one still on its way instead of stepping past it.
#include <geometry_msgs/PoseStamped.h>
#include <nav_msgs/Odometry.h>
#include <nav_msgs/Path.h>
#include <ros/callback_queue.h>
#include <ros/ros.h>
#include <sensor_msgs/JointState.h>
#include <std_msgs/Bool.h>
#include <tf2_ros/transform_listener.h>

#include <chrono>
#include <future>
#include <optional>

#include "flyaware/MassEstimate.h"
#include "flyaware/ObjectEstimate.h"
#include "flyaware/Presense.h"
#include "flyaware/SwitchCommand.h"
#include "flyaware/core/grasp_mission.h"
#include "flyaware/ros/conversions.h"
#include "flyaware/ros/lockstep.h"
#include "flyaware/ros/log_throttle.h"
#include "flyaware/ros/message_conversions.h"
#include "flyaware/ros/node_nodelet.h"
#include "flyaware/ros/params_ros.h"
#include "flyaware/ros/tf_wait.h"

namespace flyaware {
namespace {

class MissionNode {
 public:
  MissionNode(ros::NodeHandle& nh, ros::NodeHandle& pnh)
      : params_(orConfigError(loadGraspMissionFromRos(pnh))),
        mission_(orConfigError(loadPlatformFromRos(pnh)).params, params_),
        tf_listener_(tf_) {
    pnh.param("prompt", prompt_, prompt_);
    if (prompt_.empty())
      throw ConfigError("parameter '" + pnh.resolveName("prompt") +
                        "' (the object to pick up) is required");
    // Hold the first sample (no setpoint: in lockstep the simulator waits) until mission/start.
    pnh.param("wait_for_start", wait_for_start_, wait_for_start_);
    pnh.param("input_timeout_s", input_timeout_s_, input_timeout_s_);
    pnh.param("tf_timeout_s", tf_timeout_s_, tf_timeout_s_);
    if (!(input_timeout_s_ > 0.0 && tf_timeout_s_ > 0.0))
      throw ConfigError("~input_timeout_s and ~tf_timeout_s must be positive");
    start_sub_ = nh.subscribe<std_msgs::Bool>(
        "mission/start", 1, [this](const std_msgs::BoolConstPtr& m) { started_ |= m->data; });
    setpoint_pub_ = nh.advertise<TrajectorySetpoint>("flight/setpoint", 10);
    switch_pubs_[0] = nh.advertise<SwitchCommand>("gripper/suction_command", 50, true);
    switch_pubs_[1] =
        nh.advertise<SwitchCommand>("inertia_aggregator/calibrate_thrust_command", 50, true);
    switch_pubs_[2] = nh.advertise<SwitchCommand>("inertia_aggregator/attach_command", 50, true);
    status_pub_ = nh.advertise<MissionStatus>("mission/status", 100, true);
    path_pub_ = nh.advertise<nav_msgs::Path>("mission/path", 2, true);
    text_pub_ = nh.advertise<visualization_msgs::Marker>("mission/status_marker", 2, true);
    // The aggregator's estimates and the joint states on a queue of their own, read by stamp.
    mass_.subscribe(nh, "mass_estimate", 50, &input_queue_);
    joints_.subscribe(nh, "joint_states", 20, &input_queue_, 50);
    odom_sub_ = nh.subscribe("mocap/odom", 20, &MissionNode::onOdom, this,
                             ros::TransportHints().tcpNoDelay());
  }

 private:
  void onOdom(const nav_msgs::Odometry& m) {
    const ros::Time t = m.header.stamp;
    if (answer_.repeated(t, [&] {
          if (last_sp_.header.stamp == t)
            setpoint_pub_.publish(last_sp_);
        }))
      return;
    if (wait_for_start_ && !started_)
      return;
    // The first sample is held until the joint-state connection is up and has delivered (the
    // simulator repeats its tick, joint state included), as the aggregator does.
    if (params_.lockstep && !answer_.any() &&
        !serveUntil(input_queue_, kFirstTickWaitS, [&] { return joints_.watch.any(); })) {
      ROS_INFO_ONCE("mission: first sample t = %.3f s: waiting for the joint states", t.toSec());
      return;
    }
    readInputs(t);
    MissionInputs in;
    in.t_s = t.toSec();
    in.p_w = toEigen(m.pose.pose.position);
    in.q_wb = toEigen(m.pose.pose.orientation);
    if (const auto& e = mass_.latest)
      takeMassEstimate(*e, &in);
    if (const auto& j = joints_.latest; j && j->position.size() >= 3)
      in.theta_rad = Eigen::Vector3d(j->position[0], j->position[1], j->position[2]);
    answer_.answered(t);
    last_p_ = in.p_w;
    const MissionOutput out = mission_.step(in, [this](double wait_s) { return poll(wait_s); });
    for (const MissionStatusData& st : out.entered) {
      ROS_INFO("mission: %s%s%s (t = %.2f s)", phaseName(st.phase), st.note.empty() ? "" : ": ",
               st.note.c_str(), st.t_s);
      status_pub_.publish(toMissionStatusMsg(st));
      if (st.phase == MissionPhase::kAbort)
        ROS_ERROR("mission: aborted to hover: %s", st.note.c_str());
    }
    if (out.request_presense)
      requestPresense(in.t_s);
    publish(t, out);
  }

  // The estimates stamped before t and the joint states before t; in lockstep the estimate of
  // the previous sample and every joint state before t are waited for (they come on other
  // connections than the odometry, so may be read after it: see StreamWatch).
  void readInputs(const ros::Time& t) {
    input_queue_.callAvailable();
    const auto mass_in = [&] {
      mass_.absorbBefore(t);
      return mass_.latest && mass_.latest->header.stamp >= answer_.last();
    };
    const bool wait = params_.lockstep && answer_.any();
    if (wait && !serveUntil(input_queue_, input_timeout_s_, mass_in))
      FLYAWARE_WARN_THROTTLE(1.0, "mission: no MassEstimate for t = %.3f s; using the latest",
                             answer_.last().toSec());
    mass_.absorbBefore(t);
    input_queue_.callAvailable();
    const auto joints_in = [&] { return joints_.watch.completeBefore(t); };
    if (wait && !serveUntil(input_queue_, input_timeout_s_, joints_in))
      FLYAWARE_WARN_THROTTLE(1.0, "mission: no joint state before t = %.3f s; using the latest",
                             t.toSec());
    joints_.absorbBefore(t);
  }

  // Asks presensing for the object in the first frame taken at or after now.
  void requestPresense(double now_s) {
    const std::string prompt = prompt_;
    const ros::Time not_before(now_s);
    presense_answer_ = std::async(std::launch::async, [prompt, not_before] {
      Presense srv;
      srv.request.prompt = prompt;
      srv.request.not_before = not_before;
      std::optional<ObjectEstimate> e;
      if (ros::service::waitForService("presensing/presense", ros::Duration(5.0)) &&
          ros::service::call("presensing/presense", srv))
        e = srv.response.estimate;
      return e;
    });
  }

  // The answer if it is in within wait_s of wall time, with the object's centre from tf
  // (presensing broadcast `object` before it answered, but on another connection: waited for in
  // wall time, as in lockstep this node holds the simulator and ROS time stands still).
  PresensePoll poll(double wait_s) {
    PresensePoll r;
    if (!presense_answer_.valid() || presense_answer_.wait_for(std::chrono::duration<double>(
                                         wait_s)) != std::future_status::ready)
      return r;
    const std::optional<ObjectEstimate> e = presense_answer_.get();
    r.status = PresensePoll::Status::kFailed;
    if (!e) {
      r.reason = "presensing/presense service unavailable";
      return r;
    }
    r.answer.found = e->found;
    r.answer.reason = e->reason;
    r.answer.label = e->label;
    r.answer.mass_kg = e->mass_kg;
    r.answer.height_m = e->size.z;
    r.status = PresensePoll::Status::kAnswered;
    if (!e->found)
      return r;
    const std::optional<geometry_msgs::TransformStamped> tf =
        lookupTransformWall(tf_, "world", "object", ros::Time(0), tf_timeout_s_, &r.reason);
    if (!tf) {
      r.status = PresensePoll::Status::kFailed;
      return r;
    }
    r.answer.center_w = toEigen(tf->transform.translation);
    return r;
  }

  void publish(const ros::Time& t, const MissionOutput& out) {
    // Stamped one odometry sample (10 ms) ahead: the receiver switches at that tick in every run.
    const ros::Time ahead(t.toSec() + 0.01);
    if (!params_.lockstep) {
      for (const auto& [which, on] : out.commanded)
        switch_pubs_[static_cast<int>(which)].publish(toSwitchCommandMsg(ahead, on, false));
    } else {
      for (int i = 0; i < 3; ++i)
        if (const std::optional<bool> on = mission_.switchState(static_cast<MissionSwitch>(i)))
          switch_pubs_[i].publish(toSwitchCommandMsg(ahead, *on, true));
    }
    last_sp_ = toSetpointMsg(out.reference, t);
    setpoint_pub_.publish(last_sp_);
    if (++ticks_ % 10 != 0)
      return;
    const MissionStatus st = toMissionStatusMsg(mission_.status());
    status_pub_.publish(st);
    if (text_pub_.getNumSubscribers() > 0)
      text_pub_.publish(textMarker("mission", "base_link", t, 0.6, phaseText(st)));
    geometry_msgs::PoseStamped ps;  // the flown trajectory, for rviz
    ps.header = last_sp_.header;
    ps.pose.position = toPointMsg(last_p_);
    ps.pose.orientation.w = 1.0;
    path_.header = last_sp_.header;
    path_.poses.push_back(ps);
    if (path_.poses.size() > 3000)
      path_.poses.erase(path_.poses.begin());
    path_pub_.publish(path_);
  }

  GraspMissionParams params_;
  GraspMission mission_;
  std::string prompt_;
  bool wait_for_start_ = false, started_ = false;
  double input_timeout_s_ = 1.0, tf_timeout_s_ = 5.0;
  LockstepAnswer answer_;
  std::future<std::optional<ObjectEstimate>> presense_answer_;
  ros::CallbackQueue input_queue_;
  StampedInput<MassEstimate> mass_;
  StampedInput<sensor_msgs::JointState> joints_;
  Eigen::Vector3d last_p_ = Eigen::Vector3d::Zero();
  std::uint64_t ticks_ = 0;
  TrajectorySetpoint last_sp_;
  nav_msgs::Path path_;
  tf2_ros::Buffer tf_;
  tf2_ros::TransformListener tf_listener_;
  ros::Publisher setpoint_pub_, status_pub_, path_pub_, text_pub_, switch_pubs_[3];
  ros::Subscriber odom_sub_, start_sub_;
};

}  // namespace
}  // namespace flyaware

FLYAWARE_NODE(flyaware::MissionNode, Mission, "mission", 1)
