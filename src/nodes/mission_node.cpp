// mission: the grasp mission's state machine (issue #7; the paper's Task 1 and Table III runs):
// take off, fly to the pre-sensing pose, pre-sense from ~prompt (presensing/presense), approach
// above the object, descend with the suction on until the inertia aggregator confirms the grasp
// (its DOB, not the simulator), lift, hover (~hover_s), transport to ~place_position, place,
// release, retreat and land. Every phase has a timeout; any failure aborts to a hover where the
// vehicle is, with the reason on mission/status. References are minimum-jerk segments published
// on flight/setpoint, one per odometry sample, stamped with it.
//
// Determinism (~lockstep, on in the simulator): the state machine steps on the odometry samples
// and reads the aggregator's MassEstimate of the previous sample (waited for), the flight
// controller waits for this node's setpoint, and the pre-sensing answer is taken exactly
// ~presense_wait_s of sim time after the request (the simulator is held there until it is in).
// The switches (suction, c_T calibration, attached) are SwitchCommands stamped a sample ahead;
// their state (off at first) goes out every sample announcing the next, so the simulator and the
// aggregator wait for one still on its way instead of stepping past it.
// So a run with the same seed gives the same result. Without ~lockstep (on the vehicle) the
// answer is taken as soon as it is in.
#include <geometry_msgs/PoseStamped.h>
#include <geometry_msgs/TransformStamped.h>
#include <nav_msgs/Odometry.h>
#include <nav_msgs/Path.h>
#include <ros/callback_queue.h>
#include <ros/ros.h>
#include <sensor_msgs/JointState.h>
#include <std_msgs/Bool.h>
#include <tf2_ros/transform_listener.h>

#include <Eigen/Geometry>
#include <chrono>
#include <deque>
#include <future>
#include <optional>

#include "flyaware/MassEstimate.h"
#include "flyaware/MissionStatus.h"
#include "flyaware/ObjectEstimate.h"
#include "flyaware/Presense.h"
#include "flyaware/SwitchCommand.h"
#include "flyaware/TrajectorySetpoint.h"
#include "flyaware/core/delta_kinematics.h"
#include "flyaware/core/min_jerk.h"
#include "flyaware/ros/log_throttle.h"
#include "flyaware/ros/params_ros.h"
#include "flyaware/ros/stamped_queue.h"
#include "flyaware/ros/tf_wait.h"

namespace flyaware {
namespace {

Eigen::Vector3d vec(const std::vector<double>& v, const Eigen::Vector3d& fallback) {
  return v.size() == 3 ? Eigen::Vector3d(v[0], v[1], v[2]) : fallback;
}

class Mission {
 public:
  Mission(ros::NodeHandle& nh, ros::NodeHandle& pnh, const PlatformParams& platform)
      : kinematics_(std::in_place, platform.delta), p_mb_(platform.p_mb_m), tf_listener_(tf_) {
    pnh.param("prompt", prompt_, prompt_);
    std::vector<double> v;
    pnh.getParam("presense_position", v);
    presense_p_ = vec(v, presense_p_);
    v.clear();
    pnh.getParam("place_position", v);
    place_p_ = vec(v, place_p_);
    pnh.param("takeoff_height_m", takeoff_h_, takeoff_h_);
    v.clear();
    pnh.getParam("grasp_offset_m", v);  // off-centre grasps for the CoM-offset experiments
    if (v.size() == 2)
      grasp_offset_ = Eigen::Vector3d(v[0], v[1], 0.0);
    pnh.param("cruise_speed_m_s", cruise_v_, cruise_v_);
    pnh.param("transport_speed_m_s", transport_v_, transport_v_);
    pnh.param("max_accel_m_s2", a_max_, a_max_);
    pnh.param("approach_clearance_m", clearance_, clearance_);
    pnh.param("descend_speed_m_s", descend_v_, descend_v_);
    pnh.param("press_depth_m", press_, press_);
    pnh.param("lift_height_m", lift_h_, lift_h_);
    pnh.param("lift_speed_m_s", lift_v_, lift_v_);
    // The touch: the table pushes back through the object (the DOB's external force turns up).
    pnh.param("touch_force_n", touch_force_n_, touch_force_n_);
    pnh.param("hover_s", hover_s_, hover_s_);
    pnh.param("transport", transport_, transport_);
    pnh.param("land", land_, land_);
    pnh.param("calibrate_thrust", calibrate_thrust_, calibrate_thrust_);
    pnh.param("settle_s", settle_s_, settle_s_);
    pnh.param("phase_timeout_s", phase_timeout_s_, phase_timeout_s_);
    pnh.param("lockstep", lockstep_, lockstep_);
    if (lockstep_) {
      // The switches go out (announced) from the first sample, off as their receivers start:
      // so even the first command that switches one is waited for (sendSwitches).
      suction_.on = false;
      calib_.on = false;
      attach_.on = false;
    }
    // Hold the first sample (no setpoint: in lockstep the simulator waits) until mission/start.
    pnh.param("wait_for_start", wait_for_start_, wait_for_start_);
    start_sub_ = nh.subscribe<std_msgs::Bool>(
        "mission/start", 1, [this](const std_msgs::BoolConstPtr& m) { started_ |= m->data; });
    pnh.param("presense_wait_s", presense_wait_s_, presense_wait_s_);
    pnh.param("presense_timeout_s", presense_timeout_s_, presense_timeout_s_);
    pnh.param("input_timeout_s", input_timeout_s_, input_timeout_s_);
    pnh.param("tf_timeout_s", tf_timeout_s_, tf_timeout_s_);
    if (!(cruise_v_ > 0.0 && transport_v_ > 0.0 && a_max_ > 0.0 && descend_v_ > 0.0 &&
          phase_timeout_s_ > 0.0 && hover_s_ >= 0.0 && presense_wait_s_ >= 0.0 &&
          presense_timeout_s_ > 0.0 && input_timeout_s_ > 0.0 && tf_timeout_s_ > 0.0)) {
      ROS_FATAL(
          "mission: speeds, max_accel_m_s2, phase_timeout_s, presense_timeout_s, "
          "input_timeout_s and tf_timeout_s must be positive, presense_wait_s not negative");
      ros::shutdown();
      return;
    }
    if (prompt_.empty()) {
      ROS_FATAL("mission: parameter '%s' (the object to pick up) is required",
                pnh.resolveName("prompt").c_str());
      ros::shutdown();
      return;
    }
    setpoint_pub_ = nh.advertise<TrajectorySetpoint>("flight/setpoint", 10);
    suction_.pub = nh.advertise<SwitchCommand>("gripper/suction_command", 50, true);
    status_pub_ = nh.advertise<MissionStatus>("mission/status", 100, true);
    calib_.pub =
        nh.advertise<SwitchCommand>("inertia_aggregator/calibrate_thrust_command", 50, true);
    attach_.pub = nh.advertise<SwitchCommand>("inertia_aggregator/attach_command", 50, true);
    path_pub_ = nh.advertise<nav_msgs::Path>("mission/path", 2, true);
    const auto nodelay = ros::TransportHints().tcpNoDelay();
    // The aggregator's estimates on a queue of their own, read by stamp (waited for in lockstep).
    ros::SubscribeOptions mo = ros::SubscribeOptions::create<MassEstimate>(
        "mass_estimate", 50, [this](const MassEstimateConstPtr& m) { mass_q_.push_back(*m); },
        ros::VoidPtr(), &input_queue_);
    mo.transport_hints = nodelay;
    mass_sub_ = nh.subscribe(mo);
    ros::SubscribeOptions jo = ros::SubscribeOptions::create<sensor_msgs::JointState>(
        "joint_states", 20,
        [this](const sensor_msgs::JointStateConstPtr& m) {
          joint_q_.push_back(*m);
          joint_watch_.saw(m->header.stamp);
          while (joint_q_.size() > 50)
            joint_q_.pop_front();
        },
        ros::VoidPtr(), &input_queue_);
    jo.transport_hints = nodelay;
    joint_sub_ = nh.subscribe(jo);
    odom_sub_ = nh.subscribe("mocap/odom", 20, &Mission::onOdom, this, nodelay);
  }

 private:
  // One step per odometry sample, on its stamp.
  void onOdom(const nav_msgs::Odometry& m) {
    const ros::Time t = m.header.stamp;
    if (have_odom_ && t <= last_odom_) {
      // A sample stepped already (the simulator repeats its first tick until every node is up):
      // the same setpoint again, the state untouched, so the number of repeats is no input.
      if (t == last_odom_ && last_sp_.header.stamp == t)
        setpoint_pub_.publish(last_sp_);
      return;
    }
    if (wait_for_start_ && !started_)
      return;
    if (lockstep_ && !have_odom_ && !jointsConnected(t))
      return;  // the first sample held: the simulator repeats its tick, joint state included
    readMassEstimates(t);
    readJoints(t);
    p_ = Eigen::Vector3d(m.pose.pose.position.x, m.pose.pose.position.y, m.pose.pose.position.z);
    const auto& q = m.pose.pose.orientation;
    q_ = Eigen::Quaterniond(q.w, q.x, q.y, q.z);
    now_ = t.toSec();
    last_odom_ = t;
    have_odom_ = true;
    step(t);
  }

  // The estimates stamped before t; in lockstep the one of the previous sample is waited for
  // (the aggregator answered it before the simulator moved on, so it is on its way).
  void readMassEstimates(const ros::Time& t) {
    input_queue_.callAvailable();
    const auto in = [&] {
      absorbBefore(mass_q_, t, &mass_);
      return mass_ && mass_->header.stamp >= last_odom_;
    };
    if (lockstep_ && have_odom_ && !serveUntil(input_queue_, input_timeout_s_, in))
      FLYAWARE_WARN_THROTTLE(1.0, "mission: no MassEstimate for t = %.3f s; using the latest",
                             last_odom_.toSec());
    absorbBefore(mass_q_, t, &mass_);
    if (mass_) {
      grasp_state_ = mass_->grasp_state;
      external_force_z_ = mass_->external_force_n.z;
    }
  }

  // The simulator's first tick, held until the joint-state connection is up and has delivered
  // (the tick's joint state, repeated with it), as the aggregator does (wait_for_inputs).
  // Answered before, the next sample waited for a joint state that the connection, still
  // connecting, had missed: the lockstep waited the input timeout out and the mission went on
  // without it, on a loaded machine only.
  bool jointsConnected(const ros::Time& t) {
    if (serveUntil(input_queue_, kFirstTickWaitS, [&] { return joint_watch_.any(); }))
      return true;
    ROS_INFO_ONCE("mission: first sample t = %.3f s: waiting for the joint states", t.toSec());
    return false;
  }

  // The joint states stamped before t; in lockstep all of them (they come on another connection
  // than the odometry, so may be read after it: see StreamWatch).
  void readJoints(const ros::Time& t) {
    input_queue_.callAvailable();
    const auto in = [&] { return joint_watch_.completeBefore(t); };
    if (lockstep_ && have_odom_ && !serveUntil(input_queue_, input_timeout_s_, in))
      FLYAWARE_WARN_THROTTLE(1.0, "mission: no joint state before t = %.3f s; using the latest",
                             t.toSec());
    absorbBefore(joint_q_, t, &joints_);
  }

  double now() const { return now_; }
  double inPhase() const { return now() - phase_start_; }

  void enter(const std::string& phase, const std::string& note = "") {
    phase_ = phase;
    phase_start_ = now();
    if (!note.empty())
      note_ = note;
    ROS_INFO("mission: %s%s%s (t = %.2f s)", phase.c_str(), note.empty() ? "" : ": ", note.c_str(),
             now());
    publishStatus();
  }

  // A segment from the current reference to `to`.
  void moveTo(const Eigen::Vector3d& to, double v_max) {
    seg_ = MinJerkSegment(ref_.p, to, v_max, a_max_);
    seg_start_ = now();
  }
  bool segmentDone() const { return now() - seg_start_ >= seg_.duration(); }
  bool arrived(double tol = 0.05) const { return segmentDone() && (p_ - seg_.end()).norm() < tol; }

  void abort(const std::string& why) {
    failed_ = true;
    seg_ = MinJerkSegment(p_, p_, 1.0, 1.0);  // hover where it is
    seg_start_ = now();
    enter("abort", why);
    ROS_ERROR("mission: aborted to hover: %s", why.c_str());
  }

  struct Switch {
    ros::Publisher pub;
    std::optional<bool> on;  // empty: not sent (without ~lockstep, until first commanded)
  };

  // Stamped one odometry sample (10 ms) ahead: the receiver switches at that tick in every run.
  SwitchCommand switchAhead(bool on, bool follows) const {
    SwitchCommand c;
    c.header.stamp = ros::Time(now() + 0.01);
    c.on = on;
    c.follows = follows;
    return c;
  }
  // A switch goes out when commanded; in lockstep its state goes out every sample from the first
  // (sendSwitches) announcing the next, so that the receiver waits for a command still on its
  // way rather than stepping past its stamp (SwitchStream).
  void command(Switch& s, bool on) {
    s.on = on;
    if (!lockstep_)
      s.pub.publish(switchAhead(on, false));
  }
  void sendSwitches() {
    if (!lockstep_)
      return;
    for (Switch* s : {&suction_, &calib_, &attach_})
      if (s->on)
        s->pub.publish(switchAhead(*s->on, true));
  }
  // Letting go also ends the "attached" the touch announced.
  void suction(bool on) {
    command(suction_, on);
    if (!on)
      command(attach_, false);
  }

  // End effector minus vehicle position in world (arm held still during the mission): the
  // forward kinematics (Eq. 2a) of the joint state of the previous sample, turned by this
  // sample's attitude; the same numbers in every run (tf would interpolate whatever samples its
  // buffer happens to hold).
  std::optional<Eigen::Vector3d> eeOffset() const {
    if (!joints_ || joints_->position.size() < 3)
      return std::nullopt;
    const Result<Eigen::Vector3d> p_m_e = kinematics_->forward(
        Eigen::Vector3d(joints_->position[0], joints_->position[1], joints_->position[2]));
    if (!p_m_e)
      return std::nullopt;
    return Eigen::Vector3d(q_ * (*p_m_e - p_mb_));  // ^B p_E (M and B axes are aligned)
  }

  // Asks presensing for the object in the first frame taken at or after now (its own thread:
  // the simulator goes on while it works).
  void requestPresense() {
    presense_request_t_ = now();
    const std::string prompt = prompt_;
    const ros::Time not_before(now());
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

  // In lockstep the answer is taken exactly presense_wait_s after the request: before that the
  // vehicle hovers; at that sample this node (so the simulator) waits until it is in.
  void pollPresense() {
    if (!presense_answer_.valid())
      return;
    const bool due = now() - presense_request_t_ >= presense_wait_s_;
    if (lockstep_ && !due)
      return;
    const auto wait = std::chrono::duration<double>(lockstep_ ? presense_timeout_s_ : 0.0);
    if (presense_answer_.wait_for(wait) != std::future_status::ready) {
      if (lockstep_ || now() - presense_request_t_ > presense_timeout_s_)
        abort("pre-sensing did not answer within " + std::to_string(presense_timeout_s_) + " s");
      return;
    }
    const std::optional<ObjectEstimate> e = presense_answer_.get();
    if (!e) {
      abort("presensing/presense service unavailable");
      return;
    }
    usePresense(*e);
  }

  void usePresense(const ObjectEstimate& e) {
    if (!e.found) {
      abort("pre-sensing found nothing: " + e.reason);
      return;
    }
    label_ = e.label;
    object_mass_ = e.mass_kg;
    // presensing broadcast `object` before it answered, but on another connection: wait for it
    // in wall time (in lockstep this node holds the simulator, so ROS time stands still).
    std::string tf_error;
    const std::optional<geometry_msgs::TransformStamped> t =
        lookupTransformWall(tf_, "world", "object", ros::Time(0), tf_timeout_s_, &tf_error);
    if (!t) {
      abort(tf_error);
      return;
    }
    object_top_ = Eigen::Vector3d(t->transform.translation.x, t->transform.translation.y,
                                  t->transform.translation.z + 0.5 * e.size.z) +
                  grasp_offset_;
    object_h_ = e.size.z;
    const std::optional<Eigen::Vector3d> off = eeOffset();
    if (!off) {
      abort("no end-effector position (no joint state, or its forward kinematics failed)");
      return;
    }
    ee_offset_ = *off;
    // The suction face sits 12 mm below O_E: the vehicle target puts it `clearance` above the top.
    const Eigen::Vector3d above =
        object_top_ - ee_offset_ + Eigen::Vector3d(0, 0, 0.012 + clearance_);
    moveTo(above, cruise_v_);
    enter("approach", label_ + ", " + std::to_string(object_mass_).substr(0, 5) + " kg");
  }

  void step(const ros::Time& stamp) {
    if (phase_ == "idle") {
      ref_.p = p_;
      seg_ = MinJerkSegment(p_, p_ + Eigen::Vector3d(0, 0, takeoff_h_), cruise_v_, a_max_);
      seg_start_ = now();
      enter("takeoff");
    }
    const double T = inPhase();
    if (phase_ != "done" && phase_ != "abort" && T > phase_timeout_s_ + seg_.duration()) {
      abort(phase_ + " timed out after " + std::to_string(T).substr(0, 5) + " s");
    } else if (phase_ == "takeoff" && arrived(0.1)) {
      moveTo(presense_p_, cruise_v_);
      // In-situ c_T calibration (paper Sec. III-B) while the vehicle hovers with nothing held;
      // the calibrator itself keeps to the hover windows.
      command(calib_, calibrate_thrust_);
      enter("goto_presense");
    } else if (phase_ == "goto_presense" && arrived(0.05) &&
               now() - seg_start_ > seg_.duration() + settle_s_) {
      enter("presense");
      // The c_T calibration of the unloaded hover ran on the way; freeze it before the grasp.
      command(calib_, false);
      requestPresense();
    } else if (phase_ == "presense") {
      pollPresense();
    } else if (phase_ == "approach" && arrived(0.03) &&
               now() - seg_start_ > seg_.duration() + 1.0) {
      suction(true);
      const Eigen::Vector3d down = object_top_ - ee_offset_ + Eigen::Vector3d(0, 0, 0.012 - press_);
      seg_ = MinJerkSegment(ref_.p, down, descend_v_, 0.5);
      seg_start_ = now();
      enter("descend");
    } else if (phase_ == "descend" && (external_force_z_ > touch_force_n_ ||
                                       (segmentDone() && inPhase() > seg_.duration() + 0.3))) {
      // Pressed onto the top with the suction on: lift slowly; the load shows once the object
      // leaves the table, and the aggregator's DOB confirms the grasp. Until then the aggregator
      // may stand the pre-sensed payload in for it (its ~prior_at_attach).
      command(attach_, true);
      moveTo(ref_.p + Eigen::Vector3d(0, 0, lift_h_), lift_v_);
      enter("grasp");
    } else if (phase_ == "grasp" && grasp_state_ == MassEstimate::GRASPED) {
      enter("lift");
    } else if (phase_ == "grasp" && segmentDone() && now() - seg_start_ > seg_.duration() + 1.0) {
      abort("no grasp: the DOB saw no load after lifting " + std::to_string(lift_h_).substr(0, 4) +
            " m");
    } else if (phase_ == "lift" && segmentDone()) {
      enter("hover");
    } else if (phase_ == "hover" && T >= hover_s_) {
      if (!transport_) {
        enter("done", "holding the object in hover");
      } else {
        const Eigen::Vector3d above_place =
            place_p_ - ee_offset_ + Eigen::Vector3d(0, 0, 0.012 + object_h_ + clearance_ + 0.1);
        moveTo(Eigen::Vector3d(above_place.x(), above_place.y(),
                               std::max(above_place.z(), ref_.p.z())),
               transport_v_);
        enter("transport");
      }
    } else if (phase_ == "transport" && arrived(0.1) &&
               now() - seg_start_ > seg_.duration() + 1.0) {
      moveTo(place_p_ - ee_offset_ + Eigen::Vector3d(0, 0, 0.012 + object_h_ + 0.01), 0.2);
      enter("place");
    } else if (phase_ == "place" && segmentDone() && now() - seg_start_ > seg_.duration() + 0.5) {
      suction(false);
      enter("release");
    } else if (phase_ == "release" && grasp_state_ == MassEstimate::FREE) {
      moveTo(ref_.p + Eigen::Vector3d(0, 0, 0.3), 0.3);
      enter("retreat");
    } else if (phase_ == "retreat" && segmentDone()) {
      if (land_) {
        // Back off the table, then down to the floor (the legs touch at a base height of 0.22 m).
        seg_ = MinJerkSegment(ref_.p, ref_.p - Eigen::Vector3d(1.5, 0.0, 0.0), cruise_v_, a_max_);
        seg_start_ = now();
        enter("land");
      } else {
        enter("done", "placed");
      }
    } else if (phase_ == "land" && segmentDone() && ref_.p.z() > 0.3) {
      moveTo(Eigen::Vector3d(ref_.p.x(), ref_.p.y(), 0.25), 0.4);
    } else if (phase_ == "land" && segmentDone()) {
      suction(false);
      enter("done", "placed and landed");
    }
    const FlatSample s = seg_.at(now() - seg_start_);
    ref_ = s;
    TrajectorySetpoint sp;
    sp.header.stamp = stamp;
    sp.header.frame_id = "world";
    sp.position_m.x = s.p.x();
    sp.position_m.y = s.p.y();
    sp.position_m.z = s.p.z();
    sp.velocity_m_s.x = s.v.x();
    sp.velocity_m_s.y = s.v.y();
    sp.velocity_m_s.z = s.v.z();
    sp.acceleration_m_s2.x = s.a.x();
    sp.acceleration_m_s2.y = s.a.y();
    sp.acceleration_m_s2.z = s.a.z();
    sp.jerk_m_s3.x = s.j.x();
    sp.jerk_m_s3.y = s.j.y();
    sp.jerk_m_s3.z = s.j.z();
    sendSwitches();
    setpoint_pub_.publish(sp);
    last_sp_ = sp;
    if (++ticks_ % 10 == 0) {
      publishStatus();
      // The flown trajectory, for rviz.
      geometry_msgs::PoseStamped ps;
      ps.header = sp.header;
      ps.pose.position.x = p_.x();
      ps.pose.position.y = p_.y();
      ps.pose.position.z = p_.z();
      ps.pose.orientation.w = 1.0;
      path_.header = sp.header;
      path_.poses.push_back(ps);
      if (path_.poses.size() > 3000)
        path_.poses.erase(path_.poses.begin());
      path_pub_.publish(path_);
    }
  }

  void publishStatus() {
    MissionStatus st;
    st.header.stamp = ros::Time(now());
    st.phase = phase_;
    st.phase_time_s = inPhase();
    st.failed = failed_;
    st.reason = note_;
    st.object_label = label_;
    st.object_mass_kg = object_mass_;
    status_pub_.publish(st);
  }

  std::string prompt_, phase_ = "idle", note_, label_;
  Eigen::Vector3d presense_p_{1.97, 0.0, 1.61}, place_p_{8.0, 0.0, 0.75};
  double takeoff_h_ = 1.0, cruise_v_ = 1.0, transport_v_ = 4.0, a_max_ = 3.0, clearance_ = 0.12,
         descend_v_ = 0.1, press_ = 0.01, lift_v_ = 0.3, touch_force_n_ = 0.5,
         external_force_z_ = 0.0, lift_h_ = 0.3, hover_s_ = 3.0, settle_s_ = 2.0,
         phase_timeout_s_ = 20.0;
  bool transport_ = true, land_ = true, failed_ = false, calibrate_thrust_ = true,
       lockstep_ = false;
  bool wait_for_start_ = false, started_ = false, have_odom_ = false;
  double presense_wait_s_ = 0.5, presense_timeout_s_ = 10.0, input_timeout_s_ = 1.0,
         tf_timeout_s_ = 5.0;
  double now_ = 0.0, presense_request_t_ = 0.0;
  ros::Time last_odom_;
  std::future<std::optional<ObjectEstimate>> presense_answer_;
  ros::CallbackQueue input_queue_;
  std::deque<MassEstimate> mass_q_;
  std::optional<MassEstimate> mass_;
  Eigen::Vector3d p_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d object_top_ = Eigen::Vector3d::Zero(), ee_offset_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d grasp_offset_ = Eigen::Vector3d::Zero();
  double object_h_ = 0.0, object_mass_ = 0.0;
  std::uint8_t grasp_state_ = MassEstimate::FREE;
  FlatSample ref_;
  MinJerkSegment seg_;
  double seg_start_ = 0.0, phase_start_ = 0.0;
  std::uint64_t ticks_ = 0;
  std::optional<DeltaKinematics> kinematics_;
  Eigen::Vector3d p_mb_;
  tf2_ros::Buffer tf_;
  tf2_ros::TransformListener tf_listener_;
  ros::Publisher setpoint_pub_, status_pub_, path_pub_;
  Switch suction_, calib_, attach_;
  nav_msgs::Path path_;
  ros::Subscriber odom_sub_, mass_sub_, start_sub_, joint_sub_;
  Eigen::Quaterniond q_ = Eigen::Quaterniond::Identity();
  std::deque<sensor_msgs::JointState> joint_q_;
  std::optional<sensor_msgs::JointState> joints_;
  StreamWatch joint_watch_;
  TrajectorySetpoint last_sp_;
};

}  // namespace
}  // namespace flyaware

int main(int argc, char** argv) {
  ros::init(argc, argv, "mission");
  ros::NodeHandle nh, pnh("~");
  auto platform = flyaware::loadPlatformFromRos(pnh);
  if (!platform) {
    ROS_FATAL("mission: %s", platform.error().message.c_str());
    return 1;
  }
  flyaware::Mission m(nh, pnh, platform->params);
  ros::spin();
  return 0;
}
