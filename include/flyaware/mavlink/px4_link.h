// The onboard side of the link to a PX4 v1.14 flight controller over MAVLink 2 (ROS-free; the
// px4_bridge node moves its bytes and converts its data to and from messages). It keeps the link
// (HEARTBEAT both ways, a watchdog on PX4's), arms and switches to OFFBOARD on request when every
// input is alive (COMMAND_LONG, answered by COMMAND_ACK and seen in PX4's HEARTBEAT), writes the
// IAGS gains K_k as MC_ROLLRATE_K, MC_PITCHRATE_K and MC_YAWRATE_K (PARAM_SET, each write checked
// by PX4's PARAM_VALUE, retried, and given up with an error), restores those parameters to the
// values it found, encodes the attitude setpoint (SET_ATTITUDE_TARGET) and the motion-capture
// odometry (ODOMETRY) and decodes PX4's telemetry (HIGHRES_IMU, ATTITUDE_QUATERNION, ODOMETRY,
// ESC_STATUS).
//
// Frames: the onboard side uses ROS's (REP-103/105: world ENU, body FLU); PX4 uses world NED and
// body FRD. Every vector and quaternion is converted where it crosses the link.
#pragma once

#include <Eigen/Geometry>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "flyaware/mavlink/mavlink.h"

namespace flyaware::px4 {

/// World ENU <-> NED (the same swap both ways).
Eigen::Vector3d enuToNed(const Eigen::Vector3d& v);
/// Body FLU <-> FRD (the same flip both ways).
Eigen::Vector3d fluToFrd(const Eigen::Vector3d& v);
/// The attitude of body FLU in world ENU as the attitude of body FRD in world NED, and back.
Eigen::Quaterniond enuFluToNedFrd(const Eigen::Quaterniond& q);
Eigen::Quaterniond nedFrdToEnuFlu(const Eigen::Quaterniond& q);

// MAVLink constants the link uses (common.xml, minimal.xml) and PX4's custom modes
// (PX4 v1.14 src/modules/commander/px4_custom_mode.h: main mode in bits 16-23).
constexpr std::uint8_t kMavTypeOnboardController = 18, kMavAutopilotInvalid = 8;
constexpr std::uint8_t kMavStateActive = 4, kMavModeFlagSafetyArmed = 128;
constexpr std::uint8_t kMavModeFlagCustomModeEnabled = 1;
constexpr std::uint16_t kMavCmdComponentArmDisarm = 400, kMavCmdDoSetMode = 176,
                        kMavCmdNavLand = 21;
constexpr std::uint8_t kMavResultAccepted = 0, kMavParamTypeReal32 = 9;
constexpr std::uint8_t kMavFrameLocalNed = 1, kMavFrameBodyFrd = 12, kMavFrameLocalFrd = 20;
constexpr std::uint8_t kMavEstimatorTypeMocap = 6;
constexpr std::uint32_t kPx4MainModeOffboard = 6;
// SET_ATTITUDE_TARGET's type_mask (ATTITUDE_TARGET_TYPEMASK): the body rates ignored (bits 0-2),
// the attitude ignored (bit 7).
constexpr int kTypeMaskBodyRatesIgnore = 7, kTypeMaskAttitudeIgnore = 128;

struct LinkConfig {
  std::uint8_t sysid = 1, compid = 191;              ///< ours (MAV_COMP_ID_ONBOARD_COMPUTER)
  std::uint8_t target_sysid = 1, target_compid = 1;  ///< PX4's (MAV_COMP_ID_AUTOPILOT1)
  double heartbeat_period_s = 1.0;
  double link_timeout_s = 1.5;     ///< no HEARTBEAT from PX4 this long: the link is lost
  double input_timeout_s = 0.5;    ///< an input older than this is not alive
  double param_timeout_s = 0.3;    ///< wait for the PARAM_VALUE of one write (or read)
  int param_tries = 3;             ///< writes (or reads) of one value before giving up
  double command_timeout_s = 0.5;  ///< wait for the COMMAND_ACK of one command
  int command_tries = 3;
  double kk_threshold = 0.02;    ///< relative change of a K_k element that is written
  double kk_min_period_s = 0.2;  ///< at most one write of a parameter per period
  Eigen::Vector3d kk_lower{1.0, 1.0, 1.0}, kk_upper{3.52, 3.79, 1.61};  ///< kk_bounds
  double max_thrust_n = 1.0;                 ///< collective thrust at a normalized thrust of 1
  std::array<int, 4> esc_order{0, 1, 2, 3};  ///< ESC_STATUS index of each mixer rotor
  double time_origin_s = 0.0;  ///< stamps' origin for time_boot_ms (0 in simulated time)
};

/// What the link has decoded from PX4 (onboard frames), each with PX4's time stamp.
struct Imu {
  double t_s = 0.0;
  Eigen::Vector3d accel_flu, gyro_flu;  ///< specific force [m/s^2], body rates [rad/s]
};
struct Attitude {
  double t_s = 0.0;
  Eigen::Quaterniond q_enu_flu;
  Eigen::Vector3d rates_flu;
};
struct Odometry {
  double t_s = 0.0;
  Eigen::Vector3d p_enu, v_flu, w_flu;  ///< velocity in the body frame (nav_msgs's child frame)
  Eigen::Quaterniond q_enu_flu;
};
struct EscSpeeds {
  double t_s = 0.0;
  std::array<double, 4> speed_rad_s{};  ///< mixer rotor order
};

/// The link's state for the operator and the node's status topic.
struct LinkStatus {
  bool link_alive = false, armed = false, offboard = false;
  std::uint32_t px4_custom_mode = 0;
  bool gains_known = false;                   ///< PX4's MC_*RATE_K before the first write read back
  Eigen::Vector3d kk_written{1.0, 1.0, 1.0};  ///< confirmed by PARAM_VALUE
  Eigen::Vector3d kk_original{1.0, 1.0, 1.0};
  std::uint64_t param_writes = 0, param_retries = 0, param_failures = 0;
  std::uint64_t link_losses = 0;
  std::string error;  ///< the latest failure, empty if none
};

class Px4Link {
 public:
  static constexpr std::array<const char*, 3> kGainParams{"MC_ROLLRATE_K", "MC_PITCHRATE_K",
                                                          "MC_YAWRATE_K"};

  explicit Px4Link(LinkConfig config);

  /// Bytes from PX4 at time `now_s` (the node's clock).
  void receive(const std::uint8_t* data, std::size_t n, double now_s);
  void receive(const std::vector<std::uint8_t>& data, double now_s) {
    receive(data.data(), data.size(), now_s);
  }
  /// The frames due at `now_s`: our HEARTBEAT, parameter reads and writes (and their retries),
  /// commands (and theirs). Call it at 50 Hz or more.
  std::vector<std::uint8_t> poll(double now_s);

  /// SET_ATTITUDE_TARGET: the attitude (rates ignored by PX4 with an attitude) and the
  /// collective thrust normalized by config.max_thrust_n (clamped to [0, 1]); time_boot_ms is the
  /// setpoint's stamp since config.time_origin_s. Refused (empty) for a non-finite input.
  std::vector<std::uint8_t> attitudeTarget(const Eigen::Quaterniond& q_enu_flu, double thrust_n,
                                           double stamp_s, double now_s);
  /// SET_ATTITUDE_TARGET with body rates (FLU, sent in FRD) and the collective thrust, the
  /// attitude ignored (type_mask ATTITUDE_IGNORE): PX4 flies only its rate loop, below an
  /// attitude loop on the offboard computer. Refused (empty) for a non-finite input.
  std::vector<std::uint8_t> rateTarget(const Eigen::Vector3d& rates_flu, double thrust_n,
                                       double stamp_s, double now_s);
  /// ODOMETRY of the motion capture for PX4's EKF (MAV_ESTIMATOR_TYPE_MOCAP, pose in NED,
  /// velocity and rates in body FRD). Refused (empty) for a non-finite input.
  std::vector<std::uint8_t> mocapOdometry(const Odometry& odom, double now_s);

  /// The IAGS gains diag(K_k): clamped to the bounds, and written when an element moved by more
  /// than kk_threshold (relative) from the last written one, at most once per kk_min_period_s.
  void setRateGains(const Eigen::Vector3d& kk, double now_s);
  /// Writes PX4's original MC_*RATE_K back (the bridge's exit); restored() once all confirmed
  /// (or given up).
  void restoreGains(double now_s);
  bool restoreDone() const;

  /// The onboard inputs the arming check needs: the setpoints and the motion capture, each
  /// alive when its last one is younger than input_timeout_s.
  void markSetpoint(double now_s) { last_setpoint_s_ = now_s; }
  void markMocap(double now_s) { last_mocap_s_ = now_s; }
  /// Why arming is refused now (empty: every input alive).
  std::string armBlocker(double now_s) const;
  /// Arm and switch to OFFBOARD; false (with the reason in status().error) if an input is dead.
  bool requestOffboard(double now_s);
  /// Land (MAV_CMD_NAV_LAND): the operator's abort; PX4 disarms on the ground.
  void requestLand(double now_s);

  const LinkStatus& status() const { return status_; }
  const mavlink::FrameParser::Counters& counters() const { return parser_.counters(); }

  /// Telemetry decoded since the last take (oldest first).
  std::vector<Imu> takeImu() { return std::exchange(imu_, {}); }
  std::vector<Attitude> takeAttitude() { return std::exchange(attitude_, {}); }
  std::vector<Odometry> takeOdometry() { return std::exchange(odometry_, {}); }
  std::vector<EscSpeeds> takeEsc() { return std::exchange(esc_, {}); }
  /// Failures since the last take (one line each: a given-up write, a refused command, a lost
  /// link), for the node to log.
  std::vector<std::string> takeErrors() { return std::exchange(errors_, {}); }

 private:
  struct Pending {  // a parameter read or write awaiting PARAM_VALUE
    bool active = false, write = false;
    float value = 0.0f;
    double sent_s = -1e9;
    int tries = 0;
  };
  struct Command {  // a COMMAND_LONG awaiting COMMAND_ACK
    bool active = false;
    std::uint16_t id = 0;
    std::array<float, 7> params{};
    double sent_s = -1e9;
    int tries = 0;
  };

  std::vector<std::uint8_t> frame(const char* name, const mavlink::Fields& f);
  std::vector<std::uint8_t> setpointFrame(const Eigen::Quaterniond& q_ned_frd,
                                          const Eigen::Vector3d& rates_frd, double thrust_n,
                                          double stamp_s, double now_s, int type_mask);
  void handle(const mavlink::Frame& f, double now_s);
  void onParamValue(const mavlink::Fields& f);
  void fail(const std::string& what);
  void startWrite(int axis, float value, double now_s);
  void sendParams(double now_s, std::vector<std::uint8_t>& out);
  void sendCommands(double now_s, std::vector<std::uint8_t>& out);
  void queueCommand(std::uint16_t id, std::array<float, 7> params);

  LinkConfig config_;
  mavlink::FrameParser parser_;
  std::uint8_t seq_ = 0;
  LinkStatus status_;
  double last_heartbeat_in_s_ = -1e9, last_heartbeat_out_s_ = -1e9;
  double last_setpoint_s_ = -1e9, last_mocap_s_ = -1e9, last_imu_s_ = -1e9;
  std::array<Pending, 3> pending_{};
  std::array<bool, 3> original_known_{};
  std::array<double, 3> last_write_s_{-1e9, -1e9, -1e9};
  Eigen::Vector3d kk_wanted_{1.0, 1.0, 1.0};
  bool have_wanted_ = false, restoring_ = false;
  std::array<float, 3> failed_{NAN, NAN, NAN};  // the value of a write given up, per axis
  std::vector<Command> commands_;
  std::vector<Imu> imu_;
  std::vector<Attitude> attitude_;
  std::vector<Odometry> odometry_;
  std::vector<EscSpeeds> esc_;
  std::vector<std::string> errors_;
};

}  // namespace flyaware::px4
