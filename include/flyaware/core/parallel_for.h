// fn(i) for every i in [0, n) on up to `threads` threads, the caller's among them. Each thread
// takes the next index from a shared counter, so long and short items balance; what fn writes for
// index i must depend on i alone (its own output slot) for the result not to depend on the
// threads. An exception thrown by fn stops the other threads taking new indices and is rethrown
// in the caller once they have finished.
#pragma once

#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace flyaware {

template <typename Fn>
void parallelFor(int n, int threads, const Fn& fn) {
  std::atomic<int> next{0};
  std::atomic<bool> stop{false};
  std::exception_ptr error;
  std::mutex error_mutex;
  auto work = [&] {
    for (int i = next++; i < n && !stop; i = next++) {
      try {
        fn(i);
      } catch (...) {
        std::lock_guard<std::mutex> lock(error_mutex);
        if (!error)
          error = std::current_exception();
        stop = true;
      }
    }
  };
  std::vector<std::thread> helpers;
  for (int t = 1; t < std::min(threads, n); ++t)
    helpers.emplace_back(work);
  work();
  for (std::thread& t : helpers)
    t.join();
  if (error)
    std::rethrow_exception(error);
}

}  // namespace flyaware
