// Post-grasp adaptation (paper Sec. III-B): the DOB external force, grasp and release detection,
// the DOBm mass observer (Eq. 4) with MoI scaling (Eq. 5), and in-situ thrust calibration.
#pragma once

#include <Eigen/Core>
#include <array>
#include <string>

namespace flyaware {

/// One synchronized sample of what the observers need (100 Hz).
struct ThrustSample {
  double time_s = 0.0;
  Eigen::Vector3d specific_force_b = Eigen::Vector3d::Zero();  ///< IMU accelerometer, body [m/s^2]
  Eigen::Matrix3d R_wb = Eigen::Matrix3d::Identity();          ///< attitude, world <- body
  std::array<double, 4> rotor_speed_rad_s{};                   ///< ESC telemetry
  /// The fastest servo's speed, |rad/s| (joint states; 0 without them). The observers' models
  /// take the payload as moving with the body, which holds for an arm at rest.
  double arm_speed_rad_s = 0.0;
};

/// Sum of c_T w_i^2 over the rotors: the collective thrust along body z [N].
double collectiveThrust(const std::array<double, 4>& w, double thrust_coefficient);

struct ExternalForceParams {
  double mass_kg = 1.379;  ///< m_a
  double thrust_coefficient = 1.81712e-6;
  double cutoff_hz = 50.0;  ///< force low-pass (paper: 50 Hz)
  std::string validate() const;
};

/// DOB external force: m_a a = R T e3 - m_a g e3 + F_ext, with a + g e3 = R f (specific force),
/// so F_ext = R (m_a f - T e3), low-passed. World frame; a held payload reads -m_o g e3.
class ExternalForceObserver {
 public:
  explicit ExternalForceObserver(const ExternalForceParams& p = {}) : p_(p) {}
  /// Holds (and returns false) on non-finite input or a non-increasing time.
  bool update(const ThrustSample& s);
  const Eigen::Vector3d& force() const { return force_; }
  void setThrustCoefficient(double c_T) { p_.thrust_coefficient = c_T; }
  double thrustCoefficient() const { return p_.thrust_coefficient; }

 private:
  ExternalForceParams p_;
  Eigen::Vector3d force_ = Eigen::Vector3d::Zero();
  double last_time_ = -1.0;
  bool init_ = false;
};

struct GraspDetectorParams {
  /// Downward external force that means "holding something" [N]: above the hover noise of the
  /// DOB force (about 0.1 N RMS here) and below the lightest payload's weight (the 120 g tissue
  /// box: 1.18 N).
  double grasp_threshold_n = 0.6;
  double release_threshold_n = 0.3;  ///< below this the load is gone [N]
  double hold_time_s = 0.5;          ///< paper: the condition must persist 0.5 s
  std::string validate() const;
};

enum class GraspState { kFree, kContact, kGrasped, kReleasing };

/// Threshold with persistence on the downward external force, both ways.
class GraspDetector {
 public:
  explicit GraspDetector(const GraspDetectorParams& p = {}) : p_(p) {}
  GraspState update(double time_s, const Eigen::Vector3d& force_w);
  GraspState state() const { return state_; }
  /// When the grasp was confirmed (the start of the persistent contact) [s].
  double graspTime() const { return grasp_time_; }

 private:
  GraspDetectorParams p_;
  GraspState state_ = GraspState::kFree;
  double since_ = 0.0, grasp_time_ = 0.0;
};

struct MassObserverParams {
  double mass_kg = 1.379;  ///< m_a
  double gain = 10.0;      ///< c of Eq. (4): time constant m_a / c
  double g = 9.81;
  double max_payload_kg = 2.0;  ///< estimates are clamped to [0, max]
  std::string validate() const;
};

/// DOBm, Eq. (4) in its physically consistent form (REFERENCE.md): with f_w = a + g e3 = R f,
/// d/dt(m^_o) g = (c / m_a) e3 . (R T e3 - m_a f_w - m^_o f_w). As printed, Eq. (4) has
/// m_a a - m_a g e3; that equals the consistent residual only in hover (a = 0).
class MassObserver {
 public:
  explicit MassObserver(const MassObserverParams& p = {}) : p_(p) {}
  /// Starts from the vision prior m~_o (Eq. 3).
  void reset(double prior_mass_kg) { m_ = prior_mass_kg; }
  /// One step over dt from the previous sample; holds on non-finite input.
  bool update(const ThrustSample& s, double thrust_coefficient, double dt_s);
  double mass() const { return m_; }

 private:
  MassObserverParams p_;
  double m_ = 0.0;
};

/// Beyond the paper: the vision prior and the DOB measurement fused by their variances (a scalar
/// Kalman filter on m_o) instead of the prior being overwritten by Eq. (4)'s fixed-gain observer.
/// The state starts at the prior m~_o with its variance (from the density range of the
/// knowledge base or the VLM); each sample measures z = e3.(R T e3) / (e3.f_w) - m_a (the mass
/// the consistent residual of Eq. 4 would make zero), with a variance estimated online from the
/// innovations; process noise lets it follow a change (a spilled load, a release).
struct MassFusionParams {
  double mass_kg = 1.379;           ///< m_a
  double min_vertical_accel = 4.0;  ///< e3.f_w below this (free fall) gives no measurement [m/s^2]
  double process_noise_kg2_s = 1e-6;   ///< Q: random walk of m_o, 1 g/sqrt(s) [(kg)^2/s]
  double initial_meas_var_kg2 = 1e-3;  ///< R before the innovations have told it [(kg)^2]
  double meas_var_time_s = 1.0;        ///< averaging time of the online R [s]
  double max_payload_kg = 2.0;
  /// The load comes on over the first moments of the grasp (the object still partly on the
  /// table): for this long after the load first showed, the state keeps the prior's variance,
  /// so the filter follows the measurement instead of settling on a half-lifted reading [s].
  /// Counted from the load's first showing (reset's load_on_for_s) when the object is off the
  /// table by the confirmation (the detector confirms only after its 0.5 s persistence).
  double load_ramp_s = 0.5;
  /// While a servo turns faster than this, and for hold_settle_s after, the state holds: a fast
  /// arm motion (the retraction before Task 2's gate: 2.9 rad/s one sample after it starts, up
  /// to 7 rad/s) accelerates the payload against the body, which reads as a load change of over
  /// 50 % that is not one. Table II's slow sweep (10 cm/s, up to 1.02 rad/s) stays below it. The
  /// joint states come a sample late, so the hold also takes back the sample before it [rad/s].
  double hold_arm_speed_rad_s = 1.5;
  double hold_settle_s = 0.15;  ///< [s]
  std::string validate() const;
};

class MassFusion {
 public:
  explicit MassFusion(const MassFusionParams& p = {}) : p_(p) {}
  /// Starts from the prior and its standard deviation [kg]; load_on_for_s: how long the load
  /// has shown already (the grasp detector's persistence before it confirmed) [s].
  void reset(double prior_mass_kg, double prior_stddev_kg, double load_on_for_s = 0.0);
  /// One sample; false (and the estimate held) on non-finite input, free fall or a moving arm.
  bool update(const ThrustSample& s, double thrust_coefficient, double dt_s);
  double mass() const { return m_; }
  double variance() const { return P_; }
  double measurementVariance() const { return R_; }

 private:
  MassFusionParams p_;
  double m_ = 0.0, P_ = 0.0, R_ = 0.0, P0_ = 0.0, t_ = 0.0;
  double hold_until_s_ = -1e300;
  double prev_m_ = 0.0, prev_P_ = 0.0, prev_R_ = 0.0;  // before the latest update
  bool held_ = false;
};

/// Beyond the paper: the object's CoM offset across the body from the residual torque. In a
/// level hover the rotors balance gravity's torque about O_B, so the rotor torque that appears
/// with the load, d tau = tau(loaded) - tau(unloaded hover before the grasp), is -r x m_o g:
/// r_x = -d tau_y / (m_o g), r_y = d tau_x / (m_o g) (^B r of the object's CoM). Both torques are
/// averaged over quiet hover only (level, slow, unaccelerated: no inertial torques), and the
/// loaded one is frozen once it has seen enough; the vertical offset is unobservable this way
/// and stays with the box geometry.
struct ComOffsetParams {
  double baseline_time_s = 1.0;  ///< averaging of the unloaded hover's torque [s]
  double loaded_time_s = 0.2;    ///< averaging after the grasp [s]
  double settle_s = 0.1;         ///< ignored after the grasp (the lift transient) [s]
  double max_tilt_rad = 0.15;    ///< samples tilted more are not "level hover" [rad]
  double max_rate_rad_s = 0.2;   ///< ... nor those turning faster [rad/s]
  double max_accel_m_s2 = 0.6;   ///< ... nor those accelerating more [m/s^2]
  double freeze_after_s = 2.0;   ///< the held object does not move: stop after this much [s]
  double max_offset_m = 0.05;    ///< larger offsets are refused (clamped) [m]
  double min_mass_kg = 0.05;     ///< lighter loads give too little torque [kg]
  double min_offset_m = 0.004;   ///< smaller offsets are within the noise: the grasp is centred [m]
  double g = 9.81;
  std::string validate() const;
};

class ComOffsetEstimator {
 public:
  explicit ComOffsetEstimator(const ComOffsetParams& p = {}) : p_(p) {}
  /// Unloaded hover: body torque of the rotors [N m] and the attitude.
  bool updateUnloaded(const Eigen::Vector3d& torque_b, const Eigen::Matrix3d& R_wb,
                      const Eigen::Vector3d& omega_b, const Eigen::Vector3d& accel_w, double dt_s);
  /// The grasp: from now on the load is on.
  void startLoaded();
  /// Loaded: the torque and the current object-mass estimate.
  bool updateLoaded(const Eigen::Vector3d& torque_b, const Eigen::Matrix3d& R_wb,
                    const Eigen::Vector3d& omega_b, const Eigen::Vector3d& accel_w, double mass_kg,
                    double dt_s);
  /// ^B (r_x, r_y) of the object's CoM, once settled and averaged over a full window.
  bool ready() const { return ready_; }
  /// Ready and clearly off the centre line (above min_offset_m): worth using over the geometry.
  bool significant() const { return ready_ && offset_.norm() > p_.min_offset_m; }
  Eigen::Vector2d offset() const { return offset_; }

 private:
  bool quiet(const Eigen::Matrix3d& R, const Eigen::Vector3d& w, const Eigen::Vector3d& a) const;
  ComOffsetParams p_;
  Eigen::Vector2d base_ = Eigen::Vector2d::Zero(), loaded_ = Eigen::Vector2d::Zero();
  Eigen::Vector2d offset_ = Eigen::Vector2d::Zero();
  double base_s_ = 0.0, loaded_s_ = 0.0, since_grasp_s_ = 0.0;
  bool ready_ = false;
};

struct ThrustCalibrationParams {
  double mass_kg = 1.379;
  double max_speed_m_s = 0.2;    ///< hover window: |v| below
  double max_accel_m_s2 = 0.5;   ///< and |a| below
  double time_constant_s = 2.0;  ///< averaging of the estimate
  std::string validate() const;
};

/// In-situ c_T while hovering unloaded (paper Sec. III-B): in quasi-static hover without an
/// external force, m_a f_z = c_T sum(w^2), so c_T = m_a f_z / sum(w^2), averaged.
class ThrustCalibrator {
 public:
  ThrustCalibrator(const ThrustCalibrationParams& p, double initial_c_T)
      : p_(p), c_T_(initial_c_T) {}
  /// Feeds one sample with the world velocity and acceleration; returns true if it was used.
  bool update(const ThrustSample& s, const Eigen::Vector3d& v_w, const Eigen::Vector3d& a_w,
              double dt_s);
  double thrustCoefficient() const { return c_T_; }
  double hoverSeconds() const { return hover_s_; }

 private:
  ThrustCalibrationParams p_;
  double c_T_;
  double hover_s_ = 0.0;
};

}  // namespace flyaware
