// Log throttling on the wall clock. roscpp's ROS_*_THROTTLE counts ROS time from a last hit of
// 0, so with simulated time starting at 0 it prints nothing during the first period: a lockstep
// wait that gave up in the first second of a flight went unlogged, and the experiments' stall
// watch (which reads these messages) did not see it. These print the first time, then at most
// once per period of wall time.
#pragma once

#include <ros/console.h>

#include <atomic>
#include <chrono>
#include <cstdint>

namespace flyaware {

/// True if a message due at now_ns should be printed: the first time, or period_s after the
/// last one printed (which *last_ns records; -1: none yet). Thread-safe.
inline bool throttleDue(std::atomic<std::int64_t>* last_ns, std::int64_t now_ns, double period_s) {
  std::int64_t last = last_ns->load();
  while (last < 0 || now_ns - last >= static_cast<std::int64_t>(period_s * 1e9)) {
    if (last_ns->compare_exchange_weak(last, now_ns))
      return true;
  }
  return false;
}

inline std::int64_t wallNowNs() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

}  // namespace flyaware

/// ROS_WARN at most once per period_s of wall time, the first time at once.
#define FLYAWARE_WARN_THROTTLE(period_s, ...)                                                      \
  do {                                                                                             \
    static std::atomic<std::int64_t> flyaware_throttle_last_ns_{-1};                               \
    if (::flyaware::throttleDue(&flyaware_throttle_last_ns_, ::flyaware::wallNowNs(), (period_s))) \
      ROS_WARN(__VA_ARGS__);                                                                       \
  } while (false)
