// What the inner loops fly on when a sensor fails in flight, ROS-free (the rate_controller node
// feeds it; scripts/experiment faults measures it):
// - the IMU missing, non-finite or stuck (the same sample `imu_stuck_samples` times in a row,
//   which a live MEMS IMU never gives): the rate loop runs on the motion capture's body rates,
//   once per odometry sample;
// - the odometry older than `odom_stale_s`: the attitude is the last odometry's, propagated with
//   the gyro (strapdown), velocity and position with the specific force (dead reckoning);
// - the odometry gone for `odom_lost_s`: the attitude target and thrust come from a position hold
//   on the dead-reckoned state, where the odometry was lost; after `odom_descend_s`, a controlled
//   descent at `descent_speed_m_s` (the PX4 failsafe "land without position"), until the
//   odometry is back.
// - the odometry lagging the IMU by more than `odom_latency_warn_s` for `odom_latency_confirm_s`
//   (LatencyEstimator, on the body rates both give): reported; the loops fly on it as it is.
// A sample stamped at t belongs to tick t; every input is checked for finiteness.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <limits>
#include <optional>
#include <string>

#include "flyaware/core/latency_estimator.h"
#include "flyaware/core/position_controller.h"

namespace flyaware {

struct SensorFailsafeParams {
  double imu_timeout_s = 0.005;  ///< no valid IMU sample for this long: the IMU is lost [s]
  int imu_stuck_samples = 5;     ///< this many identical samples in a row: the IMU is stuck
  double odom_stale_s = 0.015;   ///< odometry older: attitude and state dead-reckoned [s]
  double odom_lost_s = 0.1;      ///< odometry older: the dead-reckoning hold flies [s]
  double odom_descend_s = 1.0;   ///< odometry older: the controlled descent [s]
  double descent_speed_m_s = 0.3;
  double odom_latency_warn_s = 0.03;    ///< the odometry's lag behind the IMU reported above [s]
  double odom_latency_confirm_s = 0.5;  ///< ... once above it this long [s]
  LatencyEstimatorParams latency;
  /// The hold's position loop: softer than the mission's (the dead-reckoned state drifts).
  PositionControlParams hold{Eigen::Vector3d(1.5, 1.5, 3.0), Eigen::Vector3d(2.0, 2.0, 3.0),
                             Eigen::Vector3d::Zero()};

  std::string validate() const;
};

/// A motion-capture sample: world position and velocity, attitude (world <- base), body rates.
struct FailsafeOdometry {
  double t_s = 0.0;
  Eigen::Vector3d p_w = Eigen::Vector3d::Zero(), v_w = Eigen::Vector3d::Zero();
  Eigen::Quaterniond q_wb = Eigen::Quaterniond::Identity();
  Eigen::Vector3d w_b = Eigen::Vector3d::Zero();
};

class SensorFailsafe {
 public:
  explicit SensorFailsafe(const SensorFailsafeParams& p = {});

  /// A new odometry sample: the dead-reckoned state restarts from it. False (ignored) when it is
  /// non-finite or older than the last.
  bool odometry(const FailsafeOdometry& o);
  /// An IMU sample: false when refused (non-finite, or stuck); a valid one advances the dead
  /// reckoning to t.
  bool imu(double t_s, const Eigen::Vector3d& gyro_rad_s, const Eigen::Vector3d& accel_m_s2);

  enum class RateSource { kImu, kMocap, kNone };
  /// What tick t flies on.
  struct Inputs {
    RateSource rates_from = RateSource::kNone;
    Eigen::Vector3d rates_rad_s = Eigen::Vector3d::Zero();
    /// The odometry's attitude, or propagated with the gyro since it (stale odometry).
    Eigen::Quaterniond attitude = Eigen::Quaterniond::Identity();
    bool imu_lost = false;
    bool odom_stale = false, odom_lost = false, descending = false;
    /// The mocap rates are a sample newer than the last tick that flew on them (the rate loop
    /// runs at the odometry rate while the IMU is lost).
    bool fresh_mocap = false;
    double imu_lost_since_s = 0.0, odom_lost_since_s = 0.0;  ///< valid while lost
    /// The odometry's lag behind the IMU (LatencyEstimator's latest valid estimate); NaN until
    /// the motion has told it.
    double odom_latency_s = std::numeric_limits<double>::quiet_NaN();
    bool odom_late = false;  ///< that lag above odom_latency_warn_s for odom_latency_confirm_s
  };
  Inputs at(double t_s) const;
  /// Marks the mocap rates of the latest odometry used (Inputs::fresh_mocap).
  void usedMocap();

  /// While the odometry is lost: the hold (then descent) attitude target and thrust for a
  /// vehicle of mass_kg [kg], its yaw that of the attitude when the odometry was lost.
  ThrustAttitude holdTarget(double t_s, double mass_kg, double dt_s);

  /// Whether the rate loop runs at a tick with these inputs: always on the IMU; without it,
  /// once per odometry sample (fresh mocap rates); otherwise the last command holds.
  static bool loopRuns(const Inputs& in);
  /// What the rate loop tracks at t: `commanded` (the attitude loop's), or while the odometry
  /// is lost the hold's (holdTarget) with no feed-forward rates.
  ThrustAttitude loopTarget(double t_s, const Inputs& in, const ThrustAttitude& commanded,
                            double mass_kg, double dt_s);

  /// "" when every sensor is fine, else what is lost and what flies instead.
  static std::string describe(const Inputs& in);

 private:
  SensorFailsafeParams p_;
  std::optional<FailsafeOdometry> odom_;
  bool mocap_used_ = true;
  // The last valid IMU sample and the stuck detector.
  std::optional<double> imu_t_, seen_t_;
  bool last_valid_ = false;
  Eigen::Vector3d gyro_ = Eigen::Vector3d::Zero(), last_raw_gyro_ = Eigen::Vector3d::Zero(),
                  last_raw_accel_ = Eigen::Vector3d::Zero();
  int repeats_ = 0;
  // The odometry's latency: the latest valid estimate, and since when it has been above
  // odom_latency_warn_s.
  LatencyEstimator latency_;
  std::optional<double> latency_s_, late_since_;
  // Dead reckoning since the last odometry.
  double dr_t_ = 0.0;
  Eigen::Vector3d dr_p_ = Eigen::Vector3d::Zero(), dr_v_ = Eigen::Vector3d::Zero();
  Eigen::Quaterniond dr_q_ = Eigen::Quaterniond::Identity();
  // The hold: where and when the odometry was lost.
  PositionController hold_;
  std::optional<FlatReference> hold_ref_;
};

}  // namespace flyaware
