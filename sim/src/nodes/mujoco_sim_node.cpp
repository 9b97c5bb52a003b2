// mujoco_sim: the thin ROS node around flyaware::sim::Simulator. Publishes /clock, the sensors
// under their real drivers' names and ground truth (evaluation only); takes motor, servo and
// suction commands. Lockstep (default): tick k's sensors go out, then the simulator waits for
// the MotorCommand stamped with tick k's time before it advances, as PX4 SITL does (and, while
// the mission announces its stamped suction commands, until the one due at tick k is known).
#include <geometry_msgs/PoseStamped.h>
#include <nav_msgs/Odometry.h>
#include <ros/ros.h>
#include <rosgraph_msgs/Clock.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <sensor_msgs/Imu.h>
#include <sensor_msgs/JointState.h>
#include <std_msgs/Bool.h>
#include <tf2_ros/transform_broadcaster.h>

#include <ros/callback_queue.h>

#include <chrono>
#include <condition_variable>
#include <cstring>
#include <map>
#include <mutex>
#include <thread>

#include "flyaware/MotorCommand.h"
#include "flyaware/MotorSpeeds.h"
#include "flyaware/ServoCommand.h"
#include "flyaware/SimStatus.h"
#include "flyaware/SwitchCommand.h"
#include "flyaware/SystemInertia.h"
#include "flyaware/core/inertia_model.h"
#include "flyaware/ros/log_throttle.h"
#include "flyaware/ros/params_ros.h"
#include "flyaware/ros/stamped_queue.h"
#include "flyaware/sim/sim_config_yaml.h"
#include "flyaware/sim/simulator.h"

namespace flyaware::sim {
namespace {

void toMsg(const Eigen::Vector3d& v, geometry_msgs::Vector3& m) {
  m.x = v.x();
  m.y = v.y();
  m.z = v.z();
}
void toMsg(const Eigen::Vector3d& v, geometry_msgs::Point& m) {
  m.x = v.x();
  m.y = v.y();
  m.z = v.z();
}
void toMsg(const Eigen::Quaterniond& q, geometry_msgs::Quaternion& m) {
  m.w = q.w();
  m.x = q.x();
  m.y = q.y();
  m.z = q.z();
}
template <typename Array>
void toMsg(const Eigen::Matrix3d& M, Array& a) {
  for (int i = 0; i < 9; ++i)
    a[i] = M(i / 3, i % 3);
}

class SimNode {
 public:
  SimNode(ros::NodeHandle& nh, ros::NodeHandle& pnh, std::unique_ptr<Simulator> sim,
          const PlatformParams& platform, bool lockstep, double rate_factor)
      : nh_(nh),
        sim_(std::move(sim)),
        platform_(platform),
        lockstep_(lockstep),
        rate_factor_(rate_factor) {
    pnh.param("lockstep_timeout_s", lockstep_timeout_s_, 2.0);
    pnh.param("max_sim_time_s", max_sim_time_s_, 0.0);
    pnh.param("lockstep_servo", lockstep_servo_, false);
    clock_pub_ = nh.advertise<rosgraph_msgs::Clock>("/clock", 10);
    imu_pub_ = nh.advertise<sensor_msgs::Imu>("imu/data_raw", 50);
    esc_pub_ = nh.advertise<MotorSpeeds>("esc/rotor_speeds", 50);
    joint_pub_ = nh.advertise<sensor_msgs::JointState>("joint_states", 20);
    mocap_pub_ = nh.advertise<nav_msgs::Odometry>("mocap/odom", 20);
    color_pub_ = nh.advertise<sensor_msgs::Image>("camera/color/image_raw", 2);
    color_info_pub_ = nh.advertise<sensor_msgs::CameraInfo>("camera/color/camera_info", 2);
    depth_pub_ = nh.advertise<sensor_msgs::Image>("camera/aligned_depth_to_color/image_raw", 2);
    depth_info_pub_ =
        nh.advertise<sensor_msgs::CameraInfo>("camera/aligned_depth_to_color/camera_info", 2);
    gt_odom_pub_ = nh.advertise<nav_msgs::Odometry>("ground_truth/odom", 20);
    gt_inertia_pub_ = nh.advertise<SystemInertia>("ground_truth/system_inertia", 20);
    gt_object_pub_ = nh.advertise<geometry_msgs::PoseStamped>("ground_truth/object_pose", 20);
    status_pub_ = nh.advertise<SimStatus>("sim/status", 20);
    motor_sub_ = nh.subscribe("motor_command", 10, &SimNode::onMotor, this,
                              ros::TransportHints().tcpNoDelay());
    servo_sub_ = nh.subscribe("arm/servo_command", 10, &SimNode::onServo, this);
    suction_sub_ = nh.subscribe("gripper/suction", 10, &SimNode::onSuction, this);
    suction_cmd_sub_ =
        nh.subscribe("gripper/suction_command", 50, &SimNode::onSuctionCommand, this);
    // Render on a thread of its own while physics and the lockstep round trips go on.
    if (sim_->renderBackend() != "none" && sim_->releaseRenderContext()) {
      render_thread_ = std::thread(&SimNode::renderLoop, this);
    } else if (sim_->renderBackend() != "none") {
      sim_->acquireRenderContext();
    }
  }

  ~SimNode() {
    {
      std::lock_guard<std::mutex> lock(render_mutex_);
      stop_ = true;
    }
    render_cv_.notify_all();
    if (render_thread_.joinable())
      render_thread_.join();
  }

  /// Runs until shutdown (or max_sim_time_s of sim time).
  void run() {
    const auto wall_start = std::chrono::steady_clock::now();
    while (ros::ok() && (max_sim_time_s_ <= 0.0 || sim_->time() < max_sim_time_s_)) {
      publishTick();
      if (lockstep_) {
        waitForCommand();
        waitForSwitches();
      } else {
        ros::spinOnce();
        if (rate_factor_ > 0.0) {
          const auto due = wall_start + std::chrono::duration<double>(sim_->time() / rate_factor_);
          std::this_thread::sleep_until(due);
        }
      }
      applyDueSuction();
      sim_->stepTick();
      rtf_ =
          sim_->time() /
          std::max(
              1e-9,
              std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count());
    }
  }

 private:
  void onMotor(const MotorCommand& msg) {
    if (msg.speed_rad_s.size() != 4 ||
        !sim_->setMotorCommand(
            {msg.speed_rad_s[0], msg.speed_rad_s[1], msg.speed_rad_s[2], msg.speed_rad_s[3]})) {
      FLYAWARE_WARN_THROTTLE(
          1.0, "mujoco_sim: refused a motor command (need 4 finite speeds); holding the last");
    }
    last_command_stamp_ = msg.header.stamp;
    have_command_ = true;
  }
  void onServo(const ServoCommand& msg) {
    const Eigen::Vector3d th(msg.position_rad[0], msg.position_rad[1], msg.position_rad[2]);
    const Eigen::Vector3d v(msg.velocity_rad_s[0], msg.velocity_rad_s[1], msg.velocity_rad_s[2]);
    if (!sim_->setServoCommand(th, v))
      FLYAWARE_WARN_THROTTLE(1.0, "mujoco_sim: refused a non-finite servo command");
    last_servo_stamp_ = msg.header.stamp;
    have_servo_ = true;
  }
  void onSuction(const std_msgs::Bool& msg) { setSuction(msg.data); }
  // Stamped: switched at the first tick at or after its stamp (see applyDueSuction).
  void onSuctionCommand(const SwitchCommand& msg) {
    suction_stream_.saw(msg.header.stamp, msg.follows);
    if (msg.header.stamp.isZero() || msg.header.stamp <= stamp_) {
      // Late is a stall only if it switches something (the stream repeats the state).
      if (!msg.header.stamp.isZero() && msg.header.stamp < stamp_ && msg.on != suction_on_)
        ROS_WARN(
            "mujoco_sim: suction command for t = %.4f s came in late (t = %.4f s); switched "
            "now",
            msg.header.stamp.toSec(), stamp_.toSec());
      setSuction(msg.on);
    } else {
      pending_suction_[msg.header.stamp] = msg.on;
    }
  }
  void applyDueSuction() {
    applyDue(pending_suction_, stamp_, [this](bool on) { setSuction(on); });
  }
  void setSuction(bool on) {
    suction_on_ = on;
    sim_->setSuction(on);
  }

  // True when every lockstep participant has answered tick `want`: the rate loop always, the
  // arm (with ~lockstep_servo) on its joint-state ticks.
  bool answered(const ros::Time& want) const {
    if (!have_command_ || last_command_stamp_ < want)
      return false;
    const bool servo_due = lockstep_servo_ && sim_->tick() % 5 == 0;
    return !servo_due || (have_servo_ && last_servo_stamp_ >= want);
  }

  void waitForCommand() {
    const ros::Time want = stamp_;
    const auto deadline =
        std::chrono::steady_clock::now() + std::chrono::duration<double>(lockstep_timeout_s_);
    auto republish = std::chrono::steady_clock::now() + std::chrono::milliseconds(500);
    while (ros::ok()) {
      ros::getGlobalCallbackQueue()->callAvailable(ros::WallDuration(0.0005));
      if (answered(want)) {
        started_ = true;
        return;
      }
      const auto now = std::chrono::steady_clock::now();
      if (!started_ && now > republish) {
        // Not every participant is up yet: repeat the first tick's data so that one joining
        // late starts from the same tick with the same data.
        clock_pub_.publish(last_clock_);
        esc_pub_.publish(last_esc_);
        if (last_joints_.header.stamp == stamp_)
          joint_pub_.publish(last_joints_);
        if (last_gt_inertia_.header.stamp == stamp_)
          gt_inertia_pub_.publish(last_gt_inertia_);
        if (last_mocap_.header.stamp == stamp_)
          mocap_pub_.publish(last_mocap_);
        imu_pub_.publish(last_imu_);
        republish = now + std::chrono::milliseconds(500);
        continue;
      }
      if (started_ && now > deadline) {
        ++timeouts_;
        FLYAWARE_WARN_THROTTLE(
            1.0,
            "mujoco_sim: tick t = %.4f s not answered within %.1f s; advancing with "
            "the last commands",
            want.toSec(), lockstep_timeout_s_);
        return;
      }
    }
  }

  // A suction command announced by its sender (SwitchCommand::follows) but not here yet is
  // waited for like the motor command: it comes on another connection, so in a loaded run it can
  // trail the lockstep by more than the sample it was stamped ahead.
  void waitForSwitches() {
    const auto deadline =
        std::chrono::steady_clock::now() + std::chrono::duration<double>(lockstep_timeout_s_);
    while (ros::ok() && !suction_stream_.knownAt(stamp_)) {
      if (std::chrono::steady_clock::now() > deadline) {
        ++timeouts_;
        ROS_WARN(
            "mujoco_sim: the suction command announced for t = %.4f s not answered within %.1f s; "
            "using the latest and no longer waiting for its sender",
            stamp_.toSec(), lockstep_timeout_s_);
        suction_stream_.giveUp();
        return;
      }
      ros::getGlobalCallbackQueue()->callAvailable(ros::WallDuration(0.0005));
    }
  }

  void publishTick() {
    stamp_ = ros::Time(sim_->time());
    rosgraph_msgs::Clock clock;
    clock.clock = stamp_;
    clock_pub_.publish(clock);
    last_clock_ = clock;
    // Everything else first and the IMU sample last: controllers answer the IMU, so the data
    // of this tick has been sent before they act.
    MotorSpeeds esc;
    esc.header.stamp = stamp_;
    const std::array<double, 4> w = sim_->rotorTelemetry();
    esc.speed_rad_s.assign(w.begin(), w.end());
    esc_pub_.publish(esc);
    last_esc_ = esc;
    if (sim_->tick() % 5 == 0)
      publish100Hz();
    if (sim_->mocapDue())
      publishMocap();
    if (sim_->cameraDue())
      publishCamera();
    const ImuSample s = sim_->imu();
    sensor_msgs::Imu imu;
    imu.header.stamp = stamp_;
    imu.header.frame_id = "base_link";
    imu.orientation_covariance[0] = -1.0;  // no orientation estimate
    toMsg(s.gyro_rad_s, imu.angular_velocity);
    toMsg(s.accel_m_s2, imu.linear_acceleration);
    imu_pub_.publish(imu);
    last_imu_ = imu;
  }

  void publish100Hz() {
    const GroundTruth g = sim_->groundTruth();
    sensor_msgs::JointState js;
    js.header.stamp = stamp_;
    js.name = {"servo1", "servo2", "servo3", "ee_x", "ee_y", "ee_z"};
    const Eigen::Vector3d th = sim_->jointPositions(), v = sim_->jointVelocities(),
                          f = sim_->jointEfforts();
    js.position = {th[0], th[1], th[2], g.p_m_e_m.x(), g.p_m_e_m.y(), g.p_m_e_m.z()};
    js.velocity = {v[0], v[1], v[2], 0.0, 0.0, 0.0};
    js.effort = {f[0], f[1], f[2], 0.0, 0.0, 0.0};
    joint_pub_.publish(js);
    last_joints_ = js;

    const nav_msgs::Odometry odom =
        odometry(g.position_m, g.orientation, g.velocity_m_s, g.angular_velocity_rad_s);
    gt_odom_pub_.publish(odom);
    geometry_msgs::TransformStamped tf;
    tf.header = odom.header;
    tf.child_frame_id = "base_link";
    tf.transform.translation.x = g.position_m.x();
    tf.transform.translation.y = g.position_m.y();
    tf.transform.translation.z = g.position_m.z();
    tf.transform.rotation = odom.pose.pose.orientation;
    tf_.sendTransform(tf);

    SystemInertia si;
    si.header.stamp = stamp_;
    si.header.frame_id = "base_link";
    si.stage = g.attached_object.empty() ? SystemInertia::UNLOADED : SystemInertia::ADAPTED;
    si.mass_kg = g.system_mass_kg;
    toMsg(g.system_com_m_m, si.com_m);
    toMsg(g.system_inertia_kg_m2, si.inertia_kg_m2);
    const InertiaAwareGain k =
        inertiaAwareGain(platform_.inertia_kg_m2, g.system_inertia_kg_m2, platform_.kk_bounds);
    toMsg(k.K_k, si.K_k);
    toMsg(k.diag, si.K_k_diag);
    si.clamped = k.clamped;
    si.object_mass_kg = g.system_mass_kg - platform_.mass_kg;
    gt_inertia_pub_.publish(si);
    last_gt_inertia_ = si;

    geometry_msgs::PoseStamped obj;
    obj.header = odom.header;
    toMsg(g.object_position_m, obj.pose.position);
    toMsg(g.object_orientation, obj.pose.orientation);
    gt_object_pub_.publish(obj);

    SimStatus st;
    st.header.stamp = stamp_;
    st.tick = sim_->tick();
    st.real_time_factor = rtf_;
    st.render_backend = sim_->renderBackend();
    st.attached_object = g.attached_object;
    st.suction_on = suction_on_;
    toMsg(g.wind_force_n, st.wind_force_n);
    st.chain_violation_m = sim_->chainViolation();
    st.lockstep_timeouts = timeouts_;
    st.vehicle_contacts = sim_->takeContacts();
    status_pub_.publish(st);
  }

  // world -> base_link odometry at this tick; the twist in the child frame (REP-105).
  nav_msgs::Odometry odometry(const Eigen::Vector3d& p, const Eigen::Quaterniond& q,
                              const Eigen::Vector3d& v_world, const Eigen::Vector3d& w_body) const {
    nav_msgs::Odometry odom;
    odom.header.stamp = stamp_;
    odom.header.frame_id = "world";
    odom.child_frame_id = "base_link";
    toMsg(p, odom.pose.pose.position);
    toMsg(q, odom.pose.pose.orientation);
    toMsg(q.inverse() * v_world, odom.twist.twist.linear);
    toMsg(w_body, odom.twist.twist.angular);
    return odom;
  }

  void publishMocap() {
    const MocapSample m = sim_->mocap();
    const nav_msgs::Odometry odom =
        odometry(m.position_m, m.orientation, m.velocity_m_s, m.angular_velocity_rad_s);
    mocap_pub_.publish(odom);
    last_mocap_ = odom;
  }

  void publishCamera() {
    if (color_pub_.getNumSubscribers() + depth_pub_.getNumSubscribers() == 0) {
      sim_->skipCameraFrame();  // save the render, not the frame's noise draw
      return;
    }
    if (!render_thread_.joinable()) {
      sim_->captureCamera();
      publishFrame(stamp_);
      return;
    }
    std::unique_lock<std::mutex> lock(render_mutex_);
    render_cv_.wait(lock, [this] { return !render_pending_; });  // the previous frame is out
    sim_->captureCamera();
    render_stamp_ = stamp_;
    render_pending_ = true;
    render_cv_.notify_all();
  }

  void renderLoop() {
    sim_->acquireRenderContext();
    std::unique_lock<std::mutex> lock(render_mutex_);
    while (true) {
      render_cv_.wait(lock, [this] { return render_pending_ || stop_; });
      if (stop_)
        return;
      const ros::Time stamp = render_stamp_;
      lock.unlock();
      publishFrame(stamp);
      lock.lock();
      render_pending_ = false;
      render_cv_.notify_all();
    }
  }

  void publishFrame(const ros::Time& stamp) {
    Result<RgbdFrame> f = sim_->renderCaptured();
    if (!f) {
      FLYAWARE_WARN_THROTTLE(5.0, "mujoco_sim: camera frame failed: %s", f.error().message.c_str());
      return;
    }
    const CameraIntrinsics& K = f->intrinsics;
    sensor_msgs::CameraInfo info;
    info.header.stamp = stamp;
    info.header.frame_id = "camera_color_optical_frame";
    info.width = K.width;
    info.height = K.height;
    info.distortion_model = "plumb_bob";
    info.D.assign(5, 0.0);
    info.K = {K.fx, 0.0, K.cx, 0.0, K.fy, K.cy, 0.0, 0.0, 1.0};
    info.R = {1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0};
    info.P = {K.fx, 0.0, K.cx, 0.0, 0.0, K.fy, K.cy, 0.0, 0.0, 0.0, 1.0, 0.0};
    sensor_msgs::Image color;
    color.header = info.header;
    color.width = K.width;
    color.height = K.height;
    color.encoding = "rgb8";
    color.step = 3 * K.width;
    color.data = std::move(f->rgb);
    sensor_msgs::Image depth;
    depth.header = info.header;
    depth.width = K.width;
    depth.height = K.height;
    depth.encoding = "16UC1";  // millimetres, 0 = no return (realsense2_camera convention)
    depth.step = 2 * K.width;
    depth.data.resize(2 * f->depth_mm.size());
    std::memcpy(depth.data.data(), f->depth_mm.data(), depth.data.size());
    color_pub_.publish(color);
    color_info_pub_.publish(info);
    depth_pub_.publish(depth);
    depth_info_pub_.publish(info);
  }

  ros::NodeHandle nh_;
  std::unique_ptr<Simulator> sim_;
  PlatformParams platform_;
  bool lockstep_;
  double rate_factor_;
  double lockstep_timeout_s_ = 2.0, max_sim_time_s_ = 0.0, rtf_ = 0.0;
  ros::Time stamp_, last_command_stamp_;
  rosgraph_msgs::Clock last_clock_;
  sensor_msgs::Imu last_imu_;
  nav_msgs::Odometry last_mocap_;
  sensor_msgs::JointState last_joints_;
  MotorSpeeds last_esc_;
  SystemInertia last_gt_inertia_;
  bool started_ = false;
  std::map<ros::Time, bool> pending_suction_;
  SwitchStream suction_stream_;
  bool have_command_ = false, suction_on_ = false, lockstep_servo_ = false, have_servo_ = false;
  ros::Time last_servo_stamp_;
  std::uint32_t timeouts_ = 0;
  ros::Publisher clock_pub_, imu_pub_, esc_pub_, joint_pub_, mocap_pub_, color_pub_,
      color_info_pub_, depth_pub_, depth_info_pub_, gt_odom_pub_, gt_inertia_pub_, gt_object_pub_,
      status_pub_;
  ros::Subscriber motor_sub_, servo_sub_, suction_sub_, suction_cmd_sub_;
  std::thread render_thread_;
  std::mutex render_mutex_;
  std::condition_variable render_cv_;
  bool render_pending_ = false, stop_ = false;
  ros::Time render_stamp_;
  tf2_ros::TransformBroadcaster tf_;
};

}  // namespace
}  // namespace flyaware::sim

int main(int argc, char** argv) {
  ros::init(argc, argv, "mujoco_sim");
  ros::NodeHandle nh, pnh("~");
  flyaware::Result<flyaware::LoadedPlatform> platform = flyaware::loadPlatformFromRos(pnh);
  if (!platform) {
    ROS_FATAL("mujoco_sim: %s", platform.error().message.c_str());
    return 1;
  }
  std::string sim_file = flyaware::sim::defaultSimConfigFile();
  pnh.param("sim_file", sim_file, sim_file);
  flyaware::Result<flyaware::sim::SimConfig> cfg = flyaware::sim::loadSimConfigFile(sim_file);
  if (!cfg) {
    ROS_FATAL("mujoco_sim: parameter '%s': %s", pnh.resolveName("sim_file").c_str(),
              cfg.error().message.c_str());
    return 1;
  }
  flyaware::sim::SimConfig c = cfg.value();
  int seed = static_cast<int>(c.seed);
  pnh.param("seed", seed, seed);
  c.seed = static_cast<std::uint64_t>(seed);
  pnh.param("object", c.object, c.object);
  pnh.param("camera", c.camera.enabled, c.camera.enabled);
  pnh.param("noise", c.noise, c.noise);
  std::string scene;
  if (pnh.getParam("scene", scene))
    c.model_file = flyaware::sim::packageRoot() + "/sim/models/" + scene;
  std::vector<double> p0;
  if (pnh.getParam("initial_position_m", p0) && p0.size() == 3)
    c.initial_position_m = Eigen::Vector3d(p0[0], p0[1], p0[2]);
  pnh.param("initial_rotor_speed_rad_s", c.initial_rotor_speed_rad_s, c.initial_rotor_speed_rad_s);
  pnh.param("object_attached", c.object_attached, c.object_attached);
  pnh.param("wind", c.wind.enabled, c.wind.enabled);  // the Task 2 wind region of sim.yaml
  std::vector<double> shift;
  if (pnh.getParam("object_offset_m", shift) && shift.size() == 2)  // a randomly placed object
    c.object_position_m += Eigen::Vector3d(shift[0], shift[1], 0.0);
  bool lockstep = true;
  double rate_factor = 1.0;
  pnh.param("lockstep", lockstep, lockstep);
  pnh.param("real_time_factor", rate_factor, rate_factor);
  flyaware::Result<std::unique_ptr<flyaware::sim::Simulator>> sim =
      flyaware::sim::Simulator::create(c, platform->params);
  if (!sim) {
    ROS_FATAL("mujoco_sim: %s", sim.error().message.c_str());
    return 1;
  }
  ROS_INFO("mujoco_sim: %s, seed %d, object '%s', renderer %s, %s", c.model_file.c_str(), seed,
           c.object.c_str(), (*sim)->renderBackend().c_str(),
           lockstep ? "lockstep" : "free-running");
  flyaware::sim::SimNode node(nh, pnh, std::move(sim).value(), platform->params, lockstep,
                              rate_factor);
  node.run();
  return 0;
}
