// The simulator's ROS side: its configuration from the node's parameters, and its samples as
// the messages of the real drivers (IMU, joint states, motion capture, RealSense) and of the
// ground truth.
#pragma once

#include <geometry_msgs/PoseStamped.h>
#include <nav_msgs/Odometry.h>
#include <ros/node_handle.h>
#include <rosgraph_msgs/Clock.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <sensor_msgs/Imu.h>
#include <sensor_msgs/JointState.h>
#include <tf2_ros/transform_broadcaster.h>
#include <visualization_msgs/MarkerArray.h>

#include <cstdint>
#include <deque>

#include "flyaware/MotorSpeeds.h"
#include "flyaware/SimStatus.h"
#include "flyaware/SystemInertia.h"
#include "flyaware/core/result.h"
#include "flyaware/sim/faults.h"
#include "flyaware/sim/render_worker.h"
#include "flyaware/sim/sim_config.h"
#include "flyaware/sim/simulator.h"

namespace flyaware::sim {

/// ~sim_file (default config/sim.yaml) with the node's overrides (~seed, ~object, ~camera,
/// ~noise, ~scene, ~initial_position_m, ~initial_rotor_speed_rad_s, ~object_attached, ~wind,
/// ~object_offset_m). Errors name the parameter.
Result<SimConfig> loadSimConfigFromRos(const ros::NodeHandle& pnh);

sensor_msgs::Imu toImuMsg(const ImuSample& s, const ros::Time& stamp);

/// The servos' state and, as ee_x, ee_y, ee_z, the end effector in the manipulator frame.
sensor_msgs::JointState toJointStateMsg(const Simulator& sim, const GroundTruth& g,
                                        const ros::Time& stamp);

/// world -> base_link odometry; the twist in the child frame (REP-105).
nav_msgs::Odometry toOdometryMsg(const Eigen::Vector3d& p, const Eigen::Quaterniond& q,
                                 const Eigen::Vector3d& v_world, const Eigen::Vector3d& w_body,
                                 const ros::Time& stamp);

/// The true system inertia and K_k (stage ADAPTED while an object is held).
SystemInertia toGroundTruthInertiaMsg(const GroundTruth& g, double vehicle_mass_kg,
                                      const ros::Time& stamp);

/// The scene's geoms as markers in the world frame (namespace "scene", the scenario object in
/// "scene_object"), for rviz.
visualization_msgs::MarkerArray toSceneMarkers(const std::vector<SceneGeom>& geoms,
                                               const ros::Time& stamp);

/// A rendered frame as realsense2_camera publishes it: camera info, rgb8 colour and 16UC1
/// aligned depth in millimetres (0 = no return), in camera_color_optical_frame.
struct CameraMsgs {
  sensor_msgs::CameraInfo info;
  sensor_msgs::Image color, depth;
};
CameraMsgs toCameraMsgs(RgbdFrame&& f, const ros::Time& stamp);

/// The simulator's topics: the sensors under their real drivers' names, the ground truth and
/// sim/status. Not thread-safe except publishFrame (the render worker's).
class SimTopics {
 public:
  SimTopics(ros::NodeHandle& nh, double vehicle_mass_kg);

  /// What sim/status reports beside the simulator's own state.
  struct Status {
    double real_time_factor = 0.0;
    bool suction_on = false;
    std::uint32_t lockstep_timeouts = 0;
  };

  /// The tick's data: /clock, ESC, at 100 Hz the joint states, ground truth and status, at
  /// 10 Hz the scene markers (latched: the tables, the gate, the object where it is now), the
  /// motion capture and camera when due, and the IMU sample last (controllers answer the IMU,
  /// so the tick's data has been sent before they act). The camera frame renders on `renderer`
  /// only while someone listens (else its noise draw is taken and the render saved).
  /// `faults` withholds or corrupts the tick's sensor samples (their noise is drawn all the
  /// same, so the run after the fault is the run without it); the streams withheld are named on
  /// sim/withheld, stamped with the tick.
  void publishTick(Simulator& sim, const ros::Time& stamp, const Status& status,
                   RenderWorker& renderer, const ActiveFaults& faults = {});
  /// The tick's data again, for a participant that joins late (the simulator's first tick):
  /// every stream stamped at the tick, the ground truth and sim/status included, so a
  /// subscriber that connected after the tick's first publication still gets its sample
  /// (a repeat carries the stamp of the first; subscribers keep one sample per stamp).
  void republishTick(const ros::Time& stamp);
  /// A rendered frame as realsense2_camera's topics.
  void publishFrame(Result<RgbdFrame> frame, const ros::Time& stamp);

 private:
  double vehicle_mass_kg_;
  ros::Publisher clock_pub_, imu_pub_, esc_pub_, joint_pub_, mocap_pub_, color_pub_,
      color_info_pub_, depth_pub_, depth_info_pub_, gt_odom_pub_, gt_inertia_pub_, gt_object_pub_,
      status_pub_, scene_pub_, withheld_pub_;
  tf2_ros::TransformBroadcaster tf_;
  rosgraph_msgs::Clock last_clock_;
  sensor_msgs::Imu last_imu_;
  nav_msgs::Odometry last_mocap_;
  sensor_msgs::JointState last_joints_;
  MotorSpeeds last_esc_;
  SystemInertia last_gt_inertia_;
  nav_msgs::Odometry last_gt_odom_;
  geometry_msgs::PoseStamped last_gt_object_;
  SimStatus last_status_;
  std::deque<MocapSample> mocap_history_;  // the last second, for odom_delay
  sensor_msgs::Imu stuck_imu_;             // the sample an imu_stuck fault repeats
  bool imu_was_stuck_ = false;
};

}  // namespace flyaware::sim
