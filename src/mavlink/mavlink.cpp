#include "flyaware/mavlink/mavlink.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <type_traits>
#include <utility>

namespace flyaware::mavlink {
namespace {

constexpr std::uint8_t kStartV2 = 0xFD;
constexpr std::uint8_t kStartV1 = 0xFE;
constexpr std::size_t kHeaderV2 = 10;  // start, len, incompat, compat, seq, sysid, compid, msgid[3]
constexpr std::uint8_t kIncompatSigned = 0x01;
constexpr std::size_t kSignature = 13;

FieldDef f(const char* type, const char* name, int array_length = 0) {
  return FieldDef{type, name, array_length, false};
}
FieldDef ext(const char* type, const char* name, int array_length = 0) {
  return FieldDef{type, name, array_length, true};
}

MessageDef msg(std::uint32_t id, const char* name, std::vector<FieldDef> fields) {
  MessageDef d;
  d.id = id;
  d.name = name;
  d.fields = std::move(fields);
  return d;
}

// The field lists in definition order, as minimal.xml and common.xml publish them.
std::vector<MessageDef> makeMessages() {
  std::vector<MessageDef> m;
  m.push_back(msg(0, "HEARTBEAT",
                  {f("uint8_t", "type"), f("uint8_t", "autopilot"), f("uint8_t", "base_mode"),
                   f("uint32_t", "custom_mode"), f("uint8_t", "system_status"),
                   f("uint8_t", "mavlink_version")}));
  m.push_back(msg(20, "PARAM_REQUEST_READ",
                  {f("uint8_t", "target_system"), f("uint8_t", "target_component"),
                   f("char", "param_id", 16), f("int16_t", "param_index")}));
  m.push_back(msg(22, "PARAM_VALUE",
                  {f("char", "param_id", 16), f("float", "param_value"), f("uint8_t", "param_type"),
                   f("uint16_t", "param_count"), f("uint16_t", "param_index")}));
  m.push_back(
      msg(23, "PARAM_SET",
          {f("uint8_t", "target_system"), f("uint8_t", "target_component"),
           f("char", "param_id", 16), f("float", "param_value"), f("uint8_t", "param_type")}));
  m.push_back(
      msg(31, "ATTITUDE_QUATERNION",
          {f("uint32_t", "time_boot_ms"), f("float", "q1"), f("float", "q2"), f("float", "q3"),
           f("float", "q4"), f("float", "rollspeed"), f("float", "pitchspeed"),
           f("float", "yawspeed"), ext("float", "repr_offset_q", 4)}));
  m.push_back(msg(76, "COMMAND_LONG",
                  {f("uint8_t", "target_system"), f("uint8_t", "target_component"),
                   f("uint16_t", "command"), f("uint8_t", "confirmation"), f("float", "param1"),
                   f("float", "param2"), f("float", "param3"), f("float", "param4"),
                   f("float", "param5"), f("float", "param6"), f("float", "param7")}));
  m.push_back(msg(77, "COMMAND_ACK",
                  {f("uint16_t", "command"), f("uint8_t", "result"), ext("uint8_t", "progress"),
                   ext("int32_t", "result_param2"), ext("uint8_t", "target_system"),
                   ext("uint8_t", "target_component")}));
  m.push_back(
      msg(82, "SET_ATTITUDE_TARGET",
          {f("uint32_t", "time_boot_ms"), f("uint8_t", "target_system"),
           f("uint8_t", "target_component"), f("uint8_t", "type_mask"), f("float", "q", 4),
           f("float", "body_roll_rate"), f("float", "body_pitch_rate"), f("float", "body_yaw_rate"),
           f("float", "thrust"), ext("float", "thrust_body", 3)}));
  m.push_back(
      msg(105, "HIGHRES_IMU",
          {f("uint64_t", "time_usec"), f("float", "xacc"), f("float", "yacc"), f("float", "zacc"),
           f("float", "xgyro"), f("float", "ygyro"), f("float", "zgyro"), f("float", "xmag"),
           f("float", "ymag"), f("float", "zmag"), f("float", "abs_pressure"),
           f("float", "diff_pressure"), f("float", "pressure_alt"), f("float", "temperature"),
           f("uint16_t", "fields_updated"), ext("uint8_t", "id")}));
  m.push_back(msg(291, "ESC_STATUS",
                  {f("uint8_t", "index"), f("uint64_t", "time_usec"), f("int32_t", "rpm", 4),
                   f("float", "voltage", 4), f("float", "current", 4)}));
  m.push_back(
      msg(331, "ODOMETRY",
          {f("uint64_t", "time_usec"), f("uint8_t", "frame_id"), f("uint8_t", "child_frame_id"),
           f("float", "x"), f("float", "y"), f("float", "z"), f("float", "q", 4), f("float", "vx"),
           f("float", "vy"), f("float", "vz"), f("float", "rollspeed"), f("float", "pitchspeed"),
           f("float", "yawspeed"), f("float", "pose_covariance", 21),
           f("float", "velocity_covariance", 21), ext("uint8_t", "reset_counter"),
           ext("uint8_t", "estimator_type"), ext("int8_t", "quality")}));
  return m;
}

template <typename T>
void put(std::vector<std::uint8_t>* out, std::size_t at, T v) {
  std::memcpy(out->data() + at, &v, sizeof v);  // little-endian host (x86, ARM)
}

template <typename T>
T get(const std::vector<std::uint8_t>& in, std::size_t at) {
  T v;
  std::memcpy(&v, in.data() + at, sizeof v);
  return v;
}

// Calls f with a value of the C++ type of a MAVLink field type; false for an unknown type.
template <typename F>
bool withType(const std::string& type, F&& f) {
  if (type == "float")
    f(float{});
  else if (type == "double")
    f(double{});
  else if (type == "uint8_t" || type == "char")
    f(std::uint8_t{});
  else if (type == "int8_t")
    f(std::int8_t{});
  else if (type == "uint16_t")
    f(std::uint16_t{});
  else if (type == "int16_t")
    f(std::int16_t{});
  else if (type == "uint32_t")
    f(std::uint32_t{});
  else if (type == "int32_t")
    f(std::int32_t{});
  else if (type == "uint64_t")
    f(std::uint64_t{});
  else if (type == "int64_t")
    f(std::int64_t{});
  else
    return false;
  return true;
}

void putNumber(std::vector<std::uint8_t>* out, std::size_t at, const std::string& type, double v) {
  withType(type, [&](auto zero) {
    using T = decltype(zero);
    if constexpr (std::is_floating_point_v<T>) {
      put<T>(out, at, static_cast<T>(v));
    } else {
      // Out-of-range and non-finite values saturate (no undefined conversion); the 64-bit limits
      // are not doubles, the largest double below them is taken.
      double hi = static_cast<double>(std::numeric_limits<T>::max());
      if constexpr (sizeof(T) == 8)
        hi = std::nextafter(hi, 0.0);
      const double lo = static_cast<double>(std::numeric_limits<T>::lowest());
      put<T>(out, at, static_cast<T>(std::isnan(v) ? 0.0 : std::clamp(v, lo, hi)));
    }
  });
}

double getNumber(const std::vector<std::uint8_t>& in, std::size_t at, const std::string& type) {
  double v = 0.0;
  withType(type, [&](auto zero) { v = static_cast<double>(get<decltype(zero)>(in, at)); });
  return v;
}

}  // namespace

const std::vector<MessageDef>& messages() {
  static const std::vector<MessageDef> all = [] {
    std::vector<MessageDef> m = makeMessages();
    for (MessageDef& d : m) {
      d.wire = wireOrder(d);
      d.length = payloadLength(d);
      d.crc_extra = crcExtra(d);
    }
    return m;
  }();
  return all;
}

const MessageDef* find(std::uint32_t id) {
  for (const MessageDef& d : messages())
    if (d.id == id)
      return &d;
  return nullptr;
}

const MessageDef* find(const std::string& name) {
  for (const MessageDef& d : messages())
    if (d.name == name)
      return &d;
  return nullptr;
}

int typeSize(const std::string& type) {
  int size = 0;
  withType(type, [&](auto zero) { size = static_cast<int>(sizeof(zero)); });
  return size;
}

std::vector<FieldDef> wireOrder(const MessageDef& def) {
  std::vector<FieldDef> base, ext;
  for (const FieldDef& fd : def.fields)
    (fd.extension ? ext : base).push_back(fd);
  std::stable_sort(base.begin(), base.end(), [](const FieldDef& a, const FieldDef& b) {
    return typeSize(a.type) > typeSize(b.type);
  });
  base.insert(base.end(), ext.begin(), ext.end());
  return base;
}

int payloadLength(const MessageDef& def, bool with_extensions) {
  int n = 0;
  for (const FieldDef& fd : def.fields)
    if (with_extensions || !fd.extension)
      n += typeSize(fd.type) * std::max(1, fd.array_length);
  return n;
}

std::uint16_t crcAccumulate(const std::uint8_t* data, std::size_t n, std::uint16_t crc) {
  for (std::size_t i = 0; i < n; ++i) {
    std::uint8_t tmp = data[i] ^ static_cast<std::uint8_t>(crc & 0xFF);
    tmp ^= static_cast<std::uint8_t>(tmp << 4);
    crc = static_cast<std::uint16_t>((crc >> 8) ^ (tmp << 8) ^ (tmp << 3) ^ (tmp >> 4));
  }
  return crc;
}

std::uint8_t crcExtra(const MessageDef& def) {
  auto add = [](std::uint16_t crc, const std::string& s) {
    return crcAccumulate(reinterpret_cast<const std::uint8_t*>(s.data()), s.size(), crc);
  };
  std::uint16_t crc = add(0xFFFF, def.name + " ");
  for (const FieldDef& fd : wireOrder(def)) {
    if (fd.extension)
      continue;
    crc = add(crc, fd.type + " " + fd.name + " ");
    if (fd.array_length > 0) {
      const auto len = static_cast<std::uint8_t>(fd.array_length);
      crc = crcAccumulate(&len, 1, crc);
    }
  }
  return static_cast<std::uint8_t>((crc & 0xFF) ^ (crc >> 8));
}

std::vector<std::uint8_t> encodePayload(const MessageDef& def, const Fields& fields) {
  std::vector<std::uint8_t> out(static_cast<std::size_t>(def.length), 0);
  std::size_t at = 0;
  for (const FieldDef& fd : def.wire) {
    const int size = typeSize(fd.type);
    const int count = std::max(1, fd.array_length);
    if (fd.type == "char") {
      if (auto it = fields.text.find(fd.name); it != fields.text.end())
        std::memcpy(out.data() + at, it->second.data(),
                    std::min<std::size_t>(it->second.size(), static_cast<std::size_t>(count)));
    } else if (auto it = fields.numbers.find(fd.name); it != fields.numbers.end()) {
      for (int k = 0; k < count && k < static_cast<int>(it->second.size()); ++k)
        putNumber(&out, at + static_cast<std::size_t>(k * size), fd.type, it->second[k]);
    }
    at += static_cast<std::size_t>(size * count);
  }
  return out;
}

Fields decodePayload(const MessageDef& def, const std::vector<std::uint8_t>& payload) {
  std::vector<std::uint8_t> full(static_cast<std::size_t>(def.length), 0);
  std::copy_n(payload.begin(), std::min(payload.size(), full.size()), full.begin());
  Fields out;
  std::size_t at = 0;
  for (const FieldDef& fd : def.wire) {
    const int size = typeSize(fd.type);
    const int count = std::max(1, fd.array_length);
    if (fd.type == "char") {
      std::string s(reinterpret_cast<const char*>(full.data() + at),
                    static_cast<std::size_t>(count));
      s.resize(std::strlen(s.c_str()));  // up to the first NUL (a full-length id has none)
      out.text[fd.name] = s;
    } else {
      std::vector<double>& v = out.numbers[fd.name];
      for (int k = 0; k < count; ++k)
        v.push_back(getNumber(full, at + static_cast<std::size_t>(k * size), fd.type));
    }
    at += static_cast<std::size_t>(size * count);
  }
  return out;
}

std::vector<std::uint8_t> encodeFrame(const MessageDef& def, const Fields& fields, std::uint8_t seq,
                                      std::uint8_t sysid, std::uint8_t compid) {
  std::vector<std::uint8_t> payload = encodePayload(def, fields);
  while (payload.size() > 1 && payload.back() == 0)
    payload.pop_back();  // MAVLink 2 payload truncation
  std::vector<std::uint8_t> frame(kHeaderV2 + payload.size() + 2, 0);
  frame[0] = kStartV2;
  frame[1] = static_cast<std::uint8_t>(payload.size());
  frame[4] = seq;
  frame[5] = sysid;
  frame[6] = compid;
  frame[7] = static_cast<std::uint8_t>(def.id & 0xFF);
  frame[8] = static_cast<std::uint8_t>((def.id >> 8) & 0xFF);
  frame[9] = static_cast<std::uint8_t>((def.id >> 16) & 0xFF);
  std::copy(payload.begin(), payload.end(), frame.begin() + kHeaderV2);
  frame.resize(kHeaderV2 + payload.size());
  std::uint16_t crc = crcAccumulate(frame.data() + 1, frame.size() - 1);
  const std::uint8_t extra = def.crc_extra;
  crc = crcAccumulate(&extra, 1, crc);
  frame.push_back(static_cast<std::uint8_t>(crc & 0xFF));
  frame.push_back(static_cast<std::uint8_t>(crc >> 8));
  return frame;
}

std::vector<Frame> FrameParser::feed(const std::uint8_t* data, std::size_t n) {
  buffer_.insert(buffer_.end(), data, data + n);
  std::vector<Frame> out;
  std::size_t at = 0;
  auto skip = [&](std::size_t bytes) {
    at += bytes;
    counters_.skipped_bytes += bytes;
  };
  while (at < buffer_.size()) {
    const std::uint8_t start = buffer_[at];
    if (start == kStartV1) {  // MAVLink 1: counted and stepped over as a whole when complete
      if (buffer_.size() - at < 2)
        break;
      const std::size_t total = 6 + buffer_[at + 1] + 2;
      if (buffer_.size() - at < total)
        break;
      ++counters_.mavlink1;
      skip(total);
      continue;
    }
    if (start != kStartV2) {
      skip(1);
      continue;
    }
    if (buffer_.size() - at < kHeaderV2)
      break;
    const std::size_t len = buffer_[at + 1];
    const std::uint8_t incompat = buffer_[at + 2];
    if (incompat & ~kIncompatSigned) {
      ++counters_.malformed;
      skip(1);
      continue;
    }
    const std::size_t total = kHeaderV2 + len + 2 + ((incompat & kIncompatSigned) ? kSignature : 0);
    if (buffer_.size() - at < total)
      break;
    const std::uint32_t msgid = buffer_[at + 7] | (buffer_[at + 8] << 8) | (buffer_[at + 9] << 16);
    const MessageDef* def = find(msgid);
    if (!def) {
      ++counters_.unknown_ids;
      skip(1);  // it may not be a frame at all: look for the next start byte inside it
      continue;
    }
    std::uint16_t crc = crcAccumulate(buffer_.data() + at + 1, kHeaderV2 - 1 + len);
    const std::uint8_t extra = def->crc_extra;
    crc = crcAccumulate(&extra, 1, crc);
    const std::uint16_t sent = static_cast<std::uint16_t>(buffer_[at + kHeaderV2 + len] |
                                                          (buffer_[at + kHeaderV2 + len + 1] << 8));
    if (crc != sent) {
      ++counters_.crc_errors;
      skip(1);
      continue;
    }
    if (len > static_cast<std::size_t>(def->length)) {
      ++counters_.malformed;
      skip(total);
      continue;
    }
    Frame fr;
    fr.seq = buffer_[at + 4];
    fr.sysid = buffer_[at + 5];
    fr.compid = buffer_[at + 6];
    fr.msgid = msgid;
    fr.payload.assign(buffer_.begin() + static_cast<std::ptrdiff_t>(at + kHeaderV2),
                      buffer_.begin() + static_cast<std::ptrdiff_t>(at + kHeaderV2 + len));
    out.push_back(std::move(fr));
    ++counters_.frames;
    at += total;
  }
  buffer_.erase(buffer_.begin(), buffer_.begin() + static_cast<std::ptrdiff_t>(at));
  return out;
}

}  // namespace flyaware::mavlink
