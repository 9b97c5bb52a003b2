// The receiver of stamped on/off commands (SwitchCommand): a command switches at the first
// sample at or after its stamp, so that every run switches at the same tick; one that comes
// after that (or unstamped) switches at once. Its SwitchStream tells a lockstep receiver whether
// an announced command is still on its way.
#pragma once

#include <ros/callback_queue.h>
#include <ros/console.h>
#include <ros/node_handle.h>
#include <ros/this_node.h>
#include <ros/time.h>

#include <functional>
#include <map>
#include <string>

#include "flyaware/SwitchCommand.h"
#include "flyaware/ros/lockstep.h"
#include "flyaware/ros/stamped_queue.h"

namespace flyaware {

class StampedSwitch {
 public:
  /// late_at_now: a command stamped at the receiver's current time is late (the receiver has
  /// used that sample already) rather than due.
  explicit StampedSwitch(bool initial = false, bool late_at_now = true)
      : on_(initial), late_at_now_(late_at_now) {}

  /// A command received while the receiver is at `now`. Returns true when it came late and
  /// switched something (a stall worth a warning; the stream repeats the state otherwise).
  bool receive(const SwitchCommand& m, const ros::Time& now) {
    stream_.saw(m.header.stamp, m.follows);
    if (m.header.stamp.isZero() || m.header.stamp <= now) {
      const bool late =
          !m.header.stamp.isZero() && (late_at_now_ || m.header.stamp < now) && m.on != on_;
      set(m.on, now);
      return late;
    }
    pending_[m.header.stamp] = m.on;
    return false;
  }
  /// Applies the commands due at t (stamped at or before it) in stamp order; true if any.
  bool applyDue(const ros::Time& t) {
    bool any = false;
    flyaware::applyDue(pending_, t, [&](bool v) {
      set(v, t);
      any = true;
    });
    return any;
  }
  /// Sets the state directly (an unstamped std_msgs/Bool, a parameter).
  void set(bool on, const ros::Time& t) {
    if (on && !on_)
      since_ = t;
    on_ = on;
  }
  bool on() const { return on_; }
  /// When it last switched on (zero: never).
  const ros::Time& since() const { return since_; }
  SwitchStream& stream() { return stream_; }
  const SwitchStream& stream() const { return stream_; }

 private:
  SwitchStream stream_;
  std::map<ros::Time, bool> pending_;
  bool on_ = false;
  bool late_at_now_ = true;
  ros::Time since_;
};

/// Subscribes `sw` to the SwitchCommands on `topic` (on `queue`, read with the node's other
/// lockstep inputs); a command that comes in late (at_now(): the sample the node is at) switches
/// at once, with a warning.
inline ros::Subscriber subscribeSwitchCommands(ros::NodeHandle& nh, const std::string& topic,
                                               ros::CallbackQueue* queue, StampedSwitch* sw,
                                               std::function<ros::Time()> at_now) {
  return subscribeOnQueue<SwitchCommand>(
      nh, topic, 50, queue, [sw, topic, at_now](const SwitchCommand& m) {
        const ros::Time now = at_now();
        if (sw->receive(m, now))
          ROS_WARN("%s: %s for t = %.3f s came in late (t = %.3f s); switched now",
                   ros::this_node::getName().c_str(), topic.c_str(), m.header.stamp.toSec(),
                   now.toSec());
      });
}

}  // namespace flyaware
