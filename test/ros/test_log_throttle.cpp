// FLYAWARE_WARN_THROTTLE's clock: the first message is printed whatever the time (roscpp's
// ROS_WARN_THROTTLE printed nothing while simulated time was below its period), then at most
// one per period.
#include <gtest/gtest.h>
#include <ros/console.h>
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

// Counts the warnings rosconsole prints.
struct WarnCounter : ros::console::LogAppender {
  int warnings = 0;
  void log(ros::console::Level level, const char*, const char*, const char*, int) override {
    if (level == ros::console::levels::Warn)
      ++warnings;
  }
};

TEST(LogThrottleTest, TheMacroPrintsAtSimulatedTimeBelowItsPeriodOncePerPeriod) {
  // Simulated time at 0.5 s, below the period: roscpp's ROS_WARN_THROTTLE would print nothing.
  ros::Time::init();
  ros::Time::setNow(ros::Time(0.5));
  WarnCounter counter;
  ros::console::register_appender(&counter);
  for (int i = 0; i < 5; ++i)
    FLYAWARE_WARN_THROTTLE(3600.0, "log throttle test %d", i);
  ros::console::deregister_appender(&counter);
  EXPECT_EQ(counter.warnings, 1);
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
