// The angular-rate PID of PX4 v1.14 (mc_rate_control / lib/rate_control) and its inertia-aware
// gain scheduling (IAGS, Eq. 10-11): tau = (K_p w_e + K_i int(w_e) + K_d d/dt w_e) K_k, or K_k
// applied as PX4 applies MC_*RATE_K (on the gains; iags_form). Four options select PX4 v1.14's
// own handling of dt, NaN, the derivative filter and start-up where ours differs.
#pragma once

#include <Eigen/Core>
#include <string>

namespace flyaware {

/// How K_k enters: the paper's Eq. (11) multiplies the whole PID, stored integral included;
/// PX4's MC_*RATE_K multiplies the P, I and D gains, so it scales new integral increments only
/// and the integral limit holds on the scaled integral.
enum class IagsForm { kPaper, kPx4Param };
/// A dt outside [min_dt_s, max_dt_s]: refused (the last output held), or constrained to PX4's
/// [0.125 ms, 20 ms] and used.
enum class DtHandling { kHold, kPx4Clamp };
/// A non-finite rate or setpoint: all three axes hold the last output, or (PX4) the axis outputs 0
/// and keeps its integral and filter state, the others run on.
enum class NanHandling { kHold, kPx4PerAxis };
/// The D term's angular acceleration: first-order low-pass with alpha from each dt, or (PX4's
/// VehicleAngularVelocity) from the sample interval (constrained to 20 us-20 ms) with alpha fixed
/// from gyro_rate_hz.
enum class DerivativeFilter { kPerDt, kPx4 };
/// The first sample: only remembered (no derivative), or (PX4) differentiated against 0.
enum class Startup { kSkipFirst, kPx4Zero };

/// PX4 v1.14 defaults; gains act on normalized torque, torque_scale_nm maps it to N m.
struct RateControlParams {
  Eigen::Vector3d P = Eigen::Vector3d(0.15, 0.15, 0.2);  ///< MC_*RATE_P [1/(rad/s)]
  Eigen::Vector3d I = Eigen::Vector3d(0.2, 0.2, 0.1);    ///< MC_*RATE_I [1/rad]
  Eigen::Vector3d D =
      Eigen::Vector3d(0.003, 0.003, 0.0);        ///< MC_*RATE_D [s/rad], on the measurement
  Eigen::Vector3d FF = Eigen::Vector3d::Zero();  ///< MC_*RATE_FF
  Eigen::Vector3d K = Eigen::Vector3d::Ones();   ///< MC_*RATE_K (static part)
  Eigen::Vector3d integrator_limit = Eigen::Vector3d::Constant(0.3);  ///< MC_*R_INT_LIM
  /// Normalized torque 1 in N m per axis (the airframe's torque authority, from the mixer).
  Eigen::Vector3d torque_scale_nm = Eigen::Vector3d(1.93, 1.93, 0.36);
  double dgyro_cutoff_hz = 30.0;  ///< IMU_DGYRO_CUTOFF: low-pass of the angular acceleration
  double min_dt_s = 1e-4;         ///< dt guard: updates outside [min, max] hold the last output
  double max_dt_s = 0.05;
  IagsForm iags_form = IagsForm::kPaper;                   ///< rate.iags_form
  DtHandling dt_handling = DtHandling::kHold;              ///< rate.dt_handling
  NanHandling nan_handling = NanHandling::kHold;           ///< rate.nan_handling
  DerivativeFilter derivative = DerivativeFilter::kPerDt;  ///< rate.derivative
  Startup startup = Startup::kSkipFirst;                   ///< rate.startup
  double gyro_rate_hz = 1000.0;  ///< the IMU's sample rate (the px4 derivative filter's alpha)

  /// PX4 v1.14's semantics for dt, NaN, the derivative and start-up (iags_form unchanged).
  void usePx4Semantics();

  /// Empty when valid, else a message naming the field.
  std::string validate() const;
};

/// What the last update did.
struct RateControlStatus {
  bool holding = false;         ///< the input was invalid: the last good output was held
  unsigned zeroed_axes = 0;     ///< px4_per_axis: axes sent as 0 in the last update (bit mask)
  unsigned invalid_inputs = 0;  ///< invalid updates since construction
  Eigen::Vector3d integral = Eigen::Vector3d::Zero();  ///< int(K_i w_e), normalized torque
};

/// PID on the rate error with D on the measured angular acceleration, integrator limits and
/// anti-windup (frozen in a saturated direction, scaled by max(0, 1 - (e / 400 deg/s)^2)).
/// Never throws; non-finite input or a bad dt holds the last good output.
class RateController {
 public:
  explicit RateController(const RateControlParams& params = {});

  /// Mixer saturation per axis, from the previous cycle (anti-windup).
  void setSaturation(const Eigen::Vector3d& positive, const Eigen::Vector3d& negative);

  /// One update: measured rate and setpoint [rad/s], dt [s], landed (integrator frozen) and the
  /// gain schedule diag(K_k) (Eq. 14; ones for the PX4 baseline). Returns the torque [N m].
  Eigen::Vector3d update(const Eigen::Vector3d& rate_rad_s, const Eigen::Vector3d& rate_sp_rad_s,
                         double dt_s, bool landed,
                         const Eigen::Vector3d& kk_diag = Eigen::Vector3d::Ones());

  void resetIntegral();
  const RateControlStatus& status() const { return status_; }
  const RateControlParams& params() const { return params_; }
  /// The filtered angular acceleration used by the D term [rad/s^2].
  const Eigen::Vector3d& angularAcceleration() const { return accel_; }

 private:
  RateControlParams params_;
  RateControlStatus status_;
  Eigen::Vector3d integral_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d accel_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d last_rate_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d last_output_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d sat_pos_ = Eigen::Vector3d::Zero(), sat_neg_ = Eigen::Vector3d::Zero();
  bool have_rate_ = false;
};

}  // namespace flyaware
