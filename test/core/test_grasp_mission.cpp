#include "flyaware/core/grasp_mission.h"

#include <gtest/gtest.h>

#include <map>
#include <vector>

namespace flyaware {
namespace {

// The end effector's z in the base frame with the arm at theta = 0.5 rad [m].
double eeOffsetZ(const PlatformParams& platform) {
  DeltaKinematics k(platform.delta);
  return (k.forward(Eigen::Vector3d::Constant(0.5)).value() - platform.p_mb_m).z();
}

// Flies the mission with a vehicle that tracks its reference exactly (one sample late), an arm
// held at theta = 0.5 rad, and a grasp confirmed `grasp_delay_s` after the suction face reaches
// the object's top (the DOB's external force shows the touch first).
class Flight {
 public:
  explicit Flight(GraspMissionParams p = {}) : params_(p), mission_(platform_, p) {
    answer_.found = true;
    answer_.label = "coffee can";
    answer_.mass_kg = 0.4;
    answer_.center_w = Eigen::Vector3d(2.5, 0.0, 0.81);
    answer_.height_m = 0.12;
  }

  void run(double seconds) {
    for (int i = 0; i < static_cast<int>(seconds * 100.0); ++i)
      step();
  }
  // Flies to the release with a load the DOB still shows after the let-go (the phase asserted
  // by the caller).
  void runToTheReleaseWithALoadThatStays() {
    ee_z_ = eeOffsetZ(platform_);
    load_stays_ = true;
    runUntil(MissionPhase::kRelease);
  }
  // Steps until the mission enters `phase`, for up to 90 s.
  void runUntil(MissionPhase phase) {
    for (int i = 0; i < 9000 && mission_.phase() != phase; ++i)
      step();
  }
  void step() {
    MissionInputs in;
    in.t_s = t_;
    in.p_w = p_;
    in.theta_rad = Eigen::Vector3d::Constant(0.5);
    in.grasp_state = grasp_;
    in.external_force_z_n = touching_ ? 2.0 : 0.0;
    in.actuator_fault = actuator_fault_;
    in.estimate_valid = estimate_valid_;
    const MissionOutput out = mission_.step(in, [this](double wait_s) {
      polls_.push_back({t_, wait_s});
      PresensePoll r;
      if (t_ >= answer_after_s_) {
        r.status = PresensePoll::Status::kAnswered;
        r.answer = answer_;
      }
      return r;
    });
    for (const MissionStatusData& st : out.entered)
      phases_.push_back(st.phase);
    for (const auto& [s, on] : out.commanded)
      switched_[s].push_back(on);
    if (out.request_presense) {
      requested_at_ = t_;
      answer_after_s_ = t_ + answer_delay_s_;
    }
    p_ = out.reference.p;
    // The suction face (O_E 0.012 m above it) at the object's top: touching.
    const double face_z = p_.z() + ee_z_ - platform_.suction_depth_m;
    const bool suction = mission_.switchState(MissionSwitch::kSuction).value_or(false);
    touching_ = suction && face_z <= answer_.center_w.z() + 0.5 * answer_.height_m + 1e-4;
    if (touching_ && touch_t_ < 0.0)
      touch_t_ = t_;
    if (suction && touch_t_ >= 0.0 && t_ - touch_t_ > grasp_delay_s_)
      grasp_ = GraspState::kGrasped;
    if ((!suction || dropped_) && !load_stays_ && grasp_ == GraspState::kGrasped)
      grasp_ = GraspState::kFree;
    t_ += 0.01;
  }

  PlatformParams platform_;
  GraspMissionParams params_;
  GraspMission mission_;
  PresenseAnswer answer_;
  double t_ = 0.0, answer_delay_s_ = 0.2, answer_after_s_ = 1e9, requested_at_ = -1.0;
  double grasp_delay_s_ = 0.6, touch_t_ = -1.0;
  double ee_z_ = -0.2;  // set from the kinematics in the tests
  Eigen::Vector3d p_ = Eigen::Vector3d(0.0, 0.0, 0.22);
  GraspState grasp_ = GraspState::kFree;
  bool touching_ = false;
  bool dropped_ = false;     // the object fell off the cup: the estimator's grasp state is free
  bool load_stays_ = false;  // the DOB shows a load after the let-go (a rotor short of thrust)
  std::string actuator_fault_;
  bool estimate_valid_ = true;
  std::vector<MissionPhase> phases_;
  std::map<MissionSwitch, std::vector<bool>> switched_;
  std::vector<std::pair<double, double>> polls_;
};

TEST(GraspMissionTest, FliesEveryPhaseInOrderAndLands) {
  Flight f;
  f.ee_z_ = eeOffsetZ(f.platform_);
  f.run(120.0);
  using P = MissionPhase;
  const std::vector<P> expected = {
      P::kTakeoff, P::kGotoPresense, P::kPresense, P::kApproach, P::kDescend, P::kGrasp, P::kLift,
      P::kHover,   P::kTransport,    P::kPlace,    P::kRelease,  P::kRetreat, P::kLand,  P::kDone};
  EXPECT_EQ(f.phases_, expected);
  const MissionStatusData st = f.mission_.status();
  EXPECT_FALSE(st.failed);
  EXPECT_EQ(st.reason, "placed and landed");
  EXPECT_EQ(st.label, "coffee can");
  EXPECT_DOUBLE_EQ(st.object_mass_kg, 0.4);
  EXPECT_EQ(f.switched_[MissionSwitch::kCalibrate], (std::vector<bool>{true, false}));
  EXPECT_EQ(f.switched_[MissionSwitch::kAttach], (std::vector<bool>{true, false, false}));
  EXPECT_EQ(f.switched_[MissionSwitch::kSuction], (std::vector<bool>{true, false, false}));
  EXPECT_NEAR(f.p_.z(), 0.25, 1e-9);  // down on the floor's landing height
}

TEST(GraspMissionTest, DescentTouchesWithTheSuctionFaceOnTheTop) {
  Flight f;
  f.ee_z_ = eeOffsetZ(f.platform_);
  while (f.mission_.phase() != MissionPhase::kDescend && f.t_ < 60.0)
    f.step();
  ASSERT_EQ(f.mission_.phase(), MissionPhase::kDescend);
  // The approach ends approach_clearance_m above the top (at the suction face).
  const double top = f.answer_.center_w.z() + 0.5 * f.answer_.height_m;
  const double touch_z = top - f.ee_z_ + f.platform_.suction_depth_m;
  EXPECT_NEAR(f.p_.z(), touch_z + f.params_.approach_clearance_m, 1e-3);
  double min_z = 1e9;
  while (f.mission_.phase() == MissionPhase::kDescend && f.t_ < 60.0) {
    f.step();
    min_z = std::min(min_z, f.p_.z());
  }
  EXPECT_EQ(f.mission_.phase(), MissionPhase::kGrasp);  // the touch force ended the descent
  EXPECT_NEAR(min_z, touch_z, 2e-3);
}

TEST(GraspMissionTest, NothingFoundAbortsToAHoverWhereItIs) {
  Flight f;
  f.ee_z_ = eeOffsetZ(f.platform_);
  f.answer_.found = false;
  f.answer_.reason = "no object matches 'the red can'";
  f.run(30.0);
  ASSERT_EQ(f.mission_.phase(), MissionPhase::kAbort);
  const MissionStatusData st = f.mission_.status();
  EXPECT_TRUE(st.failed);
  EXPECT_EQ(st.reason,
            "pre-sensing found nothing: no object matches 'the red can': hovering where it is");
  EXPECT_TRUE(f.p_.isApprox(f.params_.presense_position_m, 0.05));
}

TEST(GraspMissionTest, LockstepTakesTheAnswerExactlyPresenseWaitAfterTheRequest) {
  GraspMissionParams p;
  p.lockstep = true;
  p.presense_wait_s = 0.5;
  Flight f(p);
  f.ee_z_ = eeOffsetZ(f.platform_);
  f.answer_delay_s_ = 0.0;  // in already: still not taken before the wait
  while (f.mission_.phase() != MissionPhase::kApproach && f.t_ < 60.0)
    f.step();
  ASSERT_EQ(f.polls_.size(), 1u);  // once: at the first sample presense_wait_s after
  EXPECT_GE(f.polls_[0].first - f.requested_at_, 0.5 - 1e-9);
  EXPECT_LT(f.polls_[0].first - f.requested_at_, 0.5 + 0.011);
  EXPECT_DOUBLE_EQ(f.polls_[0].second, p.presense_timeout_s);  // waited for, not polled
  // In lockstep every switch has a state from the start.
  EXPECT_TRUE(f.mission_.switchState(MissionSwitch::kAttach).has_value());
}

TEST(GraspMissionTest, LockstepAbortsWhenTheAnswerDoesNotCome) {
  GraspMissionParams p;
  p.lockstep = true;
  Flight f(p);
  f.answer_delay_s_ = 1e9;
  f.run(30.0);
  EXPECT_EQ(f.mission_.phase(), MissionPhase::kAbort);
  EXPECT_NE(f.mission_.status().reason.find("did not answer"), std::string::npos);
}

TEST(GraspMissionTest, NoLoadAfterTheLiftAborts) {
  Flight f;
  f.ee_z_ = eeOffsetZ(f.platform_);
  f.grasp_delay_s_ = 1e9;
  f.run(60.0);
  EXPECT_EQ(f.mission_.phase(), MissionPhase::kAbort);
  EXPECT_NE(f.mission_.status().reason.find("no grasp"), std::string::npos);
}

TEST(GraspMissionTest, NoTransportHoldsTheObjectInHover) {
  GraspMissionParams p;
  p.transport = false;
  Flight f(p);
  f.ee_z_ = eeOffsetZ(f.platform_);
  f.run(60.0);
  EXPECT_EQ(f.mission_.phase(), MissionPhase::kDone);
  EXPECT_EQ(f.mission_.status().reason, "holding the object in hover");
  EXPECT_EQ(f.grasp_, GraspState::kGrasped);
}

// An odometry gap: the reference resumes where it stopped (the mission's clock paused), and a
// gap beyond odometry_lost_abort_s aborts to a hover where the vehicle is.
TEST(GraspMissionTest, AnOdometryGapPausesTheMissionAndALongOneAborts) {
  Flight f;
  f.run(2.0);  // climbing / on its way to the pre-sensing pose
  const MissionPhase phase = f.mission_.phase();
  const Eigen::Vector3d before = f.p_;
  f.t_ += 0.3;  // 0.3 s of odometry lost
  f.step();
  EXPECT_EQ(f.mission_.phase(), phase);
  EXPECT_LT((f.p_ - before).norm(), 0.05);  // one sample on, not 0.3 s along the segment
  f.run(1.0);
  const Eigen::Vector3d hold = f.p_;
  f.t_ += 1.5;  // 1.5 s lost
  f.step();
  EXPECT_EQ(f.mission_.phase(), MissionPhase::kAbort);
  EXPECT_TRUE(f.mission_.status().failed);
  EXPECT_NE(f.mission_.status().reason.find("odometry lost"), std::string::npos);
  EXPECT_LT((f.p_ - hold).norm(), 0.05);  // hovers where it is
}

TEST(GraspMissionTest, AnObjectLostInTransportAbortsToAHover) {
  Flight f;
  f.ee_z_ = eeOffsetZ(f.platform_);
  f.runUntil(MissionPhase::kTransport);
  ASSERT_EQ(f.mission_.phase(), MissionPhase::kTransport);
  f.run(0.5);
  EXPECT_EQ(f.mission_.phase(), MissionPhase::kTransport);
  f.dropped_ = true;
  f.run(0.1);  // free, but not yet for object_lost_s
  EXPECT_EQ(f.mission_.phase(), MissionPhase::kTransport);
  f.run(0.15);
  EXPECT_EQ(f.mission_.phase(), MissionPhase::kAbort);
  EXPECT_NE(f.mission_.status().reason.find("the object was lost in transport"), std::string::npos);
}

TEST(GraspMissionTest, AnActuatorFaultAbortsToAHoverWithItsReason) {
  Flight f;
  f.ee_z_ = eeOffsetZ(f.platform_);
  f.runUntil(MissionPhase::kTransport);
  ASSERT_EQ(f.mission_.phase(), MissionPhase::kTransport);
  f.run(0.3);
  const Eigen::Vector3d at = f.p_;
  f.actuator_fault_ = "rotor 1 short of thrust: about 70 % of its modelled thrust";
  f.step();
  EXPECT_EQ(f.mission_.phase(), MissionPhase::kAbort);
  EXPECT_TRUE(f.mission_.status().failed);
  EXPECT_NE(f.mission_.status().reason.find("rotor 1 short of thrust"), std::string::npos);
  f.run(1.0);  // hovers where it is
  EXPECT_LT((f.p_ - at).norm(), 0.1);
  EXPECT_EQ(f.mission_.phase(), MissionPhase::kAbort);
}

TEST(GraspMissionTest, AnUnconfirmedReleaseAbortsClimbingClearOfTheTable) {
  Flight f;
  f.runToTheReleaseWithALoadThatStays();
  ASSERT_EQ(f.mission_.phase(), MissionPhase::kRelease);
  const Eigen::Vector3d at = f.p_;
  f.run(f.params_.release_confirm_s - 0.1);
  EXPECT_EQ(f.mission_.phase(), MissionPhase::kRelease);
  f.run(0.2);
  EXPECT_EQ(f.mission_.phase(), MissionPhase::kAbort);
  EXPECT_TRUE(f.mission_.status().failed);
  EXPECT_NE(f.mission_.status().reason.find("the release is not confirmed"), std::string::npos);
  EXPECT_NE(f.mission_.status().reason.find("clear of the table"), std::string::npos);
  // Off the object's top by release_lift_m at the let-go, then up by abort_clearance_m.
  EXPECT_NEAR(f.p_.z() - at.z(), f.params_.release_lift_m, 0.005);
  f.run(3.0);
  EXPECT_NEAR(f.p_.z() - at.z(), f.params_.release_lift_m + f.params_.abort_clearance_m, 0.01);
  EXPECT_LT((f.p_ - at).head<2>().norm(), 1e-6);
  EXPECT_EQ(f.mission_.phase(), MissionPhase::kAbort);
}

TEST(GraspMissionTest, TheReleaseWaitsOutAnEstimateHeldForLostInputs) {
  Flight f;
  f.runToTheReleaseWithALoadThatStays();
  ASSERT_EQ(f.mission_.phase(), MissionPhase::kRelease);
  f.estimate_valid_ = false;  // the IMU gone: the estimator holds its estimate
  f.run(2.0 * f.params_.release_confirm_s);
  EXPECT_EQ(f.mission_.phase(), MissionPhase::kRelease);
  f.estimate_valid_ = true;  // back: the release confirmed shortly after
  f.run(0.5 * f.params_.release_confirm_s);
  EXPECT_EQ(f.mission_.phase(), MissionPhase::kRelease);
  f.load_stays_ = false;
  f.run(0.1);
  EXPECT_EQ(f.mission_.phase(), MissionPhase::kRetreat);
}

TEST(GraspMissionTest, AnActuatorFaultAtTheTableClimbsClearBeforeItHovers) {
  Flight f;
  f.ee_z_ = eeOffsetZ(f.platform_);
  f.runUntil(MissionPhase::kPlace);
  ASSERT_EQ(f.mission_.phase(), MissionPhase::kPlace);
  f.run(0.3);
  const Eigen::Vector3d at = f.p_;
  f.actuator_fault_ = "rotor 1 short of thrust: about 70 % of its modelled thrust";
  f.run(3.0);
  EXPECT_EQ(f.mission_.phase(), MissionPhase::kAbort);
  EXPECT_NE(f.mission_.status().reason.find("rotor 1 short of thrust"), std::string::npos);
  EXPECT_NEAR(f.p_.z() - at.z(), f.params_.abort_clearance_m, 0.02);
}

TEST(GraspMissionTest, ValidateNamesTheKey) {
  GraspMissionParams p;
  EXPECT_EQ(p.validate(), "");
  p.cruise_speed_m_s = 0.0;
  EXPECT_NE(p.validate().find("cruise_speed_m_s"), std::string::npos);
  p = {};
  p.presense_position_m.x() = std::nan("");
  EXPECT_NE(p.validate().find("presense_position"), std::string::npos);
  p = {};
  p.presense_timeout_s = -1.0;
  EXPECT_NE(p.validate().find("presense_timeout_s"), std::string::npos);
  p = {};
  p.release_confirm_s = 0.0;
  EXPECT_NE(p.validate().find("release_confirm_s"), std::string::npos);
  p = {};
  p.abort_clearance_m = std::nan("");
  EXPECT_NE(p.validate().find("abort_clearance_m"), std::string::npos);
}

TEST(GraspMissionTest, PhaseNamesAreTheStatusStrings) {
  EXPECT_STREQ(phaseName(MissionPhase::kGotoPresense), "goto_presense");
  EXPECT_STREQ(phaseName(MissionPhase::kAbort), "abort");
}

}  // namespace
}  // namespace flyaware
