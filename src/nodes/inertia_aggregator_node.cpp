// inertia_aggregator: post-grasp adaptation and the system inertia (paper Sec. III-B, III-C).
// On every odometry sample (100 Hz) it runs the DOB external force, grasp/release detection and
// the DOBm mass observer (Eq. 4, started from the object prior, MoI scaled by Eq. 5), then
// publishes MassEstimate and SystemInertia (Eq. 6-8, K_k of Eq. 14) stamped with that sample's
// time. It uses IMU, ESC and joint data stamped before the sample; with ~wait_for_inputs (the
// simulator's lockstep) it waits for all of them to have arrived, so runs are repeatable, and it
// leaves the first sample unanswered until each of the three streams has delivered one (the
// simulator repeats its first tick, so none of their later samples can be missed).
// The prior comes from ~prior_* parameters or the latest ObjectEstimate on object_estimate.
#include <nav_msgs/Odometry.h>
#include <ros/callback_queue.h>
#include <ros/ros.h>
#include <sensor_msgs/Imu.h>
#include <sensor_msgs/JointState.h>
#include <std_msgs/Bool.h>
#include <visualization_msgs/Marker.h>

#include <algorithm>
#include <cmath>
#include <deque>
#include <map>
#include <optional>

#include "flyaware/MassEstimate.h"
#include "flyaware/MotorSpeeds.h"
#include "flyaware/ObjectEstimate.h"
#include "flyaware/SwitchCommand.h"
#include "flyaware/SystemInertia.h"
#include "flyaware/core/inertia_model.h"
#include "flyaware/core/mixer.h"
#include "flyaware/core/post_grasp.h"
#include "flyaware/ros/log_throttle.h"
#include "flyaware/ros/params_ros.h"
#include "flyaware/ros/stamped_queue.h"

namespace flyaware {
namespace {

class Aggregator {
 public:
  Aggregator(ros::NodeHandle& nh, ros::NodeHandle& pnh, const PlatformParams& platform)
      : platform_(platform), model_(platform) {
    ExternalForceParams fp;
    fp.mass_kg = platform.mass_kg;
    pnh.param("thrust_coefficient", fp.thrust_coefficient, fp.thrust_coefficient);
    dob_ = ExternalForceObserver(fp);
    GraspDetectorParams gp;
    pnh.param("grasp_threshold_n", gp.grasp_threshold_n, gp.grasp_threshold_n);
    pnh.param("release_threshold_n", gp.release_threshold_n, gp.release_threshold_n);
    pnh.param("grasp_hold_s", gp.hold_time_s, gp.hold_time_s);
    grasp_ = GraspDetector(gp);
    MassObserverParams mp;
    mp.mass_kg = platform.mass_kg;
    pnh.param("dobm_gain", mp.gain, mp.gain);  // c of Eq. (4)
    mass_obs_ = MassObserver(mp);
    // Beyond the paper (on by default): fuse the prior and the DOB by their variances.
    pnh.param("fuse_prior", fuse_prior_, true);
    // Table IV's ablation: without adaptation the pre-sensed prior is kept ("Pre only"); without
    // the object estimate there is no prior ("DOBm only", "Baseline").
    pnh.param("adapt_mass", adapt_mass_, adapt_mass_);
    pnh.param("use_object_estimate", use_object_estimate_, use_object_estimate_);
    pnh.param("no_prior_depth_m", no_prior_depth_m_, no_prior_depth_m_);
    if (!(no_prior_depth_m_ > 0.0 && no_prior_depth_m_ < 1.0)) {
      ROS_FATAL("inertia_aggregator: ~no_prior_depth_m must be in (0, 1) m");
      ros::shutdown();
    }
    MassFusionParams fup;
    fup.mass_kg = platform.mass_kg;
    pnh.param("fusion_process_noise_kg2_s", fup.process_noise_kg2_s, fup.process_noise_kg2_s);
    pnh.param("fusion_hold_arm_speed_rad_s", fup.hold_arm_speed_rad_s, fup.hold_arm_speed_rad_s);
    pnh.param("fusion_hold_settle_s", fup.hold_settle_s, fup.hold_settle_s);
    if (const std::string e = fup.validate(); !e.empty()) {
      ROS_FATAL(
          "inertia_aggregator: ~fusion_process_noise_kg2_s, ~fusion_hold_arm_speed_rad_s or "
          "~fusion_hold_settle_s: %s (%g, %g, %g)",
          e.c_str(), fup.process_noise_kg2_s, fup.hold_arm_speed_rad_s, fup.hold_settle_s);
      ros::shutdown();
    }
    fusion_ = MassFusion(fup);
    // Beyond the paper: the object's lateral CoM offset from the residual rotor torque.
    pnh.param("estimate_com_offset", estimate_com_offset_, estimate_com_offset_);
    Result<ControlParams> control = loadControlFromRos(pnh);
    if (!control) {
      ROS_FATAL("inertia_aggregator: %s", control.error().message.c_str());
      ros::shutdown();
    } else {
      mixer_.emplace(control->mixer);
    }
    pnh.param("unload_on_release", unload_on_release_, true);
    pnh.param("stale_after_s", stale_after_s_, 0.05);
    // In-situ c_T calibration needs a hover with nothing held: it runs only while enabled, by
    // ~calibrate_thrust or by the mission on ~calibrate_thrust (std_msgs/Bool) before the approach.
    pnh.param("calibrate_thrust", calibrate_.on, false);
    calibrate_sub_ = pnh.subscribe<std_msgs::Bool>(
        "calibrate_thrust", 2,
        [this](const std_msgs::BoolConstPtr& m) { calibrate_.on = m->data; });
    // The same stamped: switched at the first sample at or after its stamp (repeatable runs), on
    // the input queue, so that with ~wait_for_inputs one its sender announced is waited for.
    calibrate_cmd_sub_ = subscribeSwitch(nh, pnh, "calibrate_thrust_command", &calibrate_);
    // ~prior_at_attach: from the mission's stamped "attached" (suction on, pressed onto the
    // object) until the DOB confirms the grasp, the system carries the pre-sensed payload, so the
    // position loop holds the object's weight as it lifts instead of sagging under it for the
    // grasp detector's 0.5 s. Dropped again if no load shows within ~attach_timeout_s.
    pnh.param("prior_at_attach", prior_at_attach_, false);
    pnh.param("attach_timeout_s", attach_timeout_s_, 1.0);
    attach_cmd_sub_ = subscribeSwitch(nh, pnh, "attach_command", &attach_);
    // ~unload_at_let_go: once the mission has let go (its "attached" switched off), a load that
    // falls below the release threshold leaves the system at once, not after the detector's
    // 0.5 s persistence (in which the position loop would carry the weight of an object already
    // on the table: a light box's release lifted the vehicle by 10 cm). The detector's state,
    // which the mission waits on, is unchanged; a load that comes back is counted again.
    pnh.param("unload_at_let_go", unload_at_let_go_, false);
    ThrustCalibrationParams cp;
    cp.mass_kg = platform.mass_kg;
    calibrator_.emplace(cp, fp.thrust_coefficient);
    readPrior(pnh);
    pnh.param("wait_for_inputs", wait_for_inputs_, false);
    pnh.param("input_timeout_s", input_timeout_s_, 1.0);
    if (!(input_timeout_s_ > 0.0)) {
      ROS_FATAL("inertia_aggregator: ~input_timeout_s must be positive");
      ros::shutdown();
    }
    const auto nodelay = ros::TransportHints().tcpNoDelay();
    mass_pub_ = nh.advertise<MassEstimate>("mass_estimate", 20);
    inertia_pub_ = nh.advertise<SystemInertia>("system_inertia", 20);
    marker_pub_ = nh.advertise<visualization_msgs::Marker>("system_inertia/com_marker", 5);
    // The sensor streams on a queue of their own, read when an odometry sample is answered (and
    // waited for there with ~wait_for_inputs).
    imu_sub_ = subscribeInput<sensor_msgs::Imu>(nh, "imu/data_raw", 50, &imu_q_, &imu_watch_);
    esc_sub_ = subscribeInput<MotorSpeeds>(nh, "esc/rotor_speeds", 50, &esc_q_, &esc_watch_);
    joint_sub_ =
        subscribeInput<sensor_msgs::JointState>(nh, "joint_states", 20, &joint_q_, &joint_watch_);
    // ~prior_delay_s > 0: the estimate is taken that long after its frame's stamp, not on arrival
    // (the mission takes it presense_wait_s after its request: the same sample in every run).
    pnh.param("prior_delay_s", prior_delay_s_, 0.0);
    object_sub_ =
        nh.subscribe<ObjectEstimate>("object_estimate", 2, [this](const ObjectEstimateConstPtr& o) {
          const ros::Time at = o->header.stamp + ros::Duration(prior_delay_s_);
          if (prior_delay_s_ <= 0.0 || at <= last_t_) {
            if (prior_delay_s_ > 0.0)
              ROS_WARN(
                  "inertia_aggregator: ObjectEstimate due at t = %.3f s came in late "
                  "(t = %.3f s); taken now",
                  at.toSec(), last_t_.toSec());
            onObject(*o);
          } else {
            pending_objects_.emplace(at, *o);
          }
        });
    odom_sub_ = nh.subscribe("mocap/odom", 20, &Aggregator::onOdom, this, nodelay);
  }

 private:
  // A stamped switch (SwitchCommand) on the input queue: due commands are applied by applyDue at
  // the first sample at or after their stamp; one that comes after it is applied at once.
  struct StampedSwitch {
    std::string name;
    SwitchStream stream;
    std::map<ros::Time, bool> pending;
    bool on = false;
    ros::Time since;  // when it last switched on
    void set(bool value, const ros::Time& t) {
      if (value && !on)
        since = t;
      on = value;
    }
    void applyDue(const ros::Time& t) {
      flyaware::applyDue(pending, t, [&](bool v) { set(v, t); });
    }
  };
  ros::Subscriber subscribeSwitch(ros::NodeHandle& nh, ros::NodeHandle& pnh,
                                  const std::string& topic, StampedSwitch* sw) {
    sw->name = topic;
    ros::SubscribeOptions o = ros::SubscribeOptions::create<SwitchCommand>(
        pnh.resolveName(topic), 50,
        [this, sw](const SwitchCommandConstPtr& m) {
          sw->stream.saw(m->header.stamp, m->follows);
          if (m->header.stamp.isZero() || m->header.stamp <= last_t_) {
            // Late is a stall only if it switches something (the stream repeats the state).
            if (!m->header.stamp.isZero() && m->on != sw->on)
              ROS_WARN(
                  "inertia_aggregator: %s for t = %.3f s came in late (t = %.3f s); switched now",
                  sw->name.c_str(), m->header.stamp.toSec(), last_t_.toSec());
            sw->set(m->on, last_t_);
          } else {
            sw->pending[m->header.stamp] = m->on;
          }
        },
        ros::VoidPtr(), &input_queue_);
    return nh.subscribe(o);
  }

  template <typename Msg>
  ros::Subscriber subscribeInput(ros::NodeHandle& nh, const std::string& topic, int queue,
                                 std::deque<Msg>* q, StreamWatch* watch) {
    ros::SubscribeOptions o = ros::SubscribeOptions::create<Msg>(
        topic, queue,
        [q, watch](const boost::shared_ptr<const Msg>& m) {
          q->push_back(*m);
          watch->saw(m->header.stamp);
        },
        ros::VoidPtr(), &input_queue_);
    o.transport_hints = ros::TransportHints().tcpNoDelay();
    return nh.subscribe(o);
  }

  // The sensor samples that came in; with ~wait_for_inputs, once all of those stamped before t
  // have (nothing comes before the first odometry sample, the simulator's first tick). False:
  // leave the sample unanswered.
  bool readInputs(const ros::Time& t) {
    input_queue_.callAvailable();
    if (!wait_for_inputs_)
      return true;
    if (!have_odom_) {
      // The simulator's first tick, held until this node answers it: wait until the IMU, ESC
      // and joint connections are up and have delivered (the tick's samples, repeated with it).
      // Answered before, the lockstep could go on while one of them was still connecting, and
      // the first samples after the tick would be lost to this run and not to another.
      const auto connected = [&] {
        return imu_watch_.any() && esc_watch_.any() && joint_watch_.any();
      };
      if (serveUntil(input_queue_, kFirstTickWaitS, connected))
        return true;
      ROS_INFO_ONCE(
          "inertia_aggregator: first sample t = %.3f s: waiting for the IMU, ESC and "
          "joint streams",
          t.toSec());
      return false;
    }
    const auto complete = [&] {
      return imu_watch_.completeBefore(t) && esc_watch_.completeBefore(t) &&
             joint_watch_.completeBefore(t) && calibrate_.stream.knownAt(t) &&
             attach_.stream.knownAt(t);
    };
    if (!serveUntil(input_queue_, input_timeout_s_, complete)) {
      FLYAWARE_WARN_THROTTLE(1.0,
                             "inertia_aggregator: IMU, ESC or joint samples before t = %.3f s "
                             "missing%s; using the latest",
                             t.toSec(),
                             calibrate_.stream.knownAt(t) && attach_.stream.knownAt(t)
                                 ? ""
                                 : " (or an announced calibrate or attach command)");
      calibrate_.stream.giveUp();  // their sender stopped: not waited for until it announces
      attach_.stream.giveUp();
    }
    return true;
  }

  void readPrior(ros::NodeHandle& pnh) {
    double m = 0.0;
    if (!pnh.getParam("prior_mass_kg", m) || !(m > 0.0))
      return;
    std::vector<double> size{0.1, 0.1, 0.1}, p_eo;
    pnh.param("prior_size_m", size, size);
    std::string shape = "box";
    pnh.param("prior_shape", shape, shape);
    Result<ShapeClass> sc = parseShape(shape);
    if (size.size() != 3 || !sc) {
      ROS_FATAL(
          "inertia_aggregator: ~prior_size_m must be [l, w, h] and ~prior_shape "
          "box|cylinder|sphere");
      ros::shutdown();
      return;
    }
    const Eigen::Vector3d lwh(size[0], size[1], size[2]);
    Result<ShapeFactors> f = analyticShapeFactors(*sc, lwh);
    Result<ObjectPrior> prior =
        f ? objectPrior(lwh, m / (f->beta * lwh.prod()), f->beta, f->alpha) : f.error();
    if (!prior) {
      ROS_FATAL("inertia_aggregator: bad prior: %s", prior.error().message.c_str());
      ros::shutdown();
      return;
    }
    prior_mass_ = prior->mass_kg;
    prior_inertia_ = prior->inertia_kg_m2;
    prior_stddev_ = 0.25 * prior_mass_;
    pnh.param("prior_mass_stddev_kg", prior_stddev_, prior_stddev_);
    // The object hangs below the suction cup: its centre half its height below the cup face.
    p_eo_ = Eigen::Vector3d(0.0, 0.0, -(0.012 + 0.5 * lwh.z()));
    if (pnh.getParam("prior_p_eo_m", p_eo) && p_eo.size() == 3)
      p_eo_ = Eigen::Vector3d(p_eo[0], p_eo[1], p_eo[2]);
    have_prior_ = true;
  }

  void onObject(const ObjectEstimate& o) {
    if (!use_object_estimate_ || !o.found || !(o.mass_kg > 0.0))
      return;
    prior_mass_ = o.mass_kg;
    prior_stddev_ = o.mass_stddev_kg > 0.0 ? o.mass_stddev_kg : 0.25 * o.mass_kg;
    for (int i = 0; i < 9; ++i)
      prior_inertia_(i / 3, i % 3) = o.inertia_kg_m2[i];
    p_eo_ = Eigen::Vector3d(0.0, 0.0, -(0.012 + 0.5 * o.size.z));
    have_prior_ = true;
  }

  void onOdom(const nav_msgs::Odometry& odom) {
    const ros::Time t = odom.header.stamp;
    if (have_odom_ && t <= last_t_) {
      // A sample answered already (the simulator repeats its first tick until every node is
      // up): the same answer again, the state untouched, so the number of repeats is no input.
      if (t == last_t_ && have_last_) {
        mass_pub_.publish(last_mass_);
        inertia_pub_.publish(last_);
      }
      return;
    }
    if (!readInputs(t))
      return;
    calibrate_.applyDue(t);
    attach_.applyDue(t);
    applyDue(pending_objects_, t, [this](const ObjectEstimate& o) { onObject(o); });
    absorbBefore(imu_q_, t, &imu_);
    absorbBefore(esc_q_, t, &esc_);
    absorbBefore(joint_q_, t, &joints_);
    // Stale inputs (older than ~stale_after_s) are refused like invalid ones: the estimate holds.
    bool inputs_valid = imu_ && esc_ && esc_->speed_rad_s.size() == 4 &&
                        (t - imu_->header.stamp).toSec() < stale_after_s_ &&
                        (t - esc_->header.stamp).toSec() < stale_after_s_;
    if (inputs_valid) {
      ThrustSample s;
      s.time_s = t.toSec();
      const auto& a = imu_->linear_acceleration;
      s.specific_force_b = Eigen::Vector3d(a.x, a.y, a.z);
      const auto& q = odom.pose.pose.orientation;
      s.R_wb = Eigen::Quaterniond(q.w, q.x, q.y, q.z).toRotationMatrix();
      for (int i = 0; i < 4; ++i)
        s.rotor_speed_rad_s[i] = esc_->speed_rad_s[i];
      if (joints_)  // (a non-finite speed stays non-finite: the fusion takes it as moving)
        for (std::size_t i = 0; i < std::min<std::size_t>(3, joints_->velocity.size()); ++i)
          if (!(std::fabs(joints_->velocity[i]) <= s.arm_speed_rad_s))
            s.arm_speed_rad_s = std::fabs(joints_->velocity[i]);
      const double dt = last_t_.isZero() ? 0.0 : (t - last_t_).toSec();
      const Eigen::Vector3d a_w = s.R_wb * s.specific_force_b - Eigen::Vector3d(0.0, 0.0, 9.81);
      // In-situ c_T while hovering with nothing held (paper Sec. III-B); the DOB then uses it.
      if (calibrate_.on && grasp_.state() == GraspState::kFree && dt > 0.0) {
        const auto& tw = odom.twist.twist.linear;
        const Eigen::Vector3d v_w = s.R_wb * Eigen::Vector3d(tw.x, tw.y, tw.z);
        if (calibrator_->update(s, v_w, a_w, dt))
          dob_.setThrustCoefficient(calibrator_->thrustCoefficient());
      }
      inputs_valid = dob_.update(s);
      const auto& gyro = imu_->angular_velocity;
      const Eigen::Vector3d omega(gyro.x, gyro.y, gyro.z);
      const GraspState before = grasp_.state();
      const GraspState now = grasp_.update(s.time_s, dob_.force());
      const Eigen::Vector3d tau =
          mixer_ ? Eigen::Vector3d(mixer_->wrench(s.rotor_speed_rad_s).tail<3>())
                 : Eigen::Vector3d::Zero();
      if (now == GraspState::kFree && dt > 0.0)
        com_.updateUnloaded(tau, s.R_wb, omega, a_w, dt);
      // A new grasp (from contact; a release that did not persist goes back to kGrasped from
      // kReleasing and keeps what the observers learned).
      if (before == GraspState::kContact && now == GraspState::kGrasped) {
        const double start = have_prior_ ? prior_mass_ : -dob_.force().z() / 9.81;
        mass_obs_.reset(start);  // Eq. (4) from the prior
        // With a prior the load has shown since the detector's persistence began (the position
        // loop carried the pre-sensed payload from the touch: the object left the table 0.19 s
        // after contact in every Pre + DOBm trial), so the ramp counts from then. Without one the
        // vehicle sags under the unknown load and lifts it only after the confirmation (0.75 to
        // 0.87 s after contact in the DOBm-only trials): the ramp counts from the confirmation.
        fusion_.reset(start, have_prior_ ? prior_stddev_ : 0.5 * std::max(start, 0.05),
                      have_prior_ ? s.time_s - grasp_.graspTime() : 0.0);
        com_.startLoaded();
        adapt_start_ = s.time_s;
      } else if (now == GraspState::kGrasped && dt > 0.0) {
        // (The confirming sample itself publishes the pre-sensed system: stage GRASPED, prior.)
        inputs_valid &= mass_obs_.update(s, dob_.thrustCoefficient(), dt);
        fusion_.update(s, dob_.thrustCoefficient(), dt);  // false in free fall: it holds
        com_.updateLoaded(tau, s.R_wb, omega, a_w, objectMass(), dt);
      }
      if (now == GraspState::kFree && before != GraspState::kFree && unload_on_release_)
        adapt_start_ = -1.0;
    }
    if (!inputs_valid) {
      if (!imu_ && !esc_)  // starting up: nothing has come yet
        ROS_INFO_ONCE("inertia_aggregator: no IMU or ESC sample yet; holding the estimate");
      else
        FLYAWARE_WARN_THROTTLE(
            1.0, "inertia_aggregator: missing or invalid input; holding the estimate");
    }
    last_t_ = t;
    have_odom_ = true;
    publish(t, inputs_valid);
  }

  // ~prior_at_attach: attached (the mission's command) with a pre-sensed prior, the grasp not
  // confirmed yet, and a load showing (or the command recent): the prior stands for the payload.
  bool attachedUnconfirmed(const ros::Time& t, bool holding) {
    if (!prior_at_attach_ || !attach_.on || !have_prior_ || holding) {
      attach_dropped_ = false;
      return false;
    }
    if (attach_dropped_)
      return false;
    if (grasp_.state() == GraspState::kFree && (t - attach_.since).toSec() > attach_timeout_s_) {
      ROS_WARN(
          "inertia_aggregator: attached at t = %.3f s but no load within %.1f s; the "
          "pre-sensed payload is dropped until the grasp is confirmed",
          attach_.since.toSec(), attach_timeout_s_);
      attach_dropped_ = true;
      return false;
    }
    return true;
  }

  double objectMass() const {
    if (!adapt_mass_ && have_prior_)
      return prior_mass_;
    return fuse_prior_ ? fusion_.mass() : mass_obs_.mass();
  }

  void publish(const ros::Time& t, bool inputs_valid) {
    const GraspState g = grasp_.state();
    const bool holding = g == GraspState::kGrasped || g == GraspState::kReleasing;
    const bool tentative = attachedUnconfirmed(t, holding);
    // (attach_.since is set once the mission has attached at all: off after that is a let-go.)
    const bool let_go =
        unload_at_let_go_ && g == GraspState::kReleasing && !attach_.on && !attach_.since.isZero();
    const bool loaded = holding && !let_go;
    MassEstimate me;
    me.header.stamp = t;
    me.header.frame_id = "world";
    me.grasp_state = holding
                         ? MassEstimate::GRASPED
                         : (g == GraspState::kContact ? MassEstimate::CONTACT : MassEstimate::FREE);
    me.mass_kg = loaded ? objectMass() : 0.0;
    me.external_force_n.x = dob_.force().x();
    me.external_force_n.y = dob_.force().y();
    me.external_force_n.z = dob_.force().z();
    me.thrust_coefficient = dob_.thrustCoefficient();
    me.converged = loaded && t.toSec() - adapt_start_ > 5.0 * platform_.mass_kg / 10.0;
    me.inputs_valid = inputs_valid;
    mass_pub_.publish(me);
    last_mass_ = me;

    Eigen::Vector3d theta = Eigen::Vector3d::Constant(0.5);
    if (joints_ && joints_->position.size() >= 3)
      theta = Eigen::Vector3d(joints_->position[0], joints_->position[1], joints_->position[2]);
    std::optional<Payload> payload;
    // Without a prior (Table IV "DOBm only") the DOBm mass still counts, as a uniform cube of
    // side 2 ~no_prior_depth_m (no shape is known) centred that far below the cup face.
    if (tentative || (loaded && objectMass() > 1e-3 && (have_prior_ || adapt_mass_))) {
      Payload p;
      p.mass_kg = tentative ? prior_mass_ : objectMass();
      const double side = 2.0 * no_prior_depth_m_;
      p.inertia_kg_m2 =
          have_prior_
              ? scaleInertiaToMass(prior_inertia_, prior_mass_, p.mass_kg).value()  // Eq. (5)
              : Eigen::Matrix3d(Eigen::Matrix3d::Identity() * p.mass_kg * side * side / 6.0);
      p.p_eo_m = have_prior_ ? p_eo_ : Eigen::Vector3d(0.0, 0.0, -(0.012 + no_prior_depth_m_));
      if (estimate_com_offset_ && com_.significant() && last_p_m_e_) {
        // ^E p_O across the body: ^B r of the CoM less ^B p_E (E, M and B axes are aligned).
        const Eigen::Vector3d p_b_e = *last_p_m_e_ - platform_.p_mb_m;
        p.p_eo_m.x() = com_.offset().x() - p_b_e.x();
        p.p_eo_m.y() = com_.offset().y() - p_b_e.y();
      }
      payload = p;
    }
    Result<InertiaModel::Update> u = model_.update(theta, payload);
    if (!u) {
      FLYAWARE_WARN_THROTTLE(1.0, "inertia_aggregator: %s; holding the last SystemInertia",
                             u.error().message.c_str());
      if (have_last_) {
        last_.header.stamp = t;
        inertia_pub_.publish(last_);
      }
      return;
    }
    last_p_m_e_ = u->system.p_m_e_m;
    SystemInertia si;
    si.header.stamp = t;
    si.header.frame_id = "base_link";
    si.stage = loaded ? (me.converged ? SystemInertia::ADAPTED : SystemInertia::GRASPED)
                      : (have_prior_ ? SystemInertia::PRESENSED : SystemInertia::UNLOADED);
    si.mass_kg = u->system.mass_kg;
    si.com_m.x = u->system.com_m_m.x();
    si.com_m.y = u->system.com_m_m.y();
    si.com_m.z = u->system.com_m_m.z();
    for (int i = 0; i < 9; ++i) {
      si.inertia_kg_m2[i] = u->system.inertia_kg_m2(i / 3, i % 3);
      si.K_k[i] = u->gain.K_k(i / 3, i % 3);
    }
    si.K_k_diag.x = u->gain.diag.x();
    si.K_k_diag.y = u->gain.diag.y();
    si.K_k_diag.z = u->gain.diag.z();
    si.clamped = u->gain.clamped;
    si.object_mass_kg = payload ? payload->mass_kg : 0.0;
    inertia_pub_.publish(si);
    last_ = si;
    if (marker_pub_.getNumSubscribers() > 0) {
      visualization_msgs::Marker mk;  // the system CoM c_t, for rviz
      mk.header.stamp = t;
      mk.header.frame_id = "manipulator";
      mk.ns = "system_com";
      mk.type = visualization_msgs::Marker::SPHERE;
      mk.action = visualization_msgs::Marker::ADD;
      mk.pose.position = si.com_m;
      mk.pose.orientation.w = 1.0;
      mk.scale.x = mk.scale.y = mk.scale.z = 0.03;
      mk.color.r = loaded ? 1.0f : 0.2f;
      mk.color.g = loaded ? 0.3f : 0.8f;
      mk.color.b = 0.2f;
      mk.color.a = 0.9f;
      marker_pub_.publish(mk);
    }
    have_last_ = true;
  }

  PlatformParams platform_;
  InertiaModel model_;
  ExternalForceObserver dob_;
  GraspDetector grasp_;
  MassObserver mass_obs_;
  MassFusion fusion_;
  ComOffsetEstimator com_;
  bool estimate_com_offset_ = true;
  std::optional<Mixer> mixer_;
  std::optional<Eigen::Vector3d> last_p_m_e_;
  bool fuse_prior_ = true, adapt_mass_ = true, use_object_estimate_ = true;
  double prior_stddev_ = 0.0;
  bool unload_on_release_ = true, have_prior_ = false, have_last_ = false;
  std::optional<ThrustCalibrator> calibrator_;
  double prior_mass_ = 0.0, adapt_start_ = -1.0, stale_after_s_ = 0.05;
  Eigen::Matrix3d prior_inertia_ = Eigen::Matrix3d::Zero();
  Eigen::Vector3d p_eo_ = Eigen::Vector3d::Zero();
  double no_prior_depth_m_ = 0.05;
  std::deque<sensor_msgs::Imu> imu_q_;
  std::deque<MotorSpeeds> esc_q_;
  std::deque<sensor_msgs::JointState> joint_q_;
  std::optional<sensor_msgs::Imu> imu_;
  std::optional<MotorSpeeds> esc_;
  std::optional<sensor_msgs::JointState> joints_;
  StreamWatch imu_watch_, esc_watch_, joint_watch_;
  ros::CallbackQueue input_queue_;
  bool wait_for_inputs_ = false, have_odom_ = false;
  double input_timeout_s_ = 1.0;
  ros::Time last_t_;
  SystemInertia last_;
  MassEstimate last_mass_;
  ros::Publisher mass_pub_, inertia_pub_, marker_pub_;
  ros::Subscriber imu_sub_, esc_sub_, joint_sub_, object_sub_, odom_sub_, calibrate_sub_,
      calibrate_cmd_sub_, attach_cmd_sub_;
  StampedSwitch calibrate_, attach_;
  bool prior_at_attach_ = false, attach_dropped_ = false, unload_at_let_go_ = false;
  double attach_timeout_s_ = 1.0;
  std::multimap<ros::Time, ObjectEstimate> pending_objects_;
  double prior_delay_s_ = 0.0;
};

}  // namespace
}  // namespace flyaware

int main(int argc, char** argv) {
  ros::init(argc, argv, "inertia_aggregator");
  ros::NodeHandle nh, pnh("~");
  auto platform = flyaware::loadPlatformFromRos(pnh);
  if (!platform) {
    ROS_FATAL("inertia_aggregator: %s", platform.error().message.c_str());
    return 1;
  }
  flyaware::Aggregator node(nh, pnh, platform->params);
  ros::spin();
  return 0;
}
