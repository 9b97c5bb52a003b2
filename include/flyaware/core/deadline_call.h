// A call with a deadline that cannot be held by a callee that hangs (a remote service): the
// callee runs on its own thread; past the deadline the caller goes on without its answer, and
// the call still running is kept until it finishes (a std::future from std::async would
// otherwise block in its destructor).
#pragma once

#include <chrono>
#include <functional>
#include <future>
#include <list>
#include <mutex>
#include <optional>

namespace flyaware {

template <typename T>
class DeadlineCalls {
 public:
  /// fn's result within timeout_s of wall time, else nothing (fn keeps running). Calls are
  /// serialised.
  std::optional<T> call(std::function<T()> fn, double timeout_s) {
    std::lock_guard<std::mutex> lock(mutex_);
    left_.remove_if([](const std::future<T>& f) {
      return f.wait_for(std::chrono::seconds(0)) == std::future_status::ready;
    });
    std::future<T> f = std::async(std::launch::async, std::move(fn));
    if (f.wait_for(std::chrono::duration<double>(timeout_s)) != std::future_status::ready) {
      left_.push_back(std::move(f));
      return std::nullopt;
    }
    return f.get();
  }

  /// Calls left running past their deadline and not finished when the last call began.
  std::size_t leftRunning() {
    std::lock_guard<std::mutex> lock(mutex_);
    return left_.size();
  }

 private:
  std::mutex mutex_;
  std::list<std::future<T>> left_;
};

}  // namespace flyaware
