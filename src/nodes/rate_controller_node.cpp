// rate_controller: attitude and angular-rate loops with the mixer, answering each IMU sample with
// a MotorCommand stamped with its time (lockstep). ~mode selects the PX4 baseline, L1 or DOB
// augmentation, or IAGS (K_k from SystemInertia, Eq. 11 and 14).
//
// Determinism: odometry and SystemInertia are used only once stamped before the IMU sample being
// answered (they arrived a lockstep round trip ago); the attitude target computed from that
// odometry is waited for. So every run with the same seed sees the same data.
//
// Sensor faults (SensorFailsafe): an IMU sample that is non-finite or stuck is refused; a tick
// without a valid IMU sample (announced on sim/withheld by the simulator's fault injection, or,
// on the vehicle, an odometry sample while the IMU is silent) is answered on the motion
// capture's body rates; stale or lost odometry is dead-reckoned, then held, then descended on.
// rate_controller/status names what is lost (`failsafe`).
#include <nav_msgs/Odometry.h>
#include <ros/callback_queue.h>
#include <ros/ros.h>
#include <sensor_msgs/Imu.h>

#include <algorithm>
#include <deque>

#include "flyaware/AttitudeTarget.h"
#include "flyaware/MotorCommand.h"
#include "flyaware/RateControllerStatus.h"
#include "flyaware/SimWithheld.h"
#include "flyaware/SystemInertia.h"
#include "flyaware/config/control_yaml.h"
#include "flyaware/core/sensor_failsafe.h"
#include "flyaware/core/speed_governor.h"
#include "flyaware/ros/conversions.h"
#include "flyaware/ros/log_throttle.h"
#include "flyaware/ros/node_nodelet.h"
#include "flyaware/ros/params_ros.h"
#include "flyaware/ros/stamped_queue.h"

namespace flyaware {
namespace {

class RateNode {
 public:
  RateNode(ros::NodeHandle& nh, ros::NodeHandle& pnh)
      : RateNode(nh, pnh, orConfigError(loadPlatformFromRos(pnh)).params) {}
  RateNode(ros::NodeHandle& nh, ros::NodeHandle& pnh, const PlatformParams& platform)
      : RateNode(nh, pnh, platform, orConfigError(loadControlFromRos(pnh, platform))) {}
  RateNode(ros::NodeHandle& nh, ros::NodeHandle& pnh, const PlatformParams& platform,
           const ControlParams& c)
      : platform_(platform),
        c_(c),
        loop_(c.mode, platform.inertia_kg_m2, c.attitude, c.rate, c.mixer, c.l1, c.dob),
        failsafe_(orConfigError(loadSensorFailsafeFromRos(pnh))) {
    ROS_INFO("rate_controller: mode %s, iags_form %s", rateModeName(c.mode),
             iagsFormName(c.rate.iags_form));
    pnh.param("target_timeout_s", target_timeout_s_, 1.0);
    std::string inertia_topic = "system_inertia";
    pnh.param("inertia_topic", inertia_topic, inertia_topic);
    pnh.param("wait_for_inertia", wait_for_inertia_, false);
    motor_pub_ = nh.advertise<MotorCommand>("motor_command", 10);
    status_pub_ = nh.advertise<RateControllerStatus>("rate_controller/status", 10);
    const auto nodelay = ros::TransportHints().tcpNoDelay();
    odom_sub_ = nh.subscribe<nav_msgs::Odometry>(
        "mocap/odom", 20, [this](const nav_msgs::OdometryConstPtr& m) { onOdom(*m); }, {}, nodelay);
    withheld_sub_ = nh.subscribe<SimWithheld>(
        "sim/withheld", 20, [this](const SimWithheldConstPtr& m) { onWithheld(*m); }, {}, nodelay);
    // SystemInertia arrives on the same private queue as the attitude targets: with
    // ~wait_for_inertia the one computed from the odometry in use is waited for, like the target.
    ros::SubscribeOptions inertia_opts = ros::SubscribeOptions::create<SystemInertia>(
        inertia_topic, 20, [this](const SystemInertiaConstPtr& m) { inertia_q_.push_back(*m); },
        ros::VoidPtr(), &target_queue_);
    inertia_opts.transport_hints = nodelay;
    inertia_sub_ = nh.subscribe(inertia_opts);
    ros::SubscribeOptions opts = ros::SubscribeOptions::create<AttitudeTarget>(
        "flight/attitude_target", 20,
        [this](const AttitudeTargetConstPtr& m) { target_q_.push_back(*m); }, ros::VoidPtr(),
        &target_queue_);
    opts.transport_hints = nodelay;
    target_sub_ = nh.subscribe(opts);
    imu_sub_ = nh.subscribe("imu/data_raw", 20, &RateNode::onImu, this, nodelay);
  }

 private:
  void onImu(const sensor_msgs::Imu& imu) {
    const ros::Time t = imu.header.stamp;
    if (answeredAlready(t))
      return;
    if (!failsafe_.imu(t.toSec(), toEigen(imu.angular_velocity), toEigen(imu.linear_acceleration)))
      FLYAWARE_WARN_THROTTLE(
          1.0, "rate_controller: IMU sample t = %.3f s refused (non-finite or stuck)", t.toSec());
    answer(t);
  }

  // A tick whose IMU sample the simulator withheld (fault injection): answered without it.
  void onWithheld(const SimWithheld& m) {
    if (std::find(m.streams.begin(), m.streams.end(), "imu") != m.streams.end())
      answer(m.header.stamp);
  }

  // On the vehicle, an IMU gone silent leaves no tick to answer: the odometry is one.
  void onOdom(const nav_msgs::Odometry& m) {
    odom_q_.push_back(m);
    if (have_answered_ && m.header.stamp > last_t_ && failsafe_.at(m.header.stamp.toSec()).imu_lost)
      answer(m.header.stamp);
  }

  // A sample answered already (the simulator repeats its first tick until every node is up):
  // the same answer again, the state untouched, so the number of repeats is no input.
  bool answeredAlready(const ros::Time& t) {
    if (!have_answered_ || t > last_t_)
      return false;
    if (t == last_t_)
      motor_pub_.publish(last_cmd_);
    return true;
  }

  void answer(const ros::Time& t) {
    if (answeredAlready(t))
      return;
    // The first tick may use odometry stamped at it (the simulator holds tick 0 until answered).
    if (absorbBefore(odom_q_, t, &odom_, !have_answered_)) {
      have_odom_ = true;
      failsafe_.odometry({odom_.header.stamp.toSec(), toEigen(odom_.pose.pose.position),
                          toEigen(odom_.pose.pose.orientation) * toEigen(odom_.twist.twist.linear),
                          toEigen(odom_.pose.pose.orientation),
                          toEigen(odom_.twist.twist.angular)});
    }
    if (!have_odom_)
      return;  // nothing to fly on yet: do not answer (lockstep holds)
    // The attitude target of the latest odometry used: wait for it.
    const ros::Time expected = odom_.header.stamp;
    const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(target_timeout_s_);
    const ros::WallTime first_answer_deadline =
        ros::WallTime::now() + ros::WallDuration(kFirstTickWaitS);
    while (ros::ok()) {
      have_target_ |= absorbBefore(target_q_, expected, &target_, true);
      have_inertia_ |=
          absorbBefore(inertia_q_, wait_for_inertia_ ? expected : t, &inertia_, wait_for_inertia_);
      const bool target_ok = have_target_ && target_.header.stamp >= expected;
      const bool inertia_ok =
          !wait_for_inertia_ || (have_inertia_ && inertia_.header.stamp >= expected);
      if (target_ok && inertia_ok)
        break;
      // Before the first answer the flight loop or the aggregator is not up: leave the tick
      // unanswered (lockstep repeats it) rather than wait here and fall behind the repeats, or
      // answer it without an input that every later run would have.
      if (!have_answered_ && ros::WallTime::now() > first_answer_deadline)
        return;
      if (ros::WallTime::now() > deadline) {
        FLYAWARE_WARN_THROTTLE(1.0, "rate_controller: no %s for t = %.3f s; using the latest",
                               target_ok ? "SystemInertia" : "attitude target", expected.toSec());
        break;
      }
      target_queue_.callAvailable(ros::WallDuration(0.0005));
    }
    if (!have_target_)
      return;
    const SensorFailsafe::Inputs in = failsafe_.at(t.toSec());
    // Without the IMU the loop runs once per odometry sample, on its body rates; the ticks
    // between hold the last command.
    const bool run = SensorFailsafe::loopRuns(in);
    const double dt = have_answered_ ? (t - last_loop_t_).toSec() : 0.002;
    last_t_ = t;
    RateControllerStatus st;
    st.header.stamp = t;
    st.mode = rateModeName(c_.mode);
    st.failsafe = SensorFailsafe::describe(in);
    st.odom_latency_s = in.odom_latency_s;
    if (!st.failsafe.empty())
      FLYAWARE_WARN_THROTTLE(1.0, "rate_controller: %s", st.failsafe.c_str());
    if (!run) {
      if (!have_answered_)
        return;
      last_cmd_.header.stamp = t;
      motor_pub_.publish(last_cmd_);
      st.holding = true;
      st.K_k_diag = last_kk_;
      status_pub_.publish(st);
      return;
    }
    if (in.imu_lost)
      failsafe_.usedMocap();
    last_loop_t_ = t;
    Eigen::Vector3d kk = Eigen::Vector3d::Ones();
    if (schedulesInertia(c_.mode) && !inertia_.header.stamp.isZero()) {
      kk = toEigen(inertia_.K_k_diag);
    }
    ThrustAttitude commanded;  // with the position loop's feed-forward rates (zero unless enabled)
    commanded.q_des = toEigen(target_.orientation);
    commanded.thrust_n = target_.thrust_n;
    commanded.rate_ff = toEigen(target_.body_rate);
    const double mass = inertia_.header.stamp.isZero() ? platform_.mass_kg : inertia_.mass_kg;
    const ThrustAttitude goal = failsafe_.loopTarget(t.toSec(), in, commanded, mass, dt);
    const bool landed = goal.thrust_n < 0.3 * platform_.mass_kg * 9.81;
    const RateLoopOutput r = loop_.update(in.attitude, goal.q_des, goal.thrust_n, in.rates_rad_s,
                                          kk, dt, landed, Eigen::Vector3d::Zero(), goal.rate_ff);
    const MixerOutput& out = r.mixer;
    const Eigen::Vector3d& tau = r.torque_demand_nm;
    MotorCommand cmd;
    cmd.header.stamp = t;
    // The speed governor's scale (the aggregator's, 1 without one): each rotor commanded what
    // it needs to reach the mixer's speed.
    std::array<double, 4> scale;
    std::copy(inertia_.rotor_speed_scale.begin(), inertia_.rotor_speed_scale.end(), scale.begin());
    const std::array<double, 4> speed = SpeedGovernor::apply(
        out.speed_rad_s, scale, c_.mixer.min_speed_rad_s, c_.mixer.max_speed_rad_s);
    cmd.speed_rad_s.assign(speed.begin(), speed.end());
    motor_pub_.publish(boost::make_shared<MotorCommand>(cmd));  // (zero-copy within a manager)
    last_cmd_ = cmd;
    have_answered_ = true;

    st.torque_nm = toVector3Msg(tau);
    st.K_k_diag = last_kk_ = toVector3Msg(kk);
    st.rate_setpoint_rad_s = toVector3Msg(r.rate_sp_rad_s);
    st.rate_rad_s = toVector3Msg(in.rates_rad_s);
    st.saturated =
        (out.saturated_positive + out.saturated_negative).sum() > 0 || out.thrust_saturated;
    st.holding = r.holding;
    st.invalid_inputs = loop_.rate().status().invalid_inputs;
    status_pub_.publish(st);
    if (st.holding)
      FLYAWARE_WARN_THROTTLE(1.0, "rate_controller: invalid input, holding the last good output");
  }

  PlatformParams platform_;
  ControlParams c_;
  RateLoop loop_;
  SensorFailsafe failsafe_;
  geometry_msgs::Vector3 last_kk_;
  ros::Time last_loop_t_;
  double target_timeout_s_ = 1.0;
  std::deque<nav_msgs::Odometry> odom_q_;
  std::deque<SystemInertia> inertia_q_;
  std::deque<AttitudeTarget> target_q_;
  nav_msgs::Odometry odom_;
  SystemInertia inertia_;
  AttitudeTarget target_;
  MotorCommand last_cmd_;
  bool have_answered_ = false, have_target_ = false, have_odom_ = false, have_inertia_ = false;
  bool wait_for_inertia_ = false;
  ros::Time last_t_;
  ros::CallbackQueue target_queue_;
  ros::Publisher motor_pub_, status_pub_;
  ros::Subscriber odom_sub_, inertia_sub_, target_sub_, imu_sub_, withheld_sub_;
};

}  // namespace
}  // namespace flyaware

FLYAWARE_NODE(flyaware::RateNode, RateController, "rate_controller", 1)
