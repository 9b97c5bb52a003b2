#include "flyaware/mavlink/px4_link.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace flyaware::px4 {
namespace {

using mavlink::Fields;

// R_ned_enu (= R_enu_ned) and R_flu_frd (= R_frd_flu).
Eigen::Matrix3d enuNed() {
  Eigen::Matrix3d r;
  r << 0, 1, 0, 1, 0, 0, 0, 0, -1;
  return r;
}
Eigen::Matrix3d fluFrd() {
  return Eigen::Vector3d(1, -1, -1).asDiagonal();
}

Eigen::Quaterniond changeFrames(const Eigen::Quaterniond& q) {
  return Eigen::Quaterniond(enuNed() * q.normalized().toRotationMatrix() * fluFrd()).normalized();
}

double num(const Fields& f, const std::string& name, std::size_t i = 0) {
  const auto it = f.numbers.find(name);
  return it != f.numbers.end() && i < it->second.size() ? it->second[i] : 0.0;
}
Eigen::Vector3d vec(const Fields& f, const char* x, const char* y, const char* z) {
  return {num(f, x), num(f, y), num(f, z)};
}
std::string text(const Fields& f, const std::string& name) {
  const auto it = f.text.find(name);
  return it != f.text.end() ? it->second : std::string();
}
bool finite(const Eigen::Vector3d& v) {
  return v.allFinite();
}
bool finite(const Eigen::Quaterniond& q) {
  return q.coeffs().allFinite() && q.norm() > 1e-6;
}

// A confirmed write: PX4 stores a float, so the answer equals the float we sent.
bool sameFloat(double a, float b) {
  return std::abs(a - b) <= 1e-6 * std::max(1.0, std::abs(a));
}

std::string fmt(const char* f, const std::string& s, double v) {
  char buf[160];
  std::snprintf(buf, sizeof buf, f, s.c_str(), v);
  return buf;
}

}  // namespace

Eigen::Vector3d enuToNed(const Eigen::Vector3d& v) {
  return {v.y(), v.x(), -v.z()};
}
Eigen::Vector3d fluToFrd(const Eigen::Vector3d& v) {
  return {v.x(), -v.y(), -v.z()};
}
Eigen::Quaterniond enuFluToNedFrd(const Eigen::Quaterniond& q) {
  return changeFrames(q);
}
Eigen::Quaterniond nedFrdToEnuFlu(const Eigen::Quaterniond& q) {
  return changeFrames(q);
}

Px4Link::Px4Link(LinkConfig config) : config_(std::move(config)) {}

std::vector<std::uint8_t> Px4Link::frame(const char* name, const Fields& f) {
  return mavlink::encodeFrame(*mavlink::find(name), f, seq_++, config_.sysid, config_.compid);
}

void Px4Link::fail(const std::string& what) {
  status_.error = what;
  errors_.push_back(what);
}

void Px4Link::receive(const std::uint8_t* data, std::size_t n, double now_s) {
  for (const mavlink::Frame& f : parser_.feed(data, n))
    if (f.sysid == config_.target_sysid)
      handle(f, now_s);
}

void Px4Link::handle(const mavlink::Frame& fr, double now_s) {
  const mavlink::MessageDef* def = mavlink::find(fr.msgid);
  const Fields f = mavlink::decodePayload(*def, fr.payload);
  const std::string& name = def->name;
  if (name == "HEARTBEAT") {
    if (fr.compid != config_.target_compid)
      return;
    last_heartbeat_in_s_ = now_s;
    status_.link_alive = true;
    const auto base = static_cast<std::uint32_t>(num(f, "base_mode"));
    status_.px4_custom_mode = static_cast<std::uint32_t>(num(f, "custom_mode"));
    status_.armed = (base & kMavModeFlagSafetyArmed) != 0;
    status_.offboard = (base & kMavModeFlagCustomModeEnabled) != 0 &&
                       ((status_.px4_custom_mode >> 16) & 0xFF) == kPx4MainModeOffboard;
  } else if (name == "PARAM_VALUE") {
    onParamValue(f);
  } else if (name == "COMMAND_ACK") {
    const auto id = static_cast<std::uint16_t>(num(f, "command"));
    if (commands_.empty() || commands_.front().id != id)
      return;
    const auto result = static_cast<int>(num(f, "result"));
    if (result == kMavResultAccepted) {
      commands_.erase(commands_.begin());
    } else if (result != 5) {  // MAV_RESULT_IN_PROGRESS: keep waiting
      fail("PX4 refused command " + std::to_string(id) + " (MAV_RESULT " + std::to_string(result) +
           ")");
      commands_.clear();
    }
  } else if (name == "HIGHRES_IMU") {
    Imu m;
    m.t_s = 1e-6 * num(f, "time_usec");
    m.accel_flu = fluToFrd(vec(f, "xacc", "yacc", "zacc"));
    m.gyro_flu = fluToFrd(vec(f, "xgyro", "ygyro", "zgyro"));
    if (finite(m.accel_flu) && finite(m.gyro_flu)) {
      last_imu_s_ = now_s;
      imu_.push_back(m);
    }
  } else if (name == "ATTITUDE_QUATERNION") {
    Attitude a;
    a.t_s = 1e-3 * num(f, "time_boot_ms");
    const Eigen::Quaterniond q(num(f, "q1"), num(f, "q2"), num(f, "q3"), num(f, "q4"));
    a.rates_flu = fluToFrd(vec(f, "rollspeed", "pitchspeed", "yawspeed"));
    if (finite(q) && finite(a.rates_flu)) {
      a.q_enu_flu = nedFrdToEnuFlu(q);
      attitude_.push_back(a);
    }
  } else if (name == "ODOMETRY") {
    Odometry o;
    o.t_s = 1e-6 * num(f, "time_usec");
    const Eigen::Quaterniond q(num(f, "q", 0), num(f, "q", 1), num(f, "q", 2), num(f, "q", 3));
    const Eigen::Vector3d p = vec(f, "x", "y", "z"), v = vec(f, "vx", "vy", "vz");
    o.w_flu = fluToFrd(vec(f, "rollspeed", "pitchspeed", "yawspeed"));
    const auto frame_id = static_cast<int>(num(f, "frame_id"));
    const auto child = static_cast<int>(num(f, "child_frame_id"));
    if (!finite(q) || !finite(p) || !finite(v) || !finite(o.w_flu) ||
        (frame_id != kMavFrameLocalNed && frame_id != kMavFrameLocalFrd))
      return;
    o.q_enu_flu = nedFrdToEnuFlu(q);
    o.p_enu = enuToNed(p);
    // The velocity in the frame child_frame_id names: the body (FRD) or the local frame.
    o.v_flu = child == kMavFrameBodyFrd ? fluToFrd(v) : o.q_enu_flu.inverse() * enuToNed(v);
    odometry_.push_back(o);
  } else if (name == "ESC_STATUS") {
    EscSpeeds e;
    e.t_s = 1e-6 * num(f, "time_usec");
    const auto first = static_cast<int>(num(f, "index"));
    for (int i = 0; i < 4; ++i) {
      const int k = config_.esc_order[i] - first;
      if (k < 0 || k >= 4)
        return;  // this message carries other ESCs (index 4-7)
      e.speed_rad_s[i] = num(f, "rpm", k) * 2.0 * M_PI / 60.0;
    }
    esc_.push_back(e);
  }
}

void Px4Link::onParamValue(const Fields& f) {
  const std::string id = text(f, "param_id");
  const auto it = std::find(kGainParams.begin(), kGainParams.end(), id);
  if (it == kGainParams.end())
    return;
  const auto axis = static_cast<int>(it - kGainParams.begin());
  const double value = num(f, "param_value");
  if (!std::isfinite(value))
    return;
  Pending& p = pending_[axis];
  if (p.active && !p.write) {
    status_.kk_original[axis] = value;
    original_known_[axis] = true;
    status_.gains_known =
        std::all_of(original_known_.begin(), original_known_.end(), [](bool b) { return b; });
    p.active = false;
  } else if (p.active && sameFloat(value, p.value)) {
    ++status_.param_writes;
    p.active = false;
  }
  // Whatever PX4 reports is what it flies (an answer that does not confirm a write included:
  // the write is sent again when its wait is over).
  if (original_known_[axis])
    status_.kk_written[axis] = value;
}

void Px4Link::setRateGains(const Eigen::Vector3d& kk, double /*now_s*/) {
  if (!finite(kk) || restoring_)
    return;
  kk_wanted_ = kk.cwiseMax(config_.kk_lower).cwiseMin(config_.kk_upper);
  have_wanted_ = true;
}

void Px4Link::restoreGains(double /*now_s*/) {
  restoring_ = true;
  have_wanted_ = status_.gains_known;
  kk_wanted_ = status_.kk_original;
}

bool Px4Link::restoreDone() const {
  if (!restoring_ || !status_.gains_known)
    return restoring_;
  for (int i = 0; i < 3; ++i)
    if (pending_[i].active || !sameFloat(status_.kk_original[i], status_.kk_written[i]))
      return false;
  return true;
}

void Px4Link::startWrite(int axis, float value, double now_s) {
  Pending& p = pending_[axis];
  p = Pending{true, true, value, -1e9, 0};
  last_write_s_[axis] = now_s;
}

void Px4Link::sendParams(double now_s, std::vector<std::uint8_t>& out) {
  for (int i = 0; i < 3; ++i) {
    Pending& p = pending_[i];
    if (!p.active && !original_known_[i] && now_s - p.sent_s >= 2.0)
      p = Pending{true, false, 0.0f, -1e9, 0};  // read PX4's value first (to restore it later)
    if (!p.active && original_known_[i] && have_wanted_) {
      const double written = status_.kk_written[i], want = kk_wanted_[i];
      const double change = std::abs(want - written) / std::max(1e-6, std::abs(written));
      const bool due = restoring_ ? !sameFloat(want, static_cast<float>(written))
                                  : change > config_.kk_threshold &&
                                        now_s - last_write_s_[i] >= config_.kk_min_period_s &&
                                        !sameFloat(want, failed_[i]);
      if (due)
        startWrite(i, static_cast<float>(want), now_s);
    }
    if (!p.active || now_s - p.sent_s < config_.param_timeout_s)
      continue;
    if (p.tries >= config_.param_tries) {
      if (p.write) {
        ++status_.param_failures;
        failed_[i] = p.value;
        fail(fmt("PARAM_SET %s = %.4f not confirmed by PX4's PARAM_VALUE; gave up", kGainParams[i],
                 p.value));
        if (restoring_)
          status_.kk_original[i] = status_.kk_written[i];  // nothing more to restore
      } else {
        fail(fmt("PARAM_REQUEST_READ %s not answered by PX4 (%.0f tries); retrying in 2 s",
                 kGainParams[i], double(p.tries)));
      }
      p.active = false;
      continue;
    }
    if (p.tries > 0)
      ++status_.param_retries;
    ++p.tries;
    p.sent_s = now_s;
    Fields f;
    f.numbers["target_system"] = {double(config_.target_sysid)};
    f.numbers["target_component"] = {double(config_.target_compid)};
    f.text["param_id"] = kGainParams[i];
    if (p.write) {
      f.numbers["param_value"] = {p.value};
      f.numbers["param_type"] = {double(kMavParamTypeReal32)};
      const auto bytes = frame("PARAM_SET", f);
      out.insert(out.end(), bytes.begin(), bytes.end());
    } else {
      f.numbers["param_index"] = {-1.0};
      const auto bytes = frame("PARAM_REQUEST_READ", f);
      out.insert(out.end(), bytes.begin(), bytes.end());
    }
  }
}

void Px4Link::queueCommand(std::uint16_t id, std::array<float, 7> params) {
  Command c;
  c.active = true;
  c.id = id;
  c.params = params;
  commands_.push_back(c);
}

void Px4Link::sendCommands(double now_s, std::vector<std::uint8_t>& out) {
  if (commands_.empty())
    return;
  Command& c = commands_.front();
  if (now_s - c.sent_s < config_.command_timeout_s)
    return;
  if (c.tries >= config_.command_tries) {
    fail("COMMAND_LONG " + std::to_string(c.id) + " not acknowledged by PX4; gave up");
    commands_.clear();
    return;
  }
  ++c.tries;
  c.sent_s = now_s;
  Fields f;
  f.numbers["target_system"] = {double(config_.target_sysid)};
  f.numbers["target_component"] = {double(config_.target_compid)};
  f.numbers["command"] = {double(c.id)};
  f.numbers["confirmation"] = {double(c.tries - 1)};
  for (int k = 0; k < 7; ++k)
    f.numbers["param" + std::to_string(k + 1)] = {c.params[k]};
  const auto bytes = frame("COMMAND_LONG", f);
  out.insert(out.end(), bytes.begin(), bytes.end());
}

std::vector<std::uint8_t> Px4Link::poll(double now_s) {
  std::vector<std::uint8_t> out;
  if (now_s - last_heartbeat_out_s_ >= config_.heartbeat_period_s) {
    last_heartbeat_out_s_ = now_s;
    Fields f;
    f.numbers["type"] = {double(kMavTypeOnboardController)};
    f.numbers["autopilot"] = {double(kMavAutopilotInvalid)};
    f.numbers["system_status"] = {double(kMavStateActive)};
    f.numbers["mavlink_version"] = {3.0};
    out = frame("HEARTBEAT", f);
  }
  if (status_.link_alive && now_s - last_heartbeat_in_s_ > config_.link_timeout_s) {
    status_.link_alive = status_.armed = status_.offboard = false;
    ++status_.link_losses;
    fail(fmt("link lost: no HEARTBEAT from PX4 (sysid %s) for %.2f s",
             std::to_string(config_.target_sysid), now_s - last_heartbeat_in_s_));
    commands_.clear();
  }
  if (!status_.link_alive)
    return out;  // reads, writes and commands wait for the link
  sendParams(now_s, out);
  sendCommands(now_s, out);
  return out;
}

std::string Px4Link::armBlocker(double now_s) const {
  const double t = config_.input_timeout_s;
  if (!status_.link_alive)
    return "no HEARTBEAT from PX4";
  if (now_s - last_imu_s_ > t)
    return "no HIGHRES_IMU from PX4 within " + std::to_string(t) + " s";
  if (now_s - last_setpoint_s_ > t)
    return "no attitude setpoint within " + std::to_string(t) + " s";
  if (now_s - last_mocap_s_ > t)
    return "no motion-capture odometry within " + std::to_string(t) + " s";
  return {};
}

bool Px4Link::requestOffboard(double now_s) {
  const std::string why = armBlocker(now_s);
  if (!why.empty()) {
    fail("arming refused: " + why);
    return false;
  }
  commands_.clear();
  // OFFBOARD first (PX4 takes it while setpoints stream), then arm.
  queueCommand(kMavCmdDoSetMode,
               {float(kMavModeFlagCustomModeEnabled), float(kPx4MainModeOffboard), 0, 0, 0, 0, 0});
  queueCommand(kMavCmdComponentArmDisarm, {1, 0, 0, 0, 0, 0, 0});
  return true;
}

void Px4Link::requestLand(double /*now_s*/) {
  commands_.clear();
  queueCommand(kMavCmdNavLand, {0, 0, 0, NAN, NAN, NAN, NAN});
}

std::vector<std::uint8_t> Px4Link::setpointFrame(const Eigen::Quaterniond& q,
                                                 const Eigen::Vector3d& rates_frd, double thrust_n,
                                                 double stamp_s, double now_s, int type_mask) {
  if (!finite(q) || !finite(rates_frd) || !std::isfinite(thrust_n) || !std::isfinite(stamp_s) ||
      stamp_s < config_.time_origin_s)
    return {};
  markSetpoint(now_s);
  const double thrust = std::clamp(thrust_n / config_.max_thrust_n, 0.0, 1.0);
  Fields f;
  f.numbers["time_boot_ms"] = {std::round(1e3 * (stamp_s - config_.time_origin_s))};
  f.numbers["target_system"] = {double(config_.target_sysid)};
  f.numbers["target_component"] = {double(config_.target_compid)};
  f.numbers["type_mask"] = {double(type_mask)};
  f.numbers["q"] = {q.w(), q.x(), q.y(), q.z()};
  f.numbers["body_roll_rate"] = {rates_frd.x()};
  f.numbers["body_pitch_rate"] = {rates_frd.y()};
  f.numbers["body_yaw_rate"] = {rates_frd.z()};
  f.numbers["thrust"] = {thrust};
  f.numbers["thrust_body"] = {0.0, 0.0, -thrust};
  return frame("SET_ATTITUDE_TARGET", f);
}

std::vector<std::uint8_t> Px4Link::attitudeTarget(const Eigen::Quaterniond& q_enu_flu,
                                                  double thrust_n, double stamp_s, double now_s) {
  if (!finite(q_enu_flu))
    return {};
  // PX4 flies the attitude; its body rates are ignored.
  return setpointFrame(enuFluToNedFrd(q_enu_flu), Eigen::Vector3d::Zero(), thrust_n, stamp_s, now_s,
                       kTypeMaskBodyRatesIgnore);
}

std::vector<std::uint8_t> Px4Link::rateTarget(const Eigen::Vector3d& rates_flu, double thrust_n,
                                              double stamp_s, double now_s) {
  return setpointFrame(Eigen::Quaterniond::Identity(), fluToFrd(rates_flu), thrust_n, stamp_s,
                       now_s, kTypeMaskAttitudeIgnore);
}

std::vector<std::uint8_t> Px4Link::mocapOdometry(const Odometry& o, double now_s) {
  if (!finite(o.q_enu_flu) || !finite(o.p_enu) || !finite(o.v_flu) || !finite(o.w_flu) ||
      !std::isfinite(o.t_s))
    return {};
  markMocap(now_s);
  const Eigen::Quaterniond q = enuFluToNedFrd(o.q_enu_flu);
  const Eigen::Vector3d p = enuToNed(o.p_enu), v = fluToFrd(o.v_flu), w = fluToFrd(o.w_flu);
  Fields f;
  f.numbers["time_usec"] = {std::round(1e6 * o.t_s)};
  // The mocap's world is not aligned with north: a local FRD frame (NED's axis order).
  f.numbers["frame_id"] = {double(kMavFrameLocalFrd)};
  f.numbers["child_frame_id"] = {double(kMavFrameBodyFrd)};
  f.numbers["x"] = {p.x()};
  f.numbers["y"] = {p.y()};
  f.numbers["z"] = {p.z()};
  f.numbers["q"] = {q.w(), q.x(), q.y(), q.z()};
  f.numbers["vx"] = {v.x()};
  f.numbers["vy"] = {v.y()};
  f.numbers["vz"] = {v.z()};
  f.numbers["rollspeed"] = {w.x()};
  f.numbers["pitchspeed"] = {w.y()};
  f.numbers["yawspeed"] = {w.z()};
  std::vector<double> unknown(21, 0.0);
  unknown[0] = NAN;  // covariance unknown (common.xml: NaN in the first element)
  f.numbers["pose_covariance"] = unknown;
  f.numbers["velocity_covariance"] = unknown;
  f.numbers["estimator_type"] = {double(kMavEstimatorTypeMocap)};
  f.numbers["quality"] = {100.0};
  return frame("ODOMETRY", f);
}

}  // namespace flyaware::px4
