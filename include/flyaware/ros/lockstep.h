// Lockstep plumbing for the nodes that answer the simulator's ticks (and run unchanged on the
// vehicle): the repeated first tick, and input streams read by stamp on a queue of their own.
#pragma once

#include <ros/callback_queue.h>
#include <ros/node_handle.h>
#include <ros/time.h>

#include <deque>
#include <map>
#include <optional>
#include <string>

#include "flyaware/SimWithheld.h"
#include "flyaware/ros/stamped_queue.h"

namespace flyaware {

/// The simulator repeats a tick until every node has answered it, so a node answers a sample
/// it has answered already with the same message again and leaves its state untouched (the
/// number of repeats is no input).
class LockstepAnswer {
 public:
  /// True when t was answered already (or is older): then republish() is called if t is the
  /// last sample answered, and the caller returns without stepping.
  template <typename Republish>
  bool repeated(const ros::Time& t, Republish republish) const {
    if (!answered_ || t > last_)
      return false;
    if (t == last_)
      republish();
    return true;
  }
  /// t was answered (stepped).
  void answered(const ros::Time& t) {
    last_ = t;
    answered_ = true;
  }
  bool any() const { return answered_; }
  const ros::Time& last() const { return last_; }

 private:
  ros::Time last_;
  bool answered_ = false;
};

/// Subscribes f to topic on the callback queue `queue` (served when the node wants its data),
/// with TCP_NODELAY.
template <typename Msg, typename F>
ros::Subscriber subscribeOnQueue(ros::NodeHandle& nh, const std::string& topic, int size,
                                 ros::CallbackQueue* queue, F f) {
  ros::SubscribeOptions o = ros::SubscribeOptions::create<Msg>(
      topic, size, [f](const boost::shared_ptr<const Msg>& m) { f(*m); }, ros::VoidPtr(), queue);
  o.transport_hints = ros::TransportHints().tcpNoDelay();
  return nh.subscribe(o);
}

/// A stamped input stream (IMU, ESC, joint states, estimates) read by stamp beside the sample a
/// node answers: its messages wait in a queue, `watch` tells whether all of those before t have
/// come, and absorbBefore(t) moves them into `latest`.
template <typename Msg>
struct StampedInput {
  std::deque<Msg> queue;
  StreamWatch watch;
  std::optional<Msg> latest;
  ros::Subscriber sub;

  /// max_kept > 0: older messages beyond that many are dropped.
  void subscribe(ros::NodeHandle& nh, const std::string& topic, int size, ros::CallbackQueue* cq,
                 std::size_t max_kept = 0) {
    sub = subscribeOnQueue<Msg>(nh, topic, size, cq, [this, max_kept](const Msg& m) {
      queue.push_back(m);
      watch.saw(m.header.stamp);
      while (max_kept > 0 && queue.size() > max_kept)
        queue.pop_front();
    });
  }
  bool absorbBefore(const ros::Time& t) { return flyaware::absorbBefore(queue, t, &latest); }
  /// f(m) on each queued message stamped before t, in the queue's order (not absorbed).
  template <typename F>
  void eachBefore(const ros::Time& t, F f) const {
    for (const Msg& m : queue)
      if (m.header.stamp < t)
        f(m);
  }
};

/// The simulator's fault injection (sim/withheld) says which streams' samples it withheld at
/// a tick: each named stream's watch skips that stamp, so the lockstep does not wait for it.
inline ros::Subscriber subscribeWithheld(ros::NodeHandle& nh, ros::CallbackQueue* queue,
                                         std::map<std::string, StreamWatch*> watches) {
  return subscribeOnQueue<SimWithheld>(nh, "sim/withheld", 20, queue,
                                       [watches](const SimWithheld& m) {
                                         for (const std::string& s : m.streams)
                                           if (const auto w = watches.find(s); w != watches.end())
                                             w->second->skipped(m.header.stamp);
                                       });
}

}  // namespace flyaware
