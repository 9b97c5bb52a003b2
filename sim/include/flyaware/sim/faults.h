// Faults the simulator injects in flight (scripts/experiment faults), ROS-free. A schedule is a
// comma-separated list of FAULT@START[:DURATION][=VALUE] (times in seconds of simulated time),
// e.g. "imu_dropout@12.5:0.2,motor_weak@20:5=0.7". A fault without a duration lasts to the end.
//   imu_dropout      no IMU sample published
//   imu_nan          IMU samples of NaN
//   imu_stuck        the IMU repeats the sample of the fault's start
//   odom_dropout     no motion-capture sample
//   odom_delay       each motion-capture sample carries the state VALUE s (default 0.05) old,
//                    stamped when it is sent (a driver that stamps on receipt)
//   esc_lost         no ESC telemetry
//   camera_lost      no camera frame
//   servo_stall      servo VALUE (0-2, default 0) holds where it was at the start
//   suction_loss     the cup lets go of the object and cannot grip for the duration
//   gust             a wind of VALUE m/s (default 5) along +y everywhere
//   motor_weak       rotor 1 gives VALUE (default 0.7) of its thrust
#pragma once

#include <Eigen/Core>
#include <array>
#include <string>
#include <vector>

#include "flyaware/core/result.h"

namespace flyaware::sim {

enum class FaultKind {
  kImuDropout,
  kImuNan,
  kImuStuck,
  kOdomDropout,
  kOdomDelay,
  kEscLost,
  kCameraLost,
  kServoStall,
  kSuctionLoss,
  kGust,
  kMotorWeak
};

const char* faultName(FaultKind k);

struct Fault {
  FaultKind kind = FaultKind::kImuDropout;
  double start_s = 0.0;
  double duration_s = 0.0;  ///< <= 0: to the end
  double value = 0.0;       ///< the fault's magnitude (its default when not given)
  bool activeAt(double t_s) const {
    return t_s >= start_s - 1e-9 && (duration_s <= 0.0 || t_s < start_s + duration_s - 1e-9);
  }
};

/// What the faults active at one tick do.
struct ActiveFaults {
  enum class Imu { kOk, kWithheld, kNan, kStuck };
  Imu imu = Imu::kOk;
  bool mocap_withheld = false, esc_withheld = false, camera_withheld = false;
  double mocap_delay_s = 0.0;
  std::array<double, 4> rotor_thrust_scale{1.0, 1.0, 1.0, 1.0};
  Eigen::Vector3d gust_m_s = Eigen::Vector3d::Zero();
  std::array<bool, 3> servo_stalled{false, false, false};
  bool suction_blocked = false;
  bool any() const;
};

class FaultSchedule {
 public:
  /// Parses the list; errors name the entry and what is wrong with it. "" is no fault.
  static Result<FaultSchedule> parse(const std::string& spec);
  ActiveFaults at(double t_s) const;
  const std::vector<Fault>& faults() const { return faults_; }
  bool empty() const { return faults_.empty(); }

 private:
  std::vector<Fault> faults_;
};

}  // namespace flyaware::sim
