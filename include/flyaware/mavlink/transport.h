// The byte links to a flight controller (ROS-free): UDP or a serial port, named as mavros names
// them (its fcu_url):
//   udp://[BIND_HOST]:BIND_PORT@[REMOTE_HOST][:REMOTE_PORT]   e.g. udp://:14540@127.0.0.1:14580
//     (no remote host: answer whoever sent the last datagram, as PX4 SITL's offboard link does)
//   serial:///dev/ttyTHS1:921600  or  /dev/ttyTHS1:921600   (8N1, raw, no flow control)
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "flyaware/core/result.h"

namespace flyaware::mavlink {

class Transport {
 public:
  virtual ~Transport() = default;
  /// The bytes that have arrived (empty when none; never blocks).
  virtual Result<std::vector<std::uint8_t>> read() = 0;
  /// Sends all of `bytes` (a UDP datagram; false with a message when it could not).
  virtual Result<bool> write(const std::vector<std::uint8_t>& bytes) = 0;
  /// What it is connected to, for logs.
  virtual std::string describe() const = 0;
};

/// The transport a URL names; an error naming what is wrong with it (or the system's reason).
Result<std::unique_ptr<Transport>> openTransport(const std::string& url);

}  // namespace flyaware::mavlink
