// Time-stamped message queues for the lockstep nodes: a node uses another node's data only once
// it is stamped before the sample it answers, so every run sees the same data.
#pragma once

#include <ros/time.h>

#include <deque>
#include <optional>

namespace flyaware {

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

}  // namespace flyaware
