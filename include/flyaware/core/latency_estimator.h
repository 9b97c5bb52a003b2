// How far the odometry lags the IMU, from the body rates both give, ROS-free (SensorFailsafe
// feeds it; rate_controller/status reports it). Motion capture stamps its samples on receipt
// (vrpn_client_ros), so its latency hides in the stamps; the gyro's does not. For each candidate
// lag L in [0, max_lag_s] (steps of step_s) it keeps an exponentially forgotten mean (time
// constant time_constant_s) of |w_odom(t) - w_gyro(t - L)|^2, the gyro averaged over the
// odometry's sample period (average_s) around t - L (up to the latest sample). The lag is the
// candidate of the smallest mean, refined by a parabola through it and its neighbours: the
// temporal-offset estimate of visual-inertial calibration (Kalibr, VINS-Mono), on rates. It is
// valid once a time constant of samples is in and the motion tells the lags apart: the mean over
// the candidates at least min_contrast times the smallest (a hover at rest does not).
#pragma once

#include <Eigen/Core>
#include <deque>
#include <string>
#include <utility>
#include <vector>

namespace flyaware {

struct LatencyEstimatorParams {
  double max_lag_s = 0.1;        ///< the largest lag looked for [s]
  double step_s = 0.005;         ///< between candidate lags [s]
  double time_constant_s = 1.0;  ///< of the forgetting [s]
  double average_s = 0.01;       ///< the gyro averaged over this long (the odometry's period) [s]
  double min_contrast = 2.0;     ///< mean cost over the candidates / smallest, for a valid lag

  std::string validate() const;
};

class LatencyEstimator {
 public:
  explicit LatencyEstimator(const LatencyEstimatorParams& p = {});

  /// A valid gyro sample [rad/s] stamped t_s (samples in time order; an older one is ignored).
  void gyro(double t_s, const Eigen::Vector3d& w);
  /// The odometry's body rates [rad/s] stamped t_s: one update of every candidate's cost, when
  /// the gyro covers [t_s - max_lag_s - average_s / 2, t_s] (not across a gap in it).
  void reference(double t_s, const Eigen::Vector3d& w);

  struct Estimate {
    bool valid = false;
    double lag_s = 0.0;     ///< the odometry's lag behind the gyro [s]
    double contrast = 0.0;  ///< mean cost over the candidates / the smallest
  };
  Estimate estimate() const;

 private:
  /// The mean gyro over (t_s - average_s / 2, t_s + average_s / 2]; false without a sample there.
  bool gyroMean(double t_s, Eigen::Vector3d* mean) const;

  LatencyEstimatorParams p_;
  std::deque<std::pair<double, Eigen::Vector3d>> gyro_;
  std::vector<double> cost_;
  double weight_ = 0.0;  ///< the forgotten sum of the update weights: 1 - exp(-T/time_constant)
  double last_ref_t_ = 0.0;
  bool have_ref_ = false;
};

}  // namespace flyaware
