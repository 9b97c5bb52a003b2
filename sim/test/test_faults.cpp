// FaultSchedule: the fault list of scripts/experiment faults, its errors and what is active when.
#include "flyaware/sim/faults.h"

#include <gtest/gtest.h>

namespace flyaware::sim {
namespace {

TEST(FaultSchedule, ParsesEveryFaultWithItsDurationAndValue) {
  const Result<FaultSchedule> s = FaultSchedule::parse(
      "imu_dropout@12.5:0.2, motor_weak@20=0.6,gust@3:2,servo_stall@4:1=2,odom_delay@1");
  ASSERT_TRUE(s) << s.error().message;
  ASSERT_EQ(s.value().faults().size(), 5u);
  const Fault& imu = s.value().faults()[0];
  EXPECT_EQ(imu.kind, FaultKind::kImuDropout);
  EXPECT_DOUBLE_EQ(imu.start_s, 12.5);
  EXPECT_DOUBLE_EQ(imu.duration_s, 0.2);
  EXPECT_DOUBLE_EQ(s.value().faults()[1].value, 0.6);
  EXPECT_DOUBLE_EQ(s.value().faults()[2].value, 5.0);   // the gust's default
  EXPECT_DOUBLE_EQ(s.value().faults()[4].value, 0.05);  // the delay's default
  EXPECT_STREQ(faultName(s.value().faults()[3].kind), "servo_stall");
  EXPECT_TRUE(FaultSchedule::parse("").value().empty());
}

TEST(FaultSchedule, ActiveFaultsFollowTheirWindows) {
  const FaultSchedule s = FaultSchedule::parse(
                              "imu_dropout@1:0.2,imu_nan@1.1:1,motor_weak@2=0.7,gust@3:1=4,"
                              "suction_loss@5:1,esc_lost@6:1,odom_dropout@6.5:0.3,camera_lost@7")
                              .value();
  EXPECT_FALSE(s.at(0.999).any());
  EXPECT_EQ(s.at(1.0).imu, ActiveFaults::Imu::kWithheld);
  EXPECT_EQ(s.at(1.15).imu, ActiveFaults::Imu::kWithheld);  // a dropout beats NaN samples
  EXPECT_EQ(s.at(1.2).imu, ActiveFaults::Imu::kNan);        // the dropout's end is exclusive
  EXPECT_EQ(s.at(2.1).imu, ActiveFaults::Imu::kOk);
  EXPECT_DOUBLE_EQ(s.at(2.5).rotor_thrust_scale[0], 0.7);
  EXPECT_DOUBLE_EQ(s.at(100.0).rotor_thrust_scale[0], 0.7);  // no duration: to the end
  EXPECT_DOUBLE_EQ(s.at(3.5).gust_m_s.y(), 4.0);
  EXPECT_DOUBLE_EQ(s.at(4.0).gust_m_s.y(), 0.0);
  EXPECT_TRUE(s.at(5.5).suction_blocked);
  EXPECT_TRUE(s.at(6.6).esc_withheld && s.at(6.6).mocap_withheld);
  EXPECT_FALSE(s.at(6.8).mocap_withheld);
  EXPECT_TRUE(s.at(8.0).camera_withheld);
}

TEST(FaultSchedule, MalformedEntriesAreErrorsThatNameThem) {
  for (const char* bad :
       {"imu_dropout", "imu_dropout@", "warp_drive@1", "imu_dropout@-1", "imu_dropout@1:0",
        "imu_dropout@1:x", "imu_dropout@1=3", "motor_weak@1=1.5", "servo_stall@1=3",
        "odom_delay@1=0", "gust@1=nan", "gust@1=100", "imu_dropout@inf"}) {
    const Result<FaultSchedule> r = FaultSchedule::parse(bad);
    ASSERT_FALSE(r) << bad;
    EXPECT_NE(r.error().message.find(std::string(bad).substr(0, 5)), std::string::npos)
        << r.error().message;
  }
}

}  // namespace
}  // namespace flyaware::sim
