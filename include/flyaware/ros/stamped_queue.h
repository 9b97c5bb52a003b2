// Time-stamped message queues for the lockstep nodes: a node uses another node's data only once
// it is stamped before the sample it answers, so every run sees the same data.
#pragma once

#include <ros/callback_queue.h>
#include <ros/init.h>
#include <ros/time.h>

#include <deque>
#include <optional>

namespace flyaware {

/// Wall seconds a lockstep node waits for its inputs before its first answer. A node that is
/// not up yet leaves the simulator's first tick unanswered after this (the simulator repeats
/// the tick) rather than wait on and fall behind the repeats.
constexpr double kFirstTickWaitS = 0.01;

/// Moves the queued messages stamped before t (or at t, if inclusive) into *latest; true if any.
template <typename Msg>
bool absorbBefore(std::deque<Msg>& queue, const ros::Time& t, Msg* latest, bool inclusive = false) {
  bool any = false;
  while (!queue.empty() &&
         (queue.front().header.stamp < t || (inclusive && queue.front().header.stamp == t))) {
    *latest = queue.front();
    queue.pop_front();
    any = true;
  }
  return any;
}

/// The same into an optional that stays empty until the first message.
template <typename Msg>
bool absorbBefore(std::deque<Msg>& queue, const ros::Time& t, std::optional<Msg>* latest,
                  bool inclusive = false) {
  Msg m;
  if (!absorbBefore(queue, t, &m, inclusive))
    return false;
  *latest = m;
  return true;
}

/// Commands stamped with the time they take effect: calls use(value) on those due at t (stamped
/// at or before it), in stamp order, and drops them.
template <typename Map, typename Use>
void applyDue(Map& pending, const ros::Time& t, Use use) {
  while (!pending.empty() && pending.begin()->first <= t) {
    use(pending.begin()->second);
    pending.erase(pending.begin());
  }
}

/// Serves `queue` until ready() holds or timeout_s of wall time has passed (ROS time stands
/// still while a lockstep node holds the simulator); false on the timeout, true once ready (or
/// when ROS shuts down).
template <typename Ready>
bool serveUntil(ros::CallbackQueue& queue, double timeout_s, Ready ready) {
  const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(timeout_s);
  while (ros::ok() && !ready()) {
    if (ros::WallTime::now() > deadline)
      return false;
    queue.callAvailable(ros::WallDuration(0.0005));
  }
  return true;
}

/// The arrival of a periodic stream (IMU, ESC, joint states) that a lockstep node reads by
/// stamp beside the sample it answers. Messages of one connection arrive in order, but those of
/// two connections need not: the odometry of tick k can be read before the IMU sample of tick
/// k-1 when the node was not scheduled in between. So before using "the stream's data stamped
/// before t" a node waits until completeBefore(t): one message stamped at or after t has come,
/// or the last one has and the next (the last spacing on) is not due before t.
class StreamWatch {
 public:
  void saw(const ros::Time& stamp) {
    if (any_ && stamp > last_)
      period_ = stamp - last_;
    if (!any_ || stamp > last_)
      last_ = stamp;
    any_ = true;
  }
  /// No message is coming for `stamp` (its sender said so: the simulator's sim/withheld): the
  /// stream is complete up to it, its spacing unchanged.
  void skipped(const ros::Time& stamp) {
    if (!any_ || stamp > last_)
      last_ = stamp;
    any_ = true;
  }
  bool completeBefore(const ros::Time& t) const {
    if (!any_)
      return false;
    if (last_ >= t)
      return true;
    // The next one is due at last + period; a microsecond of slack absorbs the nanosecond
    // rounding of simulated stamps (the wait is for the lockstep, whose periods are exact).
    return period_ > ros::Duration(0) && last_ + period_ + ros::Duration(0, 1000) >= t;
  }
  bool any() const { return any_; }

 private:
  bool any_ = false;
  ros::Time last_;
  ros::Duration period_;
};

/// The announcements of one sender of stamped on/off commands (SwitchCommand). Such commands
/// come on a connection of their own, so nothing orders them with the lockstep's data: a command
/// published a sample ahead can still arrive after the receiver has passed its stamp. A sender
/// that says another command `follows` is therefore waited for: the state at t is known once a
/// command stamped at or after t has come (commands of one connection arrive in stamp order), or
/// when the last one announced none.
class SwitchStream {
 public:
  void saw(const ros::Time& stamp, bool follows) {
    if (stamp > last_)
      last_ = stamp;
    follows_ = follows;
  }
  /// No command due at or before t can still come (a microsecond of slack absorbs the nanosecond
  /// rounding of stamps computed from simulated time).
  bool knownAt(const ros::Time& t) const {
    return !follows_ || last_ + ros::Duration(0, 1000) >= t;
  }
  /// Waited for in vain (the sender stopped): not waited for again until it announces anew.
  void giveUp() { follows_ = false; }

 private:
  ros::Time last_;
  bool follows_ = false;
};

}  // namespace flyaware
