// inertia_aggregator: the post-grasp estimator (PostGraspEstimator, paper Sec. III-B, III-C) on
// ROS. On every odometry sample (100 Hz) it gives the estimator the IMU, ESC and joint samples
// stamped before it and publishes MassEstimate and SystemInertia (Eq. 6-8, K_k of Eq. 14)
// stamped with that sample's time. With ~wait_for_inputs (the simulator's lockstep) it waits for
// all of them to have arrived, so runs are repeatable, and it leaves the first sample unanswered
// until each of the three streams has delivered one (the simulator repeats its first tick).
// The prior comes from ~prior_* parameters or the latest ObjectEstimate on object_estimate.
#include <nav_msgs/Odometry.h>
#include <ros/callback_queue.h>
#include <ros/ros.h>
#include <sensor_msgs/Imu.h>
#include <sensor_msgs/JointState.h>
#include <std_msgs/Bool.h>

#include <map>
#include <optional>

#include "flyaware/MotorCommand.h"
#include "flyaware/MotorSpeeds.h"
#include "flyaware/ObjectEstimate.h"
#include "flyaware/SwitchCommand.h"
#include "flyaware/core/post_grasp_estimator.h"
#include "flyaware/ros/conversions.h"
#include "flyaware/ros/lockstep.h"
#include "flyaware/ros/log_throttle.h"
#include "flyaware/ros/message_conversions.h"
#include "flyaware/ros/node_nodelet.h"
#include "flyaware/ros/params_ros.h"
#include "flyaware/ros/stamped_switch.h"

namespace flyaware {
namespace {

class Aggregator {
 public:
  Aggregator(ros::NodeHandle& nh, ros::NodeHandle& pnh)
      : platform_(orConfigError(loadPlatformFromRos(pnh)).params),
        estimator_(platform_, orConfigError(loadPostGraspFromRos(pnh)),
                   orConfigError(loadControlFromRos(pnh, platform_)).mixer),
        params_(loadAggregatorRosParams(pnh)) {
    if (const auto prior = orConfigError(loadPayloadPriorFromRos(pnh, platform_.suction_depth_m)))
      estimator_.setPrior(*prior);
    calibrate_.set(params_.calibrate_thrust, ros::Time());
    mass_pub_ = nh.advertise<MassEstimate>("mass_estimate", 20);
    inertia_pub_ = nh.advertise<SystemInertia>("system_inertia", 20);
    marker_pub_ = nh.advertise<visualization_msgs::Marker>("system_inertia/com_marker", 5);
    text_pub_ = nh.advertise<visualization_msgs::Marker>("system_inertia/text_marker", 5);
    // In-situ c_T calibration runs only while on: by ~calibrate_thrust, or by the mission on
    // ~calibrate_thrust (std_msgs/Bool) or stamped on ~calibrate_thrust_command.
    calibrate_sub_ = pnh.subscribe<std_msgs::Bool>(
        "calibrate_thrust", 2,
        [this](const std_msgs::BoolConstPtr& m) { calibrate_.set(m->data, answer_.last()); });
    calibrate_cmd_sub_ = subscribeSwitch(nh, pnh, "calibrate_thrust_command", &calibrate_);
    attach_cmd_sub_ = subscribeSwitch(nh, pnh, "attach_command", &attach_);
    // The sensor streams on a queue of their own, read when an odometry sample is answered.
    imu_.subscribe(nh, "imu/data_raw", 50, &input_queue_);
    esc_.subscribe(nh, "esc/rotor_speeds", 50, &input_queue_);
    joints_.subscribe(nh, "joint_states", 20, &input_queue_);
    // The commands sent, for the speed governor and the rotor speeds when the ESC is lost.
    commands_ = estimator_.params().governor.enabled || estimator_.params().esc_fallback;
    if (commands_)
      motors_.subscribe(nh, "motor_command", 50, &input_queue_);
    // The simulator's fault injection says which samples it withheld: not waited for.
    withheld_sub_ =
        subscribeWithheld(nh, &input_queue_, {{"imu", &imu_.watch}, {"esc", &esc_.watch}});
    // ~prior_delay_s > 0: the estimate is taken that long after its frame's stamp, not on arrival
    // (the mission takes it presense_wait_s after its request: the same sample in every run).
    object_sub_ =
        nh.subscribe<ObjectEstimate>("object_estimate", 2, [this](const ObjectEstimateConstPtr& o) {
          const ros::Time at = o->header.stamp + ros::Duration(params_.prior_delay_s);
          if (params_.prior_delay_s > 0.0 && at > answer_.last()) {
            pending_objects_.emplace(at, *o);
            return;
          }
          if (params_.prior_delay_s > 0.0)
            ROS_WARN(
                "inertia_aggregator: ObjectEstimate due at t = %.3f s came in late "
                "(t = %.3f s); taken now",
                at.toSec(), answer_.last().toSec());
          onObject(*o);
        });
    odom_sub_ = nh.subscribe("mocap/odom", 20, &Aggregator::onOdom, this,
                             ros::TransportHints().tcpNoDelay());
  }

 private:
  ros::Subscriber subscribeSwitch(ros::NodeHandle& nh, ros::NodeHandle& pnh,
                                  const std::string& topic, StampedSwitch* sw) {
    return subscribeSwitchCommands(nh, pnh.resolveName(topic), &input_queue_, sw,
                                   [this] { return answer_.last(); });
  }

  // The sensor samples that came in; with ~wait_for_inputs, once all of those stamped before t
  // have. The first sample waits until the three streams are connected and have delivered (the
  // tick's samples, repeated with it). False: leave the sample unanswered.
  bool readInputs(const ros::Time& t) {
    input_queue_.callAvailable();
    if (!params_.wait_for_inputs)
      return true;
    if (!answer_.any()) {
      const auto connected = [&] {
        return imu_.watch.any() && esc_.watch.any() && joints_.watch.any();
      };
      if (serveUntil(input_queue_, kFirstTickWaitS, connected))
        return true;
      ROS_INFO_ONCE(
          "inertia_aggregator: first sample t = %.3f s: waiting for the IMU, ESC and "
          "joint streams",
          t.toSec());
      return false;
    }
    const auto switches_known = [&] {
      return calibrate_.stream().knownAt(t) && attach_.stream().knownAt(t);
    };
    const auto complete = [&] {
      return imu_.watch.completeBefore(t) && esc_.watch.completeBefore(t) &&
             joints_.watch.completeBefore(t) && switches_known() &&
             (!commands_ || motors_.watch.completeBefore(t));
    };
    if (!serveUntil(input_queue_, params_.input_timeout_s, complete)) {
      FLYAWARE_WARN_THROTTLE(
          1.0,
          "inertia_aggregator: IMU, ESC or joint samples before t = %.3f s "
          "missing%s; using the latest",
          t.toSec(), switches_known() ? "" : " (or an announced calibrate or attach command)");
      calibrate_.stream().giveUp();  // their sender stopped: not waited for until it announces
      attach_.stream().giveUp();
    }
    return true;
  }

  void onObject(const ObjectEstimate& o) {
    estimator_.takeObjectEstimate(o.found, o.mass_kg, o.mass_stddev_kg, matrixOf(o.inertia_kg_m2),
                                  o.size.z);
  }

  void onOdom(const nav_msgs::Odometry& odom) {
    const ros::Time t = odom.header.stamp;
    if (answer_.repeated(t, [this] {
          if (last_inertia_) {
            mass_pub_.publish(last_mass_);
            inertia_pub_.publish(*last_inertia_);
          }
        }))
      return;
    if (!readInputs(t))
      return;
    calibrate_.applyDue(t);
    attach_.applyDue(t);
    estimator_.setAttached(attach_.on(), toNs(attach_.since()));
    estimator_.setCalibrating(calibrate_.on());
    applyDue(pending_objects_, t, [this](const ObjectEstimate& o) { onObject(o); });
    imu_.eachBefore(t, [this](const sensor_msgs::Imu& m) {  // each through the anti-aliasing filter
      filtered_imu_ = estimator_.prefilterImu(toImuSample(m));
    });
    if (commands_) {  // the commands sent, then the speeds they gave, in stamp order
      motors_.eachBefore(t, [&](const MotorCommand& m) {
        if (const auto w = fourSpeeds(m.speed_rad_s))
          estimator_.governorCommand(toNs(m.header.stamp), *w);
      });
      esc_.eachBefore(t, [&](const MotorSpeeds& m) {
        if (const auto w = fourSpeeds(m.speed_rad_s))
          estimator_.governorTelemetry(toNs(m.header.stamp), *w);
      });
      motors_.absorbBefore(t);
    }
    imu_.absorbBefore(t);
    esc_.absorbBefore(t);
    joints_.absorbBefore(t);
    std::optional<EscSample> esc;
    if (const auto& m = esc_.latest)
      esc = toEscSample(*m);
    std::optional<JointSample> joints;
    if (const auto& m = joints_.latest)
      joints = toJointSample(*m);
    const PostGraspOutput out = estimator_.step(toOdometrySample(odom), filtered_imu_, esc, joints);
    if (out.attach_dropped)
      ROS_WARN(
          "inertia_aggregator: attached at t = %.3f s but no load within %.1f s; the "
          "pre-sensed payload is dropped until the grasp is confirmed",
          attach_.since().toSec(), estimator_.params().attach_timeout_s);
    if (out.rotor_speeds_modelled)
      FLYAWARE_WARN_THROTTLE(1.0,
                             "inertia_aggregator: ESC telemetry lost; rotor speeds from the "
                             "commands sent");
    if (!out.inputs_valid && out.no_input_yet)
      ROS_INFO_ONCE("inertia_aggregator: no IMU or ESC sample yet; holding the estimate");
    else if (!out.inputs_valid)
      FLYAWARE_WARN_THROTTLE(1.0,
                             "inertia_aggregator: missing or invalid input; holding the estimate");
    answer_.answered(t);
    publish(t, out);
  }

  void publish(const ros::Time& t, const PostGraspOutput& out) {
    last_mass_ = toMassEstimateMsg(out, t);
    mass_pub_.publish(last_mass_);
    if (!out.system_error.empty()) {
      FLYAWARE_WARN_THROTTLE(1.0, "inertia_aggregator: %s; holding the last SystemInertia",
                             out.system_error.c_str());
      if (last_inertia_) {
        last_inertia_->header.stamp = t;
        inertia_pub_.publish(*last_inertia_);
      }
      return;
    }
    last_inertia_ = toSystemInertiaMsg(*out.system, t);
    inertia_pub_.publish(*last_inertia_);
    if (marker_pub_.getNumSubscribers() > 0)
      marker_pub_.publish(comMarker(*last_inertia_, out.system->loaded));
    if (text_pub_.getNumSubscribers() > 0 && ++text_ticks_ % 20 == 0)  // 50 Hz of text is plenty
      text_pub_.publish(textMarker("gain", "base_link", t, 0.45, gainText(*last_inertia_)));
  }

  PlatformParams platform_;
  PostGraspEstimator estimator_;
  StampedSwitch calibrate_, attach_;
  LockstepAnswer answer_;
  AggregatorRosParams params_;
  std::multimap<ros::Time, ObjectEstimate> pending_objects_;
  ros::CallbackQueue input_queue_;
  StampedInput<sensor_msgs::Imu> imu_;
  std::optional<ImuSample> filtered_imu_;  // the latest IMU sample, accelerometer low-passed
  StampedInput<MotorCommand> motors_;      // read with the speed governor or the ESC fallback on
  bool commands_ = false;
  StampedInput<MotorSpeeds> esc_;
  StampedInput<sensor_msgs::JointState> joints_;
  MassEstimate last_mass_;
  std::optional<SystemInertia> last_inertia_;
  ros::Publisher mass_pub_, inertia_pub_, marker_pub_, text_pub_;
  std::uint64_t text_ticks_ = 0;
  ros::Subscriber object_sub_, odom_sub_, calibrate_sub_, calibrate_cmd_sub_, attach_cmd_sub_,
      withheld_sub_;
};

}  // namespace
}  // namespace flyaware

FLYAWARE_NODE(flyaware::Aggregator, InertiaAggregator, "inertia_aggregator", 1)
