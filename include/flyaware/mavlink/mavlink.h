// MAVLink 2 framing and the messages the PX4 bridge exchanges, written from the published
// message definitions (mavlink/mavlink message_definitions/v1.0: minimal.xml for HEARTBEAT,
// common.xml for the rest, MAVLink protocol version 2.0, dialect "common" version 3). Each
// message's wire layout and CRC_EXTRA are derived from its field list as the MAVLink
// specification defines them: the base fields sorted by type size (largest first, stable), the
// extension fields after them in definition order; CRC_EXTRA the X.25 CRC of "NAME " and each base
// field's "type name " (and its array length as one byte), folded to 8 bits.
// ROS-free; no MAVLink code is generated or copied.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace flyaware::mavlink {

/// One field of a message definition.
struct FieldDef {
  std::string type;  ///< uint8_t ... uint64_t, int8_t ... int64_t, float, double, char
  std::string name;
  int array_length = 0;  ///< 0: a scalar; char arrays are strings
  bool extension = false;
};

/// A message definition: its id, name and fields in definition order, and what messages()
/// derives from them once (for the codec's per-frame work): the fields in wire order, the full
/// payload length and CRC_EXTRA.
struct MessageDef {
  std::uint32_t id = 0;
  std::string name;
  std::vector<FieldDef> fields;
  std::vector<FieldDef> wire;
  int length = 0;
  std::uint8_t crc_extra = 0;
};

/// The messages of the bridge (their derived members filled): HEARTBEAT, PARAM_REQUEST_READ,
/// PARAM_VALUE, PARAM_SET, ATTITUDE_QUATERNION, COMMAND_LONG, COMMAND_ACK, SET_ATTITUDE_TARGET,
/// HIGHRES_IMU, ESC_STATUS, ODOMETRY.
const std::vector<MessageDef>& messages();
/// The definition of a message id or name; nullptr if it is not one of messages().
const MessageDef* find(std::uint32_t id);
const MessageDef* find(const std::string& name);

/// The size in bytes of one element of a field type (0 for an unknown type).
int typeSize(const std::string& type);
/// CRC_EXTRA of a definition.
std::uint8_t crcExtra(const MessageDef& def);
/// The fields in wire order.
std::vector<FieldDef> wireOrder(const MessageDef& def);
/// The full payload length (all fields, extensions included) and the base fields' length.
int payloadLength(const MessageDef& def, bool with_extensions = true);

/// X.25 CRC-16 (CRC-16/MCRF4XX) as MAVLink uses it, accumulated onto `crc`.
std::uint16_t crcAccumulate(const std::uint8_t* data, std::size_t n, std::uint16_t crc = 0xFFFF);

/// Field values by name: numbers (one per array element; a missing field or element is 0), or
/// the text of a char array.
struct Fields {
  std::map<std::string, std::vector<double>> numbers;
  std::map<std::string, std::string> text;
};

/// A decoded MAVLink 2 frame.
struct Frame {
  std::uint8_t seq = 0, sysid = 0, compid = 0;
  std::uint32_t msgid = 0;
  std::vector<std::uint8_t> payload;  ///< as received (trailing zeros may be truncated)
};

/// The payload of a message of messages() with `fields` (little-endian, wire order, trailing zeros
/// kept).
std::vector<std::uint8_t> encodePayload(const MessageDef& def, const Fields& fields);
/// The fields of a payload (a truncated payload is zero-extended).
Fields decodePayload(const MessageDef& def, const std::vector<std::uint8_t>& payload);

/// A MAVLink 2 frame (unsigned; the payload's trailing zero bytes truncated, at least one kept).
std::vector<std::uint8_t> encodeFrame(const MessageDef& def, const Fields& fields, std::uint8_t seq,
                                      std::uint8_t sysid, std::uint8_t compid);

/// Splits a byte stream into frames. A frame is checked by its CRC with the CRC_EXTRA of its
/// message id; bytes that are not a frame, a CRC error, an id not in messages(), a payload longer
/// than the message's or a MAVLink 1 frame are counted and skipped (the parser resynchronizes on
/// the next start byte). Signed frames are accepted without checking the signature.
class FrameParser {
 public:
  struct Counters {
    std::uint64_t frames = 0;
    std::uint64_t crc_errors = 0;
    std::uint64_t unknown_ids = 0;
    std::uint64_t malformed = 0;  ///< too long a payload, unknown incompatibility flags
    std::uint64_t skipped_bytes = 0;
    std::uint64_t mavlink1 = 0;
  };

  /// The frames completed by `data` (bytes of an incomplete frame are kept for the next call).
  std::vector<Frame> feed(const std::uint8_t* data, std::size_t n);
  std::vector<Frame> feed(const std::vector<std::uint8_t>& data) {
    return feed(data.data(), data.size());
  }
  const Counters& counters() const { return counters_; }

 private:
  std::vector<std::uint8_t> buffer_;
  Counters counters_;
};

}  // namespace flyaware::mavlink
