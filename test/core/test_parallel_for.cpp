// parallelFor: every index runs once whatever the thread count, per-index results match a serial
// run, and an exception in one item reaches the caller after the other threads have stopped.
#include "flyaware/core/parallel_for.h"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <mutex>
#include <set>
#include <stdexcept>
#include <thread>
#include <vector>

namespace flyaware {
namespace {

TEST(ParallelForTest, EveryIndexRunsOnce) {
  for (int threads : {1, 2, 4, 64}) {
    std::vector<std::atomic<int>> runs(257);
    parallelFor(257, threads, [&](int i) { ++runs[i]; });
    for (std::size_t i = 0; i < runs.size(); ++i)
      EXPECT_EQ(runs[i].load(), 1) << "index " << i << " with " << threads << " threads";
  }
}

TEST(ParallelForTest, ResultsInTheirSlotsMatchASerialRun) {
  auto work = [](int i) {  // uneven work: late items are long
    double s = 0.0;
    for (int k = 0; k < 2000 * (i % 7 + 1); ++k)
      s += std::sin(0.001 * k + i);
    return s;
  };
  std::vector<double> serial(40), parallel(40);
  parallelFor(40, 1, [&](int i) { serial[i] = work(i); });
  parallelFor(40, 3, [&](int i) { parallel[i] = work(i); });
  EXPECT_EQ(serial, parallel);
}

TEST(ParallelForTest, UsesMoreThanOneThreadWhenAsked) {
  // Two items that each wait for the other to start: only two threads finish them.
  std::atomic<int> started{0};
  std::set<std::thread::id> ids;
  std::mutex m;
  parallelFor(2, 2, [&](int) {
    ++started;
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(30);
    while (started < 2 && std::chrono::steady_clock::now() < deadline)
      std::this_thread::yield();
    std::lock_guard<std::mutex> lock(m);
    ids.insert(std::this_thread::get_id());
  });
  EXPECT_EQ(started.load(), 2);
  EXPECT_EQ(ids.size(), 2u);
}

TEST(ParallelForTest, NothingToDoRunsNothing) {
  int runs = 0;
  parallelFor(0, 4, [&](int) { ++runs; });
  EXPECT_EQ(runs, 0);
}

TEST(ParallelForTest, AnExceptionReachesTheCallerAndStopsTheItems) {
  for (int threads : {1, 2}) {
    std::atomic<int> runs{0};
    try {
      parallelFor(1000, threads, [&](int i) {
        ++runs;
        if (i == 3)
          throw std::runtime_error("item 3");
      });
      ADD_FAILURE() << "no exception with " << threads << " threads";
    } catch (const std::runtime_error& e) {
      EXPECT_STREQ(e.what(), "item 3");
    }
    if (threads == 1) {
      EXPECT_EQ(runs.load(), 4);  // items 0-3, none after the throw
    }
  }
}

}  // namespace
}  // namespace flyaware
