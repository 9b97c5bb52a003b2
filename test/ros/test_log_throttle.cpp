// FLYAWARE_WARN_THROTTLE's clock: the first message is printed whatever the time (roscpp's
// ROS_WARN_THROTTLE printed nothing while simulated time was below its period), then at most
// one per period.
#include <gtest/gtest.h>
#include <ros/time.h>

#include <atomic>
#include <cstdint>
#include <thread>
#include <vector>

#include "flyaware/ros/log_throttle.h"

namespace flyaware {
namespace {

TEST(LogThrottleTest, TheFirstMessageIsPrintedThenOnePerPeriod) {
  std::atomic<std::int64_t> last{-1};
  EXPECT_TRUE(throttleDue(&last, 0, 1.0));  // at once, even at time 0
  EXPECT_FALSE(throttleDue(&last, 500'000'000, 1.0));
  EXPECT_FALSE(throttleDue(&last, 999'999'999, 1.0));
  EXPECT_TRUE(throttleDue(&last, 1'000'000'000, 1.0));
  EXPECT_FALSE(throttleDue(&last, 1'500'000'000, 1.0));
  EXPECT_TRUE(throttleDue(&last, 7'000'000'000, 1.0));
}

TEST(LogThrottleTest, RoscppsThrottleOnSimulatedTimeWouldHavePrintedNothing) {
  // What ROS_WARN_THROTTLE checks (now >= last + period, last starting at 0) at sim t = 0.5 s.
  ros::Time::init();
  ros::Time::setNow(ros::Time(0.5));
  const double last_hit = 0.0, period = 1.0;
  EXPECT_FALSE(ros::Time::now().toSec() >= last_hit + period);
  std::atomic<std::int64_t> last{-1};
  EXPECT_TRUE(throttleDue(&last, wallNowNs(), period));
}

TEST(LogThrottleTest, OneOfManyThreadsPrints) {
  std::atomic<std::int64_t> last{-1};
  std::atomic<int> printed{0};
  std::vector<std::thread> threads;
  for (int i = 0; i < 8; ++i)
    threads.emplace_back([&] {
      for (int k = 0; k < 1000; ++k)
        if (throttleDue(&last, 42, 1.0))
          ++printed;
    });
  for (std::thread& t : threads)
    t.join();
  EXPECT_EQ(printed.load(), 1);
}

}  // namespace
}  // namespace flyaware
