#include "flyaware/sim/faults.h"

#include <cmath>
#include <cstdlib>
#include <sstream>

namespace flyaware::sim {
namespace {

struct KindInfo {
  FaultKind kind;
  const char* name;
  double default_value;
};
constexpr KindInfo kKinds[] = {
    {FaultKind::kImuDropout, "imu_dropout", 0.0},   {FaultKind::kImuNan, "imu_nan", 0.0},
    {FaultKind::kImuStuck, "imu_stuck", 0.0},       {FaultKind::kOdomDropout, "odom_dropout", 0.0},
    {FaultKind::kOdomDelay, "odom_delay", 0.05},    {FaultKind::kEscLost, "esc_lost", 0.0},
    {FaultKind::kCameraLost, "camera_lost", 0.0},   {FaultKind::kServoStall, "servo_stall", 0.0},
    {FaultKind::kSuctionLoss, "suction_loss", 0.0}, {FaultKind::kGust, "gust", 5.0},
    {FaultKind::kMotorWeak, "motor_weak", 0.7}};

bool number(const std::string& s, double* out) {
  if (s.empty())
    return false;
  char* end = nullptr;
  *out = std::strtod(s.c_str(), &end);
  return end == s.c_str() + s.size() && std::isfinite(*out);
}

std::string trim(const std::string& s) {
  const auto a = s.find_first_not_of(" \t");
  if (a == std::string::npos)
    return "";
  return s.substr(a, s.find_last_not_of(" \t") - a + 1);
}

}  // namespace

const char* faultName(FaultKind k) {
  for (const KindInfo& i : kKinds)
    if (i.kind == k)
      return i.name;
  return "?";
}

bool ActiveFaults::any() const {
  return imu != Imu::kOk || mocap_withheld || esc_withheld || camera_withheld ||
         mocap_delay_s > 0.0 || gust_m_s.squaredNorm() > 0.0 || suction_blocked ||
         servo_stalled[0] || servo_stalled[1] || servo_stalled[2] ||
         rotor_thrust_scale != std::array<double, 4>{1.0, 1.0, 1.0, 1.0};
}

Result<FaultSchedule> FaultSchedule::parse(const std::string& spec) {
  FaultSchedule out;
  std::stringstream ss(spec);
  std::string entry;
  while (std::getline(ss, entry, ',')) {
    entry = trim(entry);
    if (entry.empty())
      continue;
    const auto bad = [&](const std::string& why) {
      return makeError(ErrorCode::kInvalidArgument,
                       "fault '" + entry + "': " + why + " (FAULT@START[:DURATION][=VALUE])");
    };
    const auto at = entry.find('@');
    if (at == std::string::npos)
      return bad("no @START");
    const std::string name = entry.substr(0, at);
    const KindInfo* info = nullptr;
    for (const KindInfo& i : kKinds)
      if (name == i.name)
        info = &i;
    if (!info)
      return bad("unknown fault '" + name + "'");
    std::string rest = entry.substr(at + 1), value_s, duration_s;
    if (const auto eq = rest.find('='); eq != std::string::npos) {
      value_s = rest.substr(eq + 1);
      rest = rest.substr(0, eq);
    }
    if (const auto colon = rest.find(':'); colon != std::string::npos) {
      duration_s = rest.substr(colon + 1);
      rest = rest.substr(0, colon);
    }
    Fault f;
    f.kind = info->kind;
    f.value = info->default_value;
    if (!number(rest, &f.start_s) || f.start_s < 0.0)
      return bad("START must be a number >= 0");
    if (!duration_s.empty() && (!number(duration_s, &f.duration_s) || f.duration_s <= 0.0))
      return bad("DURATION must be a number > 0");
    if (!value_s.empty() && !number(value_s, &f.value))
      return bad("VALUE must be a number");
    switch (f.kind) {
      case FaultKind::kOdomDelay:
        if (!(f.value > 0.0 && f.value <= 1.0))
          return bad("the delay must be in (0, 1] s");
        break;
      case FaultKind::kServoStall:
        if (!(f.value == 0.0 || f.value == 1.0 || f.value == 2.0))
          return bad("the servo must be 0, 1 or 2");
        break;
      case FaultKind::kMotorWeak:
        if (!(f.value >= 0.0 && f.value <= 1.0))
          return bad("the thrust share must be in [0, 1]");
        break;
      case FaultKind::kGust:
        if (!(std::abs(f.value) <= 30.0))
          return bad("the gust must be at most 30 m/s");
        break;
      default:
        if (!value_s.empty())
          return bad("this fault takes no VALUE");
    }
    out.faults_.push_back(f);
  }
  return out;
}

ActiveFaults FaultSchedule::at(double t_s) const {
  ActiveFaults a;
  for (const Fault& f : faults_) {
    if (!f.activeAt(t_s))
      continue;
    switch (f.kind) {
      case FaultKind::kImuDropout:
        a.imu = ActiveFaults::Imu::kWithheld;
        break;
      case FaultKind::kImuNan:
        if (a.imu == ActiveFaults::Imu::kOk)
          a.imu = ActiveFaults::Imu::kNan;
        break;
      case FaultKind::kImuStuck:
        if (a.imu == ActiveFaults::Imu::kOk)
          a.imu = ActiveFaults::Imu::kStuck;
        break;
      case FaultKind::kOdomDropout:
        a.mocap_withheld = true;
        break;
      case FaultKind::kOdomDelay:
        a.mocap_delay_s = std::max(a.mocap_delay_s, f.value);
        break;
      case FaultKind::kEscLost:
        a.esc_withheld = true;
        break;
      case FaultKind::kCameraLost:
        a.camera_withheld = true;
        break;
      case FaultKind::kServoStall:
        a.servo_stalled[static_cast<int>(f.value)] = true;
        break;
      case FaultKind::kSuctionLoss:
        a.suction_blocked = true;
        break;
      case FaultKind::kGust:
        a.gust_m_s.y() += f.value;
        break;
      case FaultKind::kMotorWeak:
        a.rotor_thrust_scale[0] *= f.value;
        break;
    }
  }
  return a;
}

}  // namespace flyaware::sim
