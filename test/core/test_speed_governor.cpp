// The rotors' speed governor from ESC telemetry (speed_governor.h).
#include "flyaware/core/speed_governor.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace flyaware {
namespace {

constexpr std::int64_t kTick = 2000000;  // 500 Hz

// A rotor pair as the simulator has them: first-order toward `reach` x the command (an open-loop
// ESC on a sagging pack), the telemetry the speed at each tick.
struct Rotors {
  std::array<double, 4> w{1364.0, 1364.0, 1364.0, 1364.0};
  std::array<double, 4> reach{0.95, 0.97, 1.0, 1.03};
  double tau = 0.0294;
  void step(const std::array<double, 4>& cmd) {
    const double a = 1.0 - std::exp(-2e-3 / tau);
    for (int i = 0; i < 4; ++i)
      w[i] += a * (reach[i] * cmd[i] - w[i]);
  }
};

// Flies 5 s of a varying demand with the governor's correction applied (or not); the rotors'
// speed error against what was asked at the end.
double flown(bool correct, SpeedGovernor* g, Rotors* r) {
  double worst = 0.0;
  Rotors ideal;  // an ESC that reaches what it is told: the speeds to reach
  ideal.reach = {1.0, 1.0, 1.0, 1.0};
  for (std::int64_t k = 0; k < 2500; ++k) {
    const std::int64_t t = k * kTick;
    const std::array<double, 4> seen = r->w;  // the speed at t, from the commands before t
    const double want = 1364.0 + 150.0 * std::sin(2.0 * M_PI * 0.5 * k * 2e-3);
    const std::array<double, 4> asked{want, want, want, want};
    const std::array<double, 4> cmd =
        correct ? SpeedGovernor::apply(asked, g->scale(), 100.0, 2500.0) : asked;
    g->command(t, cmd);  // (the aggregator feeds the commands first, then the telemetry)
    g->telemetry(t, seen);
    r->step(cmd);
    ideal.step({want, want, want, want});
    if (k > 2000)
      for (int i = 0; i < 4; ++i)
        worst = std::max(worst, std::abs(r->w[i] - ideal.w[i]) / ideal.w[i]);
  }
  return worst;
}

TEST(SpeedGovernor, LearnsEachRotorsShareOfItsCommand) {
  SpeedGovernor g;
  Rotors r;
  flown(false, &g, &r);
  for (int i = 0; i < 4; ++i)
    EXPECT_NEAR(g.scale()[i], r.reach[i], 0.002) << i;
}

TEST(SpeedGovernor, CommandsCorrectedByTheScaleReachTheSpeedAsked) {
  SpeedGovernor off({false}), on;
  Rotors r1, r2;
  const double uncorrected = flown(false, &off, &r1);
  const double corrected = flown(true, &on, &r2);
  EXPECT_GT(uncorrected, 0.04);  // 5 % short on the weakest rotor
  EXPECT_LT(corrected, 0.002);
  for (double s : off.scale())
    EXPECT_EQ(s, 1.0);  // off: the scale stays 1
}

TEST(SpeedGovernor, ApplyDividesByTheScaleWithinTheMixersLimits) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const std::array<double, 4> out =
      SpeedGovernor::apply({1000.0, 2400.0, 1000.0, 1000.0}, {0.8, 0.9, 1.5, nan}, 100.0, 2500.0);
  EXPECT_DOUBLE_EQ(out[0], 1250.0);
  EXPECT_DOUBLE_EQ(out[1], 2500.0);  // 2667 clamped to the mixer's maximum
  EXPECT_DOUBLE_EQ(out[2], 1000.0);  // a scale beyond 1 +- 0.25: left as the mixer set it
  EXPECT_DOUBLE_EQ(out[3], 1000.0);  // not finite: left
}

// What the telemetry would read, for when it is lost: the model's speed times the learned scale,
// the rotors it flew in `flown` within a few tenths of a percent; nothing from a stale command.
TEST(SpeedGovernor, ExpectsTheSpeedTheTelemetryWouldRead) {
  SpeedGovernor g;
  Rotors r;
  flown(false, &g, &r);
  const std::int64_t last = 2499 * kTick;
  const std::optional<std::array<double, 4>> w = g.expectedSpeed(last + kTick, 0.05);
  ASSERT_TRUE(w.has_value());
  for (int i = 0; i < 4; ++i)
    EXPECT_NEAR((*w)[i] / r.w[i], 1.0, 0.003) << i;
  EXPECT_FALSE(g.expectedSpeed(last + 30 * kTick, 0.05).has_value());  // 60 ms after it
  EXPECT_FALSE(g.expectedSpeed(last - kTick, 0.05).has_value());       // before it
  EXPECT_FALSE(SpeedGovernor().expectedSpeed(0, 0.05).has_value());    // no command yet
}

TEST(SpeedGovernor, ApplyLeavesAScaleBeyondTheGivenBound) {
  const std::array<double, 4> out = SpeedGovernor::apply(
      {1000.0, 1000.0, 1000.0, 1000.0}, {0.85, 1.15, 0.9, 1.0}, 100.0, 2500.0, 0.1);
  EXPECT_DOUBLE_EQ(out[0], 1000.0);
  EXPECT_DOUBLE_EQ(out[1], 1000.0);
  EXPECT_NEAR(out[2], 1111.111, 1e-3);
  EXPECT_DOUBLE_EQ(out[3], 1000.0);
}

TEST(SpeedGovernor, IgnoresSlowRotorsBadInputAndUnknownStamps) {
  SpeedGovernor g;
  EXPECT_TRUE(g.command(0, {100.0, 100.0, 100.0, 100.0}));
  EXPECT_TRUE(g.command(kTick, {100.0, 100.0, 100.0, 100.0}));
  EXPECT_TRUE(g.telemetry(kTick, {50.0, 50.0, 50.0, 50.0}));  // idle: below min_speed_rad_s
  EXPECT_EQ(g.scale()[0], 1.0);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(g.command(2 * kTick, {nan, 1.0, 1.0, 1.0}));
  EXPECT_FALSE(g.command(kTick, {1.0, 1.0, 1.0, 1.0}));         // not after the last
  EXPECT_FALSE(g.telemetry(99 * kTick, {1.0, 1.0, 1.0, 1.0}));  // no model at that stamp
  SpeedGovernorParams bad;
  bad.max_correction = 0.6;
  EXPECT_NE(bad.validate().find("max_correction"), std::string::npos);
}

}  // namespace
}  // namespace flyaware
