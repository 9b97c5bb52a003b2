// The ROS-free simulator core: MuJoCo 2.2 physics of the aerial manipulator with its actuators,
// sensors and camera. MuJoCo stays behind the pimpl; the node and tests see Eigen types only.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "flyaware/core/inertia_model.h"
#include "flyaware/core/platform_params.h"
#include "flyaware/core/result.h"
#include "flyaware/sim/sim_config.h"

namespace flyaware::sim {

/// One IMU sample at O_B in base_link axes.
struct ImuSample {
  double time_s = 0.0;
  Eigen::Vector3d gyro_rad_s = Eigen::Vector3d::Zero();
  Eigen::Vector3d accel_m_s2 = Eigen::Vector3d::Zero();  ///< specific force (reads +g at rest)
};

/// Pose and twist of base_link as motion capture reports it.
struct MocapSample {
  double time_s = 0.0;
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();              ///< world
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();   ///< world <- base
  Eigen::Vector3d velocity_m_s = Eigen::Vector3d::Zero();            ///< world
  Eigen::Vector3d angular_velocity_rad_s = Eigen::Vector3d::Zero();  ///< base axes
};

/// Pinhole intrinsics of the rendered image.
struct CameraIntrinsics {
  int width = 0, height = 0;
  double fx = 0, fy = 0, cx = 0, cy = 0;
};

/// One RGB-D frame: RGB8 and depth (uint16 mm, 0 = invalid) aligned pixel for pixel, top row first.
struct RgbdFrame {
  double time_s = 0.0;
  CameraIntrinsics intrinsics;
  std::vector<std::uint8_t> rgb;
  std::vector<std::uint16_t> depth_mm;
  Eigen::Isometry3d T_world_optical =
      Eigen::Isometry3d::Identity();  ///< camera_color_optical_frame
  Eigen::Isometry3d T_base_optical = Eigen::Isometry3d::Identity();
};

/// Exact state for evaluation only (never for the onboard estimators).
struct GroundTruth {
  double time_s = 0.0;
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();
  Eigen::Vector3d velocity_m_s = Eigen::Vector3d::Zero();
  Eigen::Vector3d angular_velocity_rad_s = Eigen::Vector3d::Zero();  ///< base axes
  Eigen::Vector3d acceleration_m_s2 = Eigen::Vector3d::Zero();       ///< world, of O_B
  Eigen::Vector3d theta_rad = Eigen::Vector3d::Zero();
  Eigen::Vector3d theta_dot_rad_s = Eigen::Vector3d::Zero();
  Eigen::Vector3d p_m_e_m = Eigen::Vector3d::Zero();  ///< end effector in the manipulator frame
  std::array<double, 4> rotor_speed_rad_s{};
  Eigen::Vector3d wind_force_n = Eigen::Vector3d::Zero();
  std::string attached_object;  ///< "" when nothing is held
  /// The whole flying system (vehicle, arm, held object): mass, CoM in the manipulator frame,
  /// inertia about that CoM in base axes.
  double system_mass_kg = 0.0;
  Eigen::Vector3d system_com_m_m = Eigen::Vector3d::Zero();
  Eigen::Matrix3d system_inertia_kg_m2 = Eigen::Matrix3d::Zero();
  /// K_k of the true inertia (Eq. 14): J_a^-1 J_t, its diagonal clamped to kk_bounds.
  InertiaAwareGain gain;
  Eigen::Vector3d object_position_m = Eigen::Vector3d::Zero();  ///< scenario object, world
  Eigen::Quaterniond object_orientation = Eigen::Quaterniond::Identity();
};

/// A member of the object set as the MJCF defines it.
struct ObjectInfo {
  std::string name;
  double mass_kg = 0.0;
  Eigen::Vector3d inertia_kg_m2 = Eigen::Vector3d::Zero();  ///< principal moments
  std::string shape;                                        ///< "box" or "cylinder"
  Eigen::Vector3d size_m = Eigen::Vector3d::Zero();         ///< l, w, h (cylinder: d, d, h)
};

/// A visible geom of the scene around the vehicle (tables, gate, the scenario object), for a
/// viewer: its world pose now.
struct SceneGeom {
  std::string name;                                      ///< the geom's, or its body's
  std::string type;                                      ///< "box", "cylinder", "sphere"
  Eigen::Vector3d size_m = Eigen::Vector3d::Zero();      ///< full extents (cylinder: d, d, h)
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();  ///< world
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();  ///< world <- geom
  std::array<float, 4> rgba{{0.5f, 0.5f, 0.5f, 1.0f}};
  bool moves = false;  ///< the scenario object (its pose changes), not a static part
};

/// MuJoCo simulation of the vehicle, its arm, suction gripper and sensors.
class Simulator {
 public:
  /// Loads the scene, checks it against the platform geometry, calibrates the vehicle's mass
  /// properties to the platform (m_a, J_a, p_MB at the reference arm pose), places the
  /// scenario object and sets up the renderer when the camera is enabled.
  static Result<std::unique_ptr<Simulator>> create(const SimConfig& config,
                                                   const PlatformParams& platform);
  ~Simulator();
  Simulator(const Simulator&) = delete;
  Simulator& operator=(const Simulator&) = delete;

  /// Rotor speed commands [rad/s], rotor order 1..4; clamped to the motor range. Non-finite
  /// input is refused (false) and the last good command is kept.
  bool setMotorCommand(const std::array<double, 4>& speed_rad_s);
  /// Servo position [rad] and velocity feed-forward [rad/s]; refused when non-finite.
  bool setServoCommand(const Eigen::Vector3d& theta_rad, const Eigen::Vector3d& theta_dot_rad_s);
  /// Vacuum on: the cup grips the first object it touches. Off: releases it.
  void setSuction(bool on);

  /// Actuator faults (FaultSchedule): each rotor's share of its thrust, a wind [m/s] everywhere
  /// (on top of the wind box), servos that hold where they are.
  void setActuatorFaults(const std::array<double, 4>& rotor_thrust_scale,
                         const Eigen::Vector3d& gust_m_s, const std::array<bool, 3>& servo_stalled);

  /// Advances one control tick (control_decimation physics steps).
  void stepTick();
  /// Advances one physics step.
  void stepPhysics();

  double time() const;
  std::uint64_t tick() const;
  double physicsTimestep() const;
  double tickPeriod() const;

  /// Sensors, sampled now (noise per config).
  ImuSample imu();
  std::array<double, 4> rotorTelemetry();
  MocapSample mocap();
  Eigen::Vector3d jointPositions() const;
  Eigen::Vector3d jointVelocities() const;
  Eigen::Vector3d jointEfforts() const;
  /// True when a camera frame is due at the current time (rate_hz), and marks it taken.
  bool cameraDue();
  /// Renders the camera now; fails when the camera is disabled or rendering is unavailable.
  Result<RgbdFrame> renderCamera();
  /// The two halves of renderCamera(), for rendering on another thread while physics goes on:
  /// captureCamera() snapshots the scene (call it on the stepping thread, between steps);
  /// renderCaptured() renders that snapshot, on the thread that holds the GL context. Capture
  /// again only after the previous renderCaptured() returned.
  bool captureCamera();
  Result<RgbdFrame> renderCaptured();
  /// A camera frame due but not rendered (nobody listens yet): its noise draw is spent all the
  /// same, so the frames after it get the same noise in every run however late a viewer joins.
  void skipCameraFrame();
  /// Hands the GL context to another thread (EGL only): release on the creating thread, then
  /// acquire on the rendering thread. False when the backend cannot move (OSMesa).
  bool releaseRenderContext();
  bool acquireRenderContext();
  CameraIntrinsics cameraIntrinsics() const;
  /// True when a mocap sample is due (rate_hz), and marks it taken.
  bool mocapDue();

  GroundTruth groundTruth() const;
  /// Largest gap of the six parallelogram loop closures [m].
  double chainViolation() const;
  /// Names of the geoms outside the vehicle (the arm and a held object count as the vehicle)
  /// that touched it since the last call, sorted; clears the record. Unnamed geoms appear as
  /// "body:<body name>".
  std::vector<std::string> takeContacts();
  const std::vector<ObjectInfo>& objects() const;
  /// The static scene's visible box, cylinder and sphere geoms (not the floor plane, not the
  /// vehicle), then the scenario object's, each at its pose now.
  std::vector<SceneGeom> sceneGeoms() const;
  /// The renderer in use: "egl", "osmesa" or "none".
  std::string renderBackend() const;

 private:
  struct Impl;
  explicit Simulator(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace flyaware::sim
