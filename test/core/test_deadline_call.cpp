// DeadlineCalls: an answer within the deadline, nothing past it while the late call is kept
// running, and the late call let go once it finishes.
#include "flyaware/core/deadline_call.h"

#include <gtest/gtest.h>

#include <future>
#include <memory>

namespace flyaware {
namespace {

TEST(DeadlineCallsTest, AnAnswerInTimeIsReturned) {
  DeadlineCalls<int> calls;
  const std::optional<int> r = calls.call([] { return 7; }, 30.0);
  ASSERT_TRUE(r.has_value());
  EXPECT_EQ(*r, 7);
  EXPECT_EQ(calls.leftRunning(), 0u);
}

TEST(DeadlineCallsTest, AHungCalleeDoesNotHoldTheCallerAndIsKeptUntilItEnds) {
  DeadlineCalls<int> calls;
  auto release = std::make_shared<std::promise<void>>();
  std::shared_future<void> released = release->get_future().share();
  // The callee blocks until released: past the 10 ms deadline the caller goes on.
  EXPECT_FALSE(calls
                   .call(
                       [released] {
                         released.wait();
                         return 1;
                       },
                       0.01)
                   .has_value());
  EXPECT_EQ(calls.leftRunning(), 1u);
  release->set_value();
  // The next call lets the finished one go (it waits for nothing but its own callee).
  released.wait();
  std::optional<int> r;
  for (int k = 0; k < 1000 && calls.leftRunning() != 0u; ++k)
    r = calls.call([] { return 2; }, 30.0);  // each call drops the calls that have ended
  EXPECT_EQ(calls.leftRunning(), 0u);
  ASSERT_TRUE(r.has_value());
  EXPECT_EQ(*r, 2);
}

}  // namespace
}  // namespace flyaware
