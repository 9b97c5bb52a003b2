// The lockstep nodes' stamped queues: absorbBefore takes what is stamped before a sample,
// applyDue runs the commands due at it, StreamWatch tells when every message of a periodic
// stream stamped before a sample has arrived (or not yet: the node must wait), and SwitchStream
// when a stamped command its sender announced may still come. No ROS master.
#include <gtest/gtest.h>
#include <ros/time.h>
#include <std_msgs/Header.h>

#include <map>

#include "flyaware/ros/stamped_queue.h"

namespace flyaware {
namespace {

struct Msg {
  std_msgs::Header header;
  int value = 0;
};

Msg at(double t, int value) {
  Msg m;
  m.header.stamp = ros::Time(t);
  m.value = value;
  return m;
}

TEST(StampedQueueTest, AbsorbBeforeTakesTheLatestStampedBeforeTheSampleAndKeepsTheRest) {
  std::deque<Msg> q{at(1.0, 1), at(2.0, 2), at(3.0, 3)};
  Msg latest;
  ASSERT_TRUE(absorbBefore(q, ros::Time(3.0), &latest));
  EXPECT_EQ(latest.value, 2);
  ASSERT_EQ(q.size(), 1u);
  EXPECT_FALSE(absorbBefore(q, ros::Time(3.0), &latest));
  EXPECT_TRUE(absorbBefore(q, ros::Time(3.0), &latest, /*inclusive=*/true));
  EXPECT_EQ(latest.value, 3);
  std::optional<Msg> none;
  std::deque<Msg> empty;
  EXPECT_FALSE(absorbBefore(empty, ros::Time(3.0), &none));
  EXPECT_FALSE(none.has_value());
}

TEST(StampedQueueTest, ApplyDueRunsTheCommandsDueInStampOrder) {
  std::map<ros::Time, int> pending{{ros::Time(2.0), 2}, {ros::Time(1.0), 1}, {ros::Time(5.0), 5}};
  std::vector<int> used;
  applyDue(pending, ros::Time(2.0), [&](int v) { used.push_back(v); });
  EXPECT_EQ(used, (std::vector<int>{1, 2}));
  EXPECT_EQ(pending.size(), 1u);
}

// The simulator's 500 Hz ticks: stamps k * 2 ms, some a nanosecond off (sim time is a double).
ros::Time tick(int k) {
  ros::Time t;
  t.fromNSec(static_cast<uint64_t>(k) * 2000000u + (k % 3 == 1 ? 1u : 0u) - (k % 3 == 2 ? 1u : 0u));
  return t;
}

TEST(StreamWatchTest, NothingSeenIsNeverComplete) {
  StreamWatch w;
  EXPECT_FALSE(w.any());
  EXPECT_FALSE(w.completeBefore(ros::Time(0.01)));
}

TEST(StreamWatchTest, OneStampedAtOrAfterTheSampleMakesItComplete) {
  StreamWatch w;
  w.saw(tick(5));
  EXPECT_TRUE(w.completeBefore(tick(5)));
  EXPECT_TRUE(w.completeBefore(tick(4)));
  EXPECT_FALSE(w.completeBefore(tick(6)));  // one sample only: its period is not known
}

TEST(StreamWatchTest, TheSampleOfThePreviousTickCompletesItOnceThePeriodIsKnown) {
  StreamWatch w;
  for (int k = 0; k <= 4; ++k)
    w.saw(tick(k));
  EXPECT_TRUE(w.completeBefore(tick(5)));  // the next (tick 5) is not before tick 5
}

TEST(StreamWatchTest, TheSampleOfThePreviousTickMissingIsIncomplete) {
  // The odometry of tick 5 read before the IMU sample of tick 4 (two connections).
  StreamWatch w;
  for (int k = 0; k <= 3; ++k)
    w.saw(tick(k));
  EXPECT_FALSE(w.completeBefore(tick(5)));
  w.saw(tick(4));
  EXPECT_TRUE(w.completeBefore(tick(5)));
}

TEST(StreamWatchTest, ASlowerStreamIsCompleteUntilItsNextSampleIsDue) {
  // Joint states at 100 Hz (every 5th tick), read beside samples of every tick.
  StreamWatch w;
  w.saw(tick(0));
  w.saw(tick(5));
  for (int k = 6; k <= 10; ++k)
    EXPECT_TRUE(w.completeBefore(tick(k))) << k;
  EXPECT_FALSE(w.completeBefore(tick(11)));  // tick 10's has not come
}

TEST(StreamWatchTest, ARepeatedOrOlderStampDoesNotChangeThePeriod) {
  // The simulator repeats its first tick until every node is up.
  StreamWatch w;
  w.saw(tick(0));
  w.saw(tick(0));
  w.saw(tick(1));
  w.saw(tick(1));
  EXPECT_TRUE(w.completeBefore(tick(2)));
  w.saw(tick(0));
  EXPECT_TRUE(w.completeBefore(tick(2)));
  EXPECT_FALSE(w.completeBefore(tick(3)));
}

TEST(SwitchStreamTest, ASenderThatAnnouncesNothingIsNeverWaitedFor) {
  SwitchStream s;
  EXPECT_TRUE(s.knownAt(ros::Time(1.0)));  // nothing heard of it
  s.saw(ros::Time(2.0), /*follows=*/false);
  EXPECT_TRUE(s.knownAt(ros::Time(5.0)));
}

TEST(SwitchStreamTest, AnAnnouncedCommandIsWaitedForPastTheLastStamp) {
  SwitchStream s;
  s.saw(ros::Time(1.01), /*follows=*/true);  // a mission sample at 1.00 s, stamped ahead
  EXPECT_TRUE(s.knownAt(ros::Time(1.008)));
  EXPECT_TRUE(s.knownAt(ros::Time(1.01)));
  ros::Time rounded;  // the same tick computed from simulated time, a nanosecond on
  rounded.fromNSec(ros::Time(1.01).toNSec() + 1);
  EXPECT_TRUE(s.knownAt(rounded));
  EXPECT_FALSE(s.knownAt(ros::Time(1.012))) << "the next command may be due here";
  s.saw(ros::Time(1.02), /*follows=*/true);
  EXPECT_TRUE(s.knownAt(ros::Time(1.012)));
  s.saw(ros::Time(1.03), /*follows=*/false);  // the last one
  EXPECT_TRUE(s.knownAt(ros::Time(9.0)));
}

TEST(SwitchStreamTest, GivingUpStopsTheWaitUntilTheSenderAnnouncesAgain) {
  SwitchStream s;
  s.saw(ros::Time(1.0), /*follows=*/true);
  ASSERT_FALSE(s.knownAt(ros::Time(2.0)));
  s.giveUp();
  EXPECT_TRUE(s.knownAt(ros::Time(2.0)));
  s.saw(ros::Time(2.5), /*follows=*/true);
  EXPECT_TRUE(s.knownAt(ros::Time(2.5)));
  EXPECT_FALSE(s.knownAt(ros::Time(2.6)));
}

TEST(SwitchStreamTest, AnOlderStampDoesNotMoveTheLastBack) {
  SwitchStream s;
  s.saw(ros::Time(2.0), /*follows=*/true);
  s.saw(ros::Time(1.0), /*follows=*/true);
  EXPECT_TRUE(s.knownAt(ros::Time(2.0)));
}

}  // namespace
}  // namespace flyaware
