// The post-grasp estimator (paper Sec. III-B, III-C): on every odometry sample it runs the DOB
// external force, grasp and release detection, the DOBm mass observer (Eq. 4, started from the
// pre-sensed prior; the MoI scaled by Eq. 5) or its variance-weighted fusion with the prior, the
// lateral CoM offset, the in-situ c_T calibration and the payload policy, and gives the system
// inertia (Eq. 6-8) with K_k (Eq. 14). ROS-free: the inertia_aggregator node feeds it samples.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "flyaware/core/inertia_model.h"
#include "flyaware/core/low_pass_2p.h"
#include "flyaware/core/mixer.h"
#include "flyaware/core/post_grasp.h"
#include "flyaware/core/speed_governor.h"
#include "flyaware/core/thrust_loss.h"

namespace flyaware {

/// Time stamps in integer nanoseconds (ROS time), so that differences are exact.
using StampNs = std::int64_t;

/// Seconds of a stamp or a difference of stamps, rounded as ros::Time::toSec() rounds them.
double stampSeconds(StampNs ns);

struct PostGraspEstimatorParams {
  /// The DOB's starting c_T (replaced by the in-situ calibration); 0: the platform's
  /// [N/(rad/s)^2].
  double thrust_coefficient = 0.0;
  GraspDetectorParams grasp;
  double dobm_gain = 10.0;  ///< c of Eq. (4) [kg/s]
  /// Beyond the paper: the prior and the DOB fused by their variances (MassFusion), not Eq. (4).
  bool fuse_prior = true;
  MassFusionParams fusion;  ///< (its mass_kg is the platform's)
  /// Table IV's ablation: false keeps the pre-sensed prior ("Pre only").
  bool adapt_mass = true;
  /// Table IV's ablation: false ignores the object estimate ("DOBm only", "Baseline").
  bool use_object_estimate = true;
  /// Without a prior the load is a uniform cube of side 2 no_prior_depth_m centred that far
  /// below the suction face [m].
  double no_prior_depth_m = 0.05;
  /// Beyond the paper: the object's lateral CoM offset from the residual rotor torque.
  bool estimate_com_offset = true;
  /// Its windows: samples from com_offset.settle_s after the grasp, averaged over loaded_time_s
  /// of quiet hover (a 2 cm off-centre grasp converges 0.91 s after contact with 0.1 / 0.2 s,
  /// 1.40 s with 0.3 / 0.5 s; RESULTS.md Table III).
  ComOffsetParams com_offset;
  /// The payload leaves the system when the release is confirmed.
  bool unload_on_release = true;
  /// IMU or ESC samples older than this are refused like invalid ones [s].
  double stale_after_s = 0.05;
  /// With no fresh ESC sample, the rotor speeds from the commands sent (the speed governor's
  /// tau_m model of them, times its learned scale; governorCommand), flagged in the output.
  bool esc_fallback = true;
  /// The accelerometer's anti-aliasing low-pass, run on every IMU sample (prefilterImu) before
  /// the 100 Hz observers take one: the rotors' vibration does not alias into the DOB force.
  LowPass2pParams accel_filter;
  /// The rotors' speed governor (speed_governor.h) on the commands and the ESC telemetry; its
  /// scale goes out with the system (System::rotor_speed_scale). Off by default here.
  SpeedGovernorParams governor{false};
  /// From the mission's "attached" until the grasp is confirmed, the pre-sensed payload stands
  /// for the load, so the position loop carries the object's weight as it lifts.
  bool prior_at_attach = true;
  /// Attached with no load showing for this long: the pre-sensed payload is dropped [s].
  double attach_timeout_s = 1.0;
  /// A rotor short of thrust from the rotor torque's shift (thrust_loss.h); arm_xy_m is the
  /// mixer's.
  ThrustLossParams thrust_loss;
  /// Once the mission has let go, a load below the release threshold leaves the system at once
  /// (not after the detector's persistence) and stays out until the next attach, whatever load
  /// the DOB shows after it. The detector's state is unchanged.
  bool unload_at_let_go = true;
  /// Empty when valid, else a message naming the offending key.
  std::string validate() const;
};

/// The IMU sample (body axes).
struct ImuSample {
  StampNs stamp_ns = 0;
  Eigen::Vector3d specific_force_b = Eigen::Vector3d::Zero();  ///< accelerometer [m/s^2]
  Eigen::Vector3d rate_b = Eigen::Vector3d::Zero();            ///< gyro [rad/s]
};

/// ESC telemetry: one speed per rotor (four expected) [rad/s].
struct EscSample {
  StampNs stamp_ns = 0;
  std::vector<double> speed_rad_s;
};

/// The delta arm's joint state (three servos expected) [rad], [rad/s].
struct JointSample {
  std::vector<double> position_rad, velocity_rad_s;
};

/// The odometry sample that is answered.
struct OdometrySample {
  StampNs stamp_ns = 0;
  Eigen::Quaterniond q_wb = Eigen::Quaterniond::Identity();
  Eigen::Vector3d velocity_b = Eigen::Vector3d::Zero();  ///< [m/s], body axes
};

/// The pre-sensed object as the estimator uses it.
struct PayloadPrior {
  double mass_kg = 0.0;
  double mass_stddev_kg = 0.0;                              ///< <= 0: a quarter of the mass
  Eigen::Matrix3d inertia_kg_m2 = Eigen::Matrix3d::Zero();  ///< about its CoM, object axes
  Eigen::Vector3d p_eo_m = Eigen::Vector3d::Zero();         ///< ^E p_O [m]
};

/// The prior of an object of mass m and fitted size l, w, h of the given shape (Eq. 3 with the
/// shape's analytic factors), hanging with its centre half its height below the suction face.
Result<PayloadPrior> payloadPrior(double mass_kg, const Eigen::Vector3d& size_lwh_m,
                                  ShapeClass shape, double suction_depth_m);

enum class InertiaStage { kUnloaded, kPresensed, kGrasped, kAdapted };

/// What the estimator says about one odometry sample.
struct PostGraspOutput {
  StampNs stamp_ns = 0;
  GraspState grasp_state = GraspState::kFree;
  double object_mass_kg = 0.0;                                 ///< the held load (0 when none) [kg]
  Eigen::Vector3d external_force_n = Eigen::Vector3d::Zero();  ///< world [N]
  double thrust_coefficient = 0.0;
  bool converged = false;
  bool inputs_valid = false;
  /// The system now, or the last good one when the model refused this sample (system_error).
  struct System {
    InertiaModel::Update model;
    InertiaStage stage = InertiaStage::kUnloaded;
    double payload_mass_kg = 0.0;  ///< the mass the system carries [kg]
    bool loaded = false;
    /// The external force on the whole system (the DOB's with the carried payload's inertia and
    /// weight taken out: R ((m_a + m_p) f - T e3)), world [N]: drag, wind, contact.
    Eigen::Vector3d disturbance_force_n = Eigen::Vector3d::Zero();
    /// Measured over modelled speed per rotor (the governor; 1 when off): divide commands by it.
    std::array<double, 4> rotor_speed_scale{1.0, 1.0, 1.0, 1.0};
  };
  std::optional<System> system;  ///< empty until the model has answered once
  std::string system_error;      ///< non-empty: `system` is the last good one, held
  /// Attached with no load within attach_timeout_s: the pre-sensed payload was dropped now.
  bool attach_dropped = false;
  bool no_input_yet = false;  ///< neither an IMU nor an ESC sample has come
  /// The ESC telemetry is lost and the rotor speeds come from the commands (esc_fallback).
  bool rotor_speeds_modelled = false;
  /// The thrust-loss monitor after this sample.
  ThrustLoss thrust_loss;
};

class PostGraspEstimator {
 public:
  /// The mixer gives the rotor torque for the CoM offset; params must be valid (validate()).
  PostGraspEstimator(const PlatformParams& platform, const PostGraspEstimatorParams& params,
                     const MixerParams& mixer);

  /// A prior given by configuration, used from the start.
  void setPrior(const PayloadPrior& prior);
  /// The pre-sensing estimate (ignored when not found or use_object_estimate is off); the
  /// object hangs with its centre half its height below the suction face.
  void takeObjectEstimate(bool found, double mass_kg, double mass_stddev_kg,
                          const Eigen::Matrix3d& inertia_kg_m2, double height_m);
  /// In-situ c_T calibration on or off (it runs only in unloaded hover).
  void setCalibrating(bool on) { calibrating_ = on; }
  /// The mission's "attached" (suction on, pressed onto the object) and when it last switched
  /// on (0: never).
  void setAttached(bool on, StampNs since_ns) {
    attached_ = on;
    attached_since_ns_ = since_ns;
  }

  /// One odometry sample with the latest IMU, ESC and joint samples before it (empty: none yet).
  /// Never throws: invalid input holds the estimate and reports inputs_valid = false.
  /// Every IMU sample in stamp order, before the odometry sample that follows them: returns it
  /// with the accelerometer through accel_filter (started afresh after a gap of 5 samples). A
  /// sample stamped at or before the last one leaves the filter as it is.
  ImuSample prefilterImu(const ImuSample& imu);
  /// Every motor command sent and every ESC telemetry sample, in stamp order (commands first),
  /// before the odometry sample that follows them: the speed governor's input.
  void governorCommand(StampNs t_ns, const std::array<double, 4>& speed_rad_s) {
    governor_.command(t_ns, speed_rad_s);
  }
  void governorTelemetry(StampNs t_ns, const std::array<double, 4>& speed_rad_s) {
    governor_.telemetry(t_ns, speed_rad_s);
  }
  PostGraspOutput step(const OdometrySample& odom, const std::optional<ImuSample>& imu,
                       const std::optional<EscSample>& esc,
                       const std::optional<JointSample>& joints);

  bool hasPrior() const { return have_prior_; }
  double objectMass() const;
  const PostGraspEstimatorParams& params() const { return p_; }

 private:
  bool attachedUnconfirmed(StampNs t_ns, bool holding, bool* dropped_now);
  PostGraspOutput output(StampNs t_ns, const std::optional<JointSample>& joints, bool inputs_valid);

  PlatformParams platform_;
  PostGraspEstimatorParams p_;
  InertiaModel model_;
  ExternalForceObserver dob_;
  GraspDetector grasp_;
  MassObserver mass_obs_;
  MassFusion fusion_;
  ComOffsetEstimator com_;
  ThrustCalibrator calibrator_;
  Mixer mixer_;
  std::optional<Eigen::Vector3d> last_p_m_e_;
  std::optional<PostGraspOutput::System> last_system_;
  LowPass2p accel_lp_;
  SpeedGovernor governor_;
  ThrustLossMonitor thrust_loss_;
  Eigen::Vector3d last_specific_force_w_ =
      Eigen::Vector3d::Zero();  ///< R f of the last valid sample
  StampNs last_imu_ns_ = 0;
  bool have_prior_ = false, calibrating_ = false;
  double prior_mass_ = 0.0, prior_stddev_ = 0.0, adapt_start_ = -1.0;
  Eigen::Matrix3d prior_inertia_ = Eigen::Matrix3d::Zero();
  Eigen::Vector3d p_eo_ = Eigen::Vector3d::Zero();
  bool attached_ = false, attach_dropped_ = false;
  bool let_go_ = false;  ///< let go, and the load began to fall: unloaded until the next attach
  StampNs attached_since_ns_ = 0;  ///< when it last switched on (0: never)
  StampNs last_t_ns_ = 0;
};

}  // namespace flyaware
