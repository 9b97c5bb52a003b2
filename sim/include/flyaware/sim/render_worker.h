// Renders the simulator's camera frames on a thread of its own, so that physics and the
// lockstep round trips go on while a frame renders. ROS-free.
#pragma once

#include <condition_variable>
#include <cstdint>
#include <functional>
#include <mutex>
#include <thread>

#include "flyaware/sim/simulator.h"

namespace flyaware::sim {

class RenderWorker {
 public:
  /// done(frame, stamp_ns) gets each rendered frame (or why it failed), on the worker thread;
  /// in the caller's thread when the renderer cannot hand its context to another thread.
  using Done = std::function<void(Result<RgbdFrame>, std::int64_t stamp_ns)>;
  RenderWorker(Simulator& sim, Done done);
  ~RenderWorker();
  RenderWorker(const RenderWorker&) = delete;
  RenderWorker& operator=(const RenderWorker&) = delete;

  /// Captures the scene now (after the previous frame is out) and renders it.
  void capture(std::int64_t stamp_ns);

 private:
  void loop();

  Simulator& sim_;
  Done done_;
  std::thread thread_;
  std::mutex mutex_;
  std::condition_variable cv_;
  bool pending_ = false, stop_ = false;
  std::int64_t stamp_ns_ = 0;
};

}  // namespace flyaware::sim
