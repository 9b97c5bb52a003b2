#include "flyaware/mavlink/px4_vehicle.h"

#include <algorithm>
#include <cmath>

namespace flyaware::px4 {
namespace {

using mavlink::Fields;

double num(const Fields& f, const std::string& name, std::size_t i = 0) {
  const auto it = f.numbers.find(name);
  return it != f.numbers.end() && i < it->second.size() ? it->second[i] : 0.0;
}

void putVector(Fields& f, const char* x, const char* y, const char* z, const Eigen::Vector3d& v) {
  f.numbers[x] = {v.x()};
  f.numbers[y] = {v.y()};
  f.numbers[z] = {v.z()};
}

}  // namespace

Px4Vehicle::Px4Vehicle(VehicleConfig config) : config_(std::move(config)) {
  armed_ = config_.armed_at_start;
  if (config_.offboard_at_start)
    main_mode_ = kPx4MainModeOffboard;
}

std::vector<std::uint8_t> Px4Vehicle::frame(const char* name, const Fields& f) {
  return mavlink::encodeFrame(*mavlink::find(name), f, seq_++, config_.sysid, config_.compid);
}

void Px4Vehicle::receive(const std::uint8_t* data, std::size_t n, double now_s) {
  for (const mavlink::Frame& f : parser_.feed(data, n))
    handle(f, now_s);
}

void Px4Vehicle::paramValue(int index) {
  Fields f;
  f.text["param_id"] = Px4Link::kGainParams[index];
  f.numbers["param_value"] = {static_cast<float>(gains_[index])};
  f.numbers["param_type"] = {double(kMavParamTypeReal32)};
  f.numbers["param_count"] = {3};
  f.numbers["param_index"] = {double(index)};
  const auto bytes = frame("PARAM_VALUE", f);
  out_.insert(out_.end(), bytes.begin(), bytes.end());
}

void Px4Vehicle::handle(const mavlink::Frame& fr, double /*now_s*/) {
  const mavlink::MessageDef* def = mavlink::find(fr.msgid);
  const Fields f = mavlink::decodePayload(*def, fr.payload);
  const std::string& name = def->name;
  const auto to_us = [&] {
    return static_cast<int>(num(f, "target_system")) == config_.sysid &&
           (static_cast<int>(num(f, "target_component")) == config_.compid ||
            num(f, "target_component") == 0);
  };
  const auto param_index = [&]() -> int {
    const auto it = f.text.find("param_id");
    if (it == f.text.end())
      return -1;
    const auto p = std::find(Px4Link::kGainParams.begin(), Px4Link::kGainParams.end(), it->second);
    return p == Px4Link::kGainParams.end() ? -1
                                           : static_cast<int>(p - Px4Link::kGainParams.begin());
  };
  if (name == "SET_ATTITUDE_TARGET" && to_us()) {
    const Eigen::Quaterniond q(num(f, "q", 0), num(f, "q", 1), num(f, "q", 2), num(f, "q", 3));
    const Eigen::Vector3d w(num(f, "body_roll_rate"), num(f, "body_pitch_rate"),
                            num(f, "body_yaw_rate"));
    const double thrust = num(f, "thrust");
    const auto mask = static_cast<int>(num(f, "type_mask"));
    const bool rates = (mask & kTypeMaskAttitudeIgnore) != 0;
    const bool usable = rates ? w.allFinite() : q.coeffs().allFinite() && q.norm() > 1e-6;
    if (!usable || !std::isfinite(thrust))
      return;  // PX4 drops a setpoint it cannot use
    setpoint_.valid = true;
    setpoint_.t_s = 1e-3 * num(f, "time_boot_ms");
    setpoint_.rates = rates;
    if (rates)
      setpoint_.rates_flu = fluToFrd(w);
    else
      setpoint_.q_enu_flu = nedFrdToEnuFlu(q);
    setpoint_.thrust_n = std::clamp(thrust, 0.0, 1.0) * config_.max_thrust_n;
  } else if (name == "ODOMETRY") {
    const Eigen::Quaterniond q(num(f, "q", 0), num(f, "q", 1), num(f, "q", 2), num(f, "q", 3));
    const Eigen::Vector3d p(num(f, "x"), num(f, "y"), num(f, "z"));
    const Eigen::Vector3d v(num(f, "vx"), num(f, "vy"), num(f, "vz"));
    const Eigen::Vector3d w(num(f, "rollspeed"), num(f, "pitchspeed"), num(f, "yawspeed"));
    if (!q.coeffs().allFinite() || q.norm() < 1e-6 || !p.allFinite() || !v.allFinite() ||
        !w.allFinite())
      return;
    mocap_.t_s = 1e-6 * num(f, "time_usec");
    mocap_.q_enu_flu = nedFrdToEnuFlu(q);
    mocap_.p_enu = enuToNed(p);
    mocap_.v_flu = fluToFrd(v);
    mocap_.w_flu = fluToFrd(w);
    have_mocap_ = true;
  } else if (name == "PARAM_REQUEST_READ" && to_us()) {
    if (const int i = param_index(); i >= 0)
      paramValue(i);
  } else if (name == "PARAM_SET" && to_us()) {
    const int i = param_index();
    if (i < 0)
      return;
    const double v = num(f, "param_value");
    // PX4 refuses a value outside the parameter's range and answers with the one it keeps.
    if (std::isfinite(v) && v >= config_.param_min && v <= config_.param_max) {
      gains_[i] = static_cast<float>(v);
      ++param_writes_;
    }
    paramValue(i);
  } else if (name == "COMMAND_LONG" && to_us()) {
    const auto cmd = static_cast<int>(num(f, "command"));
    std::uint8_t result = kMavResultAccepted;
    if (cmd == kMavCmdComponentArmDisarm)
      armed_ = num(f, "param1") > 0.5;
    else if (cmd == kMavCmdDoSetMode)
      main_mode_ = static_cast<std::uint32_t>(num(f, "param2"));
    else if (cmd == kMavCmdNavLand)
      main_mode_ = 4;  // AUTO (its land sub-mode)
    else
      result = 3;  // MAV_RESULT_UNSUPPORTED
    Fields ack;
    ack.numbers["command"] = {double(cmd)};
    ack.numbers["result"] = {double(result)};
    ack.numbers["target_system"] = {double(fr.sysid)};
    ack.numbers["target_component"] = {double(fr.compid)};
    const auto bytes = frame("COMMAND_ACK", ack);
    out_.insert(out_.end(), bytes.begin(), bytes.end());
  }
}

std::vector<std::uint8_t> Px4Vehicle::poll(double now_s) {
  if (now_s - last_heartbeat_s_ >= config_.heartbeat_period_s) {
    last_heartbeat_s_ = now_s;
    Fields f;
    f.numbers["type"] = {2};        // MAV_TYPE_QUADROTOR
    f.numbers["autopilot"] = {12};  // MAV_AUTOPILOT_PX4
    f.numbers["base_mode"] = {
        double((armed_ ? kMavModeFlagSafetyArmed : 0) | kMavModeFlagCustomModeEnabled)};
    f.numbers["custom_mode"] = {double(main_mode_ << 16)};
    f.numbers["system_status"] = {double(kMavStateActive)};
    f.numbers["mavlink_version"] = {3};
    const auto bytes = frame("HEARTBEAT", f);
    out_.insert(out_.end(), bytes.begin(), bytes.end());
  }
  return std::exchange(out_, {});
}

std::vector<std::uint8_t> Px4Vehicle::imu(double t_s, const Eigen::Vector3d& accel_flu,
                                          const Eigen::Vector3d& gyro_flu) {
  Fields f;
  f.numbers["time_usec"] = {std::round(1e6 * t_s)};
  putVector(f, "xacc", "yacc", "zacc", fluToFrd(accel_flu));
  putVector(f, "xgyro", "ygyro", "zgyro", fluToFrd(gyro_flu));
  f.numbers["fields_updated"] = {0x3f};  // accelerometer and gyroscope
  return frame("HIGHRES_IMU", f);
}

std::vector<std::uint8_t> Px4Vehicle::attitude(double t_s, const Eigen::Quaterniond& q_enu_flu,
                                               const Eigen::Vector3d& rates_flu) {
  const Eigen::Quaterniond q = enuFluToNedFrd(q_enu_flu);
  Fields f;
  f.numbers["time_boot_ms"] = {std::round(1e3 * t_s)};
  f.numbers["q1"] = {q.w()};
  f.numbers["q2"] = {q.x()};
  f.numbers["q3"] = {q.y()};
  f.numbers["q4"] = {q.z()};
  putVector(f, "rollspeed", "pitchspeed", "yawspeed", fluToFrd(rates_flu));
  return frame("ATTITUDE_QUATERNION", f);
}

std::vector<std::uint8_t> Px4Vehicle::odometry(const Odometry& o) {
  const Eigen::Quaterniond q = enuFluToNedFrd(o.q_enu_flu);
  Fields f;
  f.numbers["time_usec"] = {std::round(1e6 * o.t_s)};
  f.numbers["frame_id"] = {double(kMavFrameLocalNed)};
  f.numbers["child_frame_id"] = {double(kMavFrameBodyFrd)};
  putVector(f, "x", "y", "z", enuToNed(o.p_enu));
  f.numbers["q"] = {q.w(), q.x(), q.y(), q.z()};
  putVector(f, "vx", "vy", "vz", fluToFrd(o.v_flu));
  putVector(f, "rollspeed", "pitchspeed", "yawspeed", fluToFrd(o.w_flu));
  std::vector<double> unknown(21, 0.0);
  unknown[0] = NAN;
  f.numbers["pose_covariance"] = unknown;
  f.numbers["velocity_covariance"] = unknown;
  f.numbers["estimator_type"] = {8};  // MAV_ESTIMATOR_TYPE_AUTOPILOT: the autopilot's own estimate
  return frame("ODOMETRY", f);
}

std::vector<std::uint8_t> Px4Vehicle::esc(double t_s, const std::array<double, 4>& speed_rad_s) {
  Fields f;
  f.numbers["index"] = {0};
  f.numbers["time_usec"] = {std::round(1e6 * t_s)};
  std::vector<double> rpm(4, 0.0);
  for (int i = 0; i < 4; ++i)
    if (config_.esc_order[i] >= 0 && config_.esc_order[i] < 4)
      rpm[config_.esc_order[i]] = std::round(speed_rad_s[i] * 60.0 / (2.0 * M_PI));
  f.numbers["rpm"] = rpm;
  return frame("ESC_STATUS", f);
}

}  // namespace flyaware::px4
