#include "flyaware/sim/render_worker.h"

namespace flyaware::sim {

RenderWorker::RenderWorker(Simulator& sim, Done done) : sim_(sim), done_(std::move(done)) {
  if (sim_.renderBackend() == "none")
    return;
  if (sim_.releaseRenderContext())
    thread_ = std::thread(&RenderWorker::loop, this);
  else
    sim_.acquireRenderContext();
}

RenderWorker::~RenderWorker() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  cv_.notify_all();
  if (thread_.joinable())
    thread_.join();
}

void RenderWorker::capture(std::int64_t stamp_ns) {
  if (!thread_.joinable()) {
    sim_.captureCamera();
    done_(sim_.renderCaptured(), stamp_ns);
    return;
  }
  std::unique_lock<std::mutex> lock(mutex_);
  cv_.wait(lock, [this] { return !pending_; });  // the previous frame is out
  sim_.captureCamera();
  stamp_ns_ = stamp_ns;
  pending_ = true;
  cv_.notify_all();
}

void RenderWorker::loop() {
  sim_.acquireRenderContext();
  std::unique_lock<std::mutex> lock(mutex_);
  while (true) {
    cv_.wait(lock, [this] { return pending_ || stop_; });
    if (stop_)
      return;
    const std::int64_t stamp = stamp_ns_;
    lock.unlock();
    done_(sim_.renderCaptured(), stamp);
    lock.lock();
    pending_ = false;
    cv_.notify_all();
  }
}

}  // namespace flyaware::sim
