#include "flyaware/core/post_grasp_estimator.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace flyaware {
namespace {

constexpr double kG = 9.81, kCt = 1.81712e-6;
constexpr StampNs kTick = 10000000;  // 10 ms: the odometry rate

// A level hover of the vehicle (platform mass) carrying m_o at its face: rotor speeds that
// give thrust (m_a + m_o) g, the accelerometer reads g e3.
class Hover {
 public:
  explicit Hover(PostGraspEstimatorParams p = {}) : estimator_(platform_, p, MixerParams{}) {}

  // The rate controller's commands go to the estimator as the aggregator sends them; the ESC
  // telemetry only while `esc`.
  PostGraspOutput step(double m_o, double accel_z = kG, bool esc = true) {
    t_ += kTick;
    OdometrySample odom;
    odom.stamp_ns = t_;
    ImuSample imu{t_ - 1000000, Eigen::Vector3d(0, 0, accel_z), Eigen::Vector3d::Zero()};
    const double w = std::sqrt((platform_.mass_kg + m_o) * kG / (4.0 * kCt));
    estimator_.governorCommand(t_ - 3000000, {w, w, w, w});
    std::optional<EscSample> telemetry;
    if (esc) {
      estimator_.governorTelemetry(t_ - 3000000, {w, w, w, w});
      telemetry = EscSample{t_ - 2000000, {w, w, w, w}};
    }
    JointSample joints{{0.5, 0.5, 0.5}, {0.0, 0.0, 0.0}};
    return estimator_.step(odom, imu, telemetry, joints);
  }
  // Steps for the given seconds, returning the last output.
  PostGraspOutput run(double seconds, double m_o) {
    PostGraspOutput out;
    for (StampNs n = 0; n < static_cast<StampNs>(seconds * 100.0 + 0.5); ++n)
      out = step(m_o);
    return out;
  }
  PostGraspEstimator& estimator() { return estimator_; }
  StampNs now() const { return t_; }
  const PlatformParams& platform() const { return platform_; }

 private:
  PlatformParams platform_;
  PostGraspEstimator estimator_;
  StampNs t_ = 0;
};

PayloadPrior canPrior(double mass_kg) {
  Result<PayloadPrior> p =
      payloadPrior(mass_kg, Eigen::Vector3d(0.1, 0.1, 0.15), ShapeClass::kCylinder, 0.012);
  EXPECT_TRUE(p.ok());
  return p.value();
}

TEST(StampSecondsTest, RoundsAsRosTimeDoes) {
  EXPECT_DOUBLE_EQ(stampSeconds(1500000000), 1.5);
  EXPECT_DOUBLE_EQ(stampSeconds(0), 0.0);
  // ros::Duration(-0.3): sec = -1, nsec = 7e8.
  EXPECT_EQ(stampSeconds(-300000000), -1.0 + 1e-9 * 7e8);
}

TEST(PostGraspEstimatorTest, UnloadedHoverStaysFreeWithUnitGain) {
  Hover h;
  const PostGraspOutput out = h.run(2.0, 0.0);
  EXPECT_TRUE(out.inputs_valid);
  EXPECT_EQ(out.grasp_state, GraspState::kFree);
  EXPECT_EQ(out.object_mass_kg, 0.0);
  ASSERT_TRUE(out.system.has_value());
  EXPECT_EQ(out.system->stage, InertiaStage::kUnloaded);
  EXPECT_NEAR(out.system->model.system.mass_kg, h.platform().mass_kg, 1e-12);
  EXPECT_TRUE(out.system->model.gain.diag.isApprox(Eigen::Vector3d::Ones(), 1e-9));
  EXPECT_LT(out.external_force_n.norm(), 1e-6);
}

TEST(PostGraspEstimatorTest, GraspFromThePriorConvergesOnTheTrueMass) {
  Hover h;
  h.estimator().setPrior(canPrior(0.30));  // 25 % above the true 0.24 kg
  EXPECT_EQ(h.run(1.0, 0.0).system->stage, InertiaStage::kPresensed);
  // The load comes on: contact, then confirmed after the 0.5 s persistence.
  PostGraspOutput out = h.step(0.24);
  EXPECT_EQ(out.grasp_state, GraspState::kContact);
  out = h.run(0.6, 0.24);
  EXPECT_EQ(out.grasp_state, GraspState::kGrasped);
  out = h.run(3.0, 0.24);
  EXPECT_NEAR(out.object_mass_kg, 0.24, 0.24 * 0.01);
  EXPECT_EQ(out.system->stage, InertiaStage::kAdapted);
  EXPECT_TRUE(out.converged);
  EXPECT_NEAR(out.system->model.system.mass_kg, h.platform().mass_kg + out.object_mass_kg, 1e-9);
  // The object's MoI scaled with the mass (Eq. 5): K_k above 1 on every axis.
  EXPECT_TRUE((out.system->model.gain.diag.array() > 1.0).all());
}

TEST(PostGraspEstimatorTest, ConvergenceFollowsTheDobmGain) {
  // Converged five time constants m_a / c after the grasp: c = 20 gets there before c = 10.
  double converged_after_s[2] = {0.0, 0.0};
  const double gains[2] = {10.0, 20.0};
  for (int k = 0; k < 2; ++k) {
    PostGraspEstimatorParams p;
    p.dobm_gain = gains[k];
    Hover h(p);
    h.estimator().setPrior(canPrior(0.24));
    h.run(1.0, 0.0);
    PostGraspOutput out;
    while (out.grasp_state != GraspState::kGrasped)
      out = h.step(0.24);
    const StampNs grasped = h.now();
    while (!out.converged && h.now() - grasped < 100 * kTick * 10)
      out = h.step(0.24);
    converged_after_s[k] = stampSeconds(h.now() - grasped);
  }
  EXPECT_NEAR(converged_after_s[0], 5.0 * 1.379 / 10.0, 0.015);
  EXPECT_NEAR(converged_after_s[1], 5.0 * 1.379 / 20.0, 0.015);
}

TEST(PostGraspEstimatorTest, WithoutAPriorTheDobMassIsACube) {
  Hover h;
  h.run(1.0, 0.0);
  PostGraspOutput out = h.run(4.0, 0.3);
  ASSERT_EQ(out.grasp_state, GraspState::kGrasped);
  EXPECT_NEAR(out.object_mass_kg, 0.3, 0.003);
  EXPECT_EQ(out.system->stage, InertiaStage::kAdapted);
  EXPECT_NEAR(out.system->payload_mass_kg, out.object_mass_kg, 1e-12);
}

// The ESC telemetry lost while holding the can: the rotor speeds come from the commands sent
// (the governor's model of them), the estimate keeps running and says so; with the fallback off
// the same loss holds the estimate.
TEST(PostGraspEstimatorTest, LostEscTelemetryRunsOnTheCommandedSpeeds) {
  for (bool fallback : {true, false}) {
    PostGraspEstimatorParams p;
    p.esc_fallback = fallback;
    Hover h(p);
    h.estimator().setPrior(canPrior(0.24));
    h.run(1.0, 0.0);
    const PostGraspOutput held = h.run(3.0, 0.24);
    ASSERT_EQ(held.grasp_state, GraspState::kGrasped);
    ASSERT_FALSE(held.rotor_speeds_modelled);
    PostGraspOutput out;
    for (int k = 0; k < 200; ++k)  // 2 s without telemetry
      out = h.step(0.24, kG, false);
    EXPECT_EQ(out.inputs_valid, fallback) << fallback;
    EXPECT_EQ(out.rotor_speeds_modelled, fallback) << fallback;
    EXPECT_EQ(out.grasp_state, GraspState::kGrasped) << fallback;
    EXPECT_NEAR(out.object_mass_kg, 0.24, 0.005) << fallback;
    // The telemetry back: measured speeds again.
    out = h.step(0.24);
    EXPECT_TRUE(out.inputs_valid);
    EXPECT_FALSE(out.rotor_speeds_modelled);
  }
}

// The model behind the fallback: with the telemetry gone and the object let go, the commanded
// speeds of the lighter vehicle show the load leaving (the release is detected).
TEST(PostGraspEstimatorTest, ReleaseDetectedOnTheCommandedSpeeds) {
  Hover h;
  h.estimator().setPrior(canPrior(0.24));
  h.run(1.0, 0.0);
  ASSERT_EQ(h.run(3.0, 0.24).grasp_state, GraspState::kGrasped);
  PostGraspOutput out;
  for (int k = 0; k < 150; ++k)
    out = h.step(0.0, kG, false);
  EXPECT_TRUE(out.rotor_speeds_modelled);
  EXPECT_EQ(out.grasp_state, GraspState::kFree);
  EXPECT_EQ(out.object_mass_kg, 0.0);
}

TEST(PostGraspEstimatorTest, StaleOrNonFiniteInputHoldsTheEstimate) {
  Hover h;
  h.estimator().setPrior(canPrior(0.24));
  h.run(1.0, 0.0);
  const PostGraspOutput good = h.run(3.0, 0.24);
  ASSERT_TRUE(good.inputs_valid);
  // An IMU sample 60 ms old (stale_after_s 0.05).
  OdometrySample odom;
  odom.stamp_ns = h.now() + kTick;
  const double w = std::sqrt((1.379 + 0.24) * kG / (4.0 * kCt));
  EscSample esc{odom.stamp_ns - 1000000, {w, w, w, w}};
  ImuSample old{odom.stamp_ns - 60000000, Eigen::Vector3d(0, 0, kG), Eigen::Vector3d::Zero()};
  PostGraspOutput out = h.estimator().step(odom, old, esc, std::nullopt);
  EXPECT_FALSE(out.inputs_valid);
  EXPECT_EQ(out.object_mass_kg, good.object_mass_kg);
  // A NaN accelerometer sample: refused, nothing thrown, the mass held.
  odom.stamp_ns += kTick;
  ImuSample nan{odom.stamp_ns - 1000000,
                Eigen::Vector3d(0, 0, std::numeric_limits<double>::quiet_NaN()),
                Eigen::Vector3d::Zero()};
  out = h.estimator().step(odom, nan, esc, std::nullopt);
  EXPECT_FALSE(out.inputs_valid);
  EXPECT_EQ(out.object_mass_kg, good.object_mass_kg);
  EXPECT_TRUE(std::isfinite(out.system->model.system.mass_kg));
  // Three rotor speeds instead of four: refused.
  odom.stamp_ns += kTick;
  esc.speed_rad_s.pop_back();
  out = h.estimator().step(odom, std::nullopt, esc, std::nullopt);
  EXPECT_FALSE(out.inputs_valid);
  EXPECT_FALSE(out.no_input_yet);
}

TEST(PostGraspEstimatorTest, AttachedCarriesThePriorUntilTheTimeout) {
  Hover h;
  h.estimator().setPrior(canPrior(0.24));
  h.run(1.0, 0.0);
  h.estimator().setAttached(true, h.now() + kTick);
  PostGraspOutput out = h.step(0.0);
  EXPECT_EQ(out.grasp_state, GraspState::kFree);
  EXPECT_NEAR(out.system->payload_mass_kg, 0.24, 1e-12);  // the prior stands in
  // No load within attach_timeout_s (1 s): dropped once, and reported once.
  int dropped = 0;
  for (int i = 0; i < 150; ++i)
    dropped += h.step(0.0).attach_dropped ? 1 : 0;
  EXPECT_EQ(dropped, 1);
  EXPECT_EQ(h.step(0.0).system->payload_mass_kg, 0.0);
}

TEST(PostGraspEstimatorTest, LettingGoUnloadsAtOnceWhenTheLoadFalls) {
  for (bool at_let_go : {true, false}) {
    PostGraspEstimatorParams p;
    p.unload_at_let_go = at_let_go;
    Hover h(p);
    h.estimator().setPrior(canPrior(0.24));
    h.run(1.0, 0.0);
    h.estimator().setAttached(true, h.now());
    h.run(3.0, 0.24);
    h.estimator().setAttached(false, h.now() - 3 * 100 * kTick);
    PostGraspOutput out = h.run(0.1, 0.0);  // releasing: within the 0.5 s persistence
    EXPECT_EQ(out.grasp_state, GraspState::kReleasing);
    EXPECT_EQ(out.system->loaded, !at_let_go) << "unload_at_let_go " << at_let_go;
    // The load shows again with the suction off (a rotor short of thrust, the table): the
    // detector holds again, and the payload stays out until the next attach.
    out = h.run(0.3, 0.24);
    EXPECT_EQ(out.grasp_state, GraspState::kGrasped);
    EXPECT_EQ(out.system->loaded, !at_let_go) << "unload_at_let_go " << at_let_go;
    EXPECT_EQ(out.object_mass_kg > 0.0, !at_let_go);
    h.estimator().setAttached(true, h.now());
    out = h.step(0.24);
    EXPECT_TRUE(out.system->loaded);
    EXPECT_GT(out.object_mass_kg, 0.1);
  }
}

TEST(PostGraspEstimatorTest, ObjectEstimateSetsThePriorUnlessDisabled) {
  for (bool use : {true, false}) {
    PostGraspEstimatorParams p;
    p.use_object_estimate = use;
    Hover h(p);
    h.estimator().takeObjectEstimate(true, 0.3, 0.05, Eigen::Matrix3d::Identity() * 1e-4, 0.12);
    EXPECT_EQ(h.estimator().hasPrior(), use);
    h.estimator().takeObjectEstimate(false, 0.3, 0.05, Eigen::Matrix3d::Identity() * 1e-4, 0.12);
    EXPECT_EQ(h.estimator().hasPrior(), use);
  }
}

// Rotor vibration at 217 Hz on a 500 Hz accelerometer, 3 m/s^2: every sample goes through the
// anti-aliasing filter, and the 100 Hz DOB sees almost none of it (raw, a 4 N force).
TEST(PostGraspEstimatorTest, PrefilteredImuKeepsRotorVibrationOutOfTheDobForce) {
  const auto worstForce = [](bool filtered) {
    PostGraspEstimatorParams p;
    if (!filtered)
      p.accel_filter.cutoff_hz = 0.0;
    PlatformParams platform;
    PostGraspEstimator est(platform, p, MixerParams{});
    const double w = std::sqrt(platform.mass_kg * kG / (4.0 * kCt));
    double worst = 0.0;
    std::optional<ImuSample> imu;
    for (StampNs t = 2000000; t < 3000000000LL; t += 2000000) {  // the IMU at 500 Hz
      const double vib = 3.0 * std::sin(2.0 * M_PI * 217.0 * stampSeconds(t));
      imu = est.prefilterImu(
          ImuSample{t, Eigen::Vector3d(vib, 0.0, kG + vib), Eigen::Vector3d::Zero()});
      if (t % kTick != 0)
        continue;
      OdometrySample odom;
      odom.stamp_ns = t + 1000000;
      const PostGraspOutput out = est.step(odom, imu, EscSample{t, {w, w, w, w}},
                                           JointSample{{0.5, 0.5, 0.5}, {0.0, 0.0, 0.0}});
      if (t > 1000000000LL)
        worst = std::max(worst, out.external_force_n.norm());
    }
    return worst;
  };
  const double raw = worstForce(false), filtered = worstForce(true);
  EXPECT_GT(raw, 1.0);        // would read as a touch (0.5 N) and a grasp (0.6 N)
  EXPECT_LT(filtered, 0.15);  // under the grasp threshold with a margin
}

TEST(PostGraspEstimatorTest, PrefilterTakesARepeatedSampleOnce) {
  // The filter's state after a run must not depend on how often the first tick was repeated.
  const auto after = [](int repeats) {
    PostGraspEstimator est(PlatformParams{}, PostGraspEstimatorParams{}, MixerParams{});
    for (int r = 0; r < repeats; ++r)
      est.prefilterImu(ImuSample{0, Eigen::Vector3d(0.1, -0.2, 9.7), Eigen::Vector3d::Zero()});
    ImuSample s;
    for (StampNs t = 2000000; t < 50000000; t += 2000000)
      s = est.prefilterImu(ImuSample{t, Eigen::Vector3d(0.3 * std::sin(1e-7 * t), 0.0, 9.81),
                                     Eigen::Vector3d::Zero()});
    return s.specific_force_b;
  };
  const Eigen::Vector3d once = after(1);
  EXPECT_EQ(after(7), once);
  EXPECT_EQ(after(50), once);
}

TEST(PostGraspEstimatorTest, PrefilterStartsAfreshAfterAGap) {
  PostGraspEstimator est(PlatformParams{}, PostGraspEstimatorParams{}, MixerParams{});
  for (StampNs t = 0; t < 100000000; t += 2000000)
    est.prefilterImu(ImuSample{t, Eigen::Vector3d(0.0, 0.0, kG), Eigen::Vector3d::Zero()});
  // 0.5 s without a sample, then a different reading: taken as it is, not blended with the old.
  const ImuSample after = est.prefilterImu(
      ImuSample{600000000, Eigen::Vector3d(0.0, 0.0, 5.0), Eigen::Vector3d::Zero()});
  EXPECT_DOUBLE_EQ(after.specific_force_b.z(), 5.0);
  const ImuSample next = est.prefilterImu(
      ImuSample{602000000, Eigen::Vector3d(0.0, 0.0, kG), Eigen::Vector3d::Zero()});
  EXPECT_GT(next.specific_force_b.z(), 5.0);
  EXPECT_LT(next.specific_force_b.z(), 6.0);  // low-passed from 5 toward 9.81
}

TEST(PostGraspEstimatorTest, ValidateNamesTheKey) {
  PostGraspEstimatorParams p;
  EXPECT_EQ(p.validate(), "");
  p.no_prior_depth_m = 0.0;
  EXPECT_NE(p.validate().find("no_prior_depth_m"), std::string::npos);
  p = {};
  p.grasp.release_threshold_n = 1.0;
  EXPECT_NE(p.validate().find("release_threshold_n"), std::string::npos);
  p = {};
  p.dobm_gain = std::numeric_limits<double>::quiet_NaN();
  EXPECT_NE(p.validate().find("dobm_gain"), std::string::npos);
  p = {};
  p.fusion.hold_arm_speed_rad_s = -1.0;
  EXPECT_NE(p.validate().find("fusion_hold_arm_speed_rad_s"), std::string::npos);
  p = {};
  p.com_offset.settle_s = -0.1;
  EXPECT_NE(p.validate().find("com_offset_settle_s"), std::string::npos);
  p = {};
  p.com_offset.loaded_time_s = 0.0;
  EXPECT_NE(p.validate().find("com_offset_loaded_time_s"), std::string::npos);
}

TEST(PayloadPriorTest, HangsHalfItsHeightBelowTheFace) {
  const Result<PayloadPrior> p =
      payloadPrior(0.2, Eigen::Vector3d(0.1, 0.08, 0.2), ShapeClass::kBox, 0.012);
  ASSERT_TRUE(p.ok());
  EXPECT_DOUBLE_EQ(p->mass_kg, 0.2);
  EXPECT_DOUBLE_EQ(p->p_eo_m.z(), -(0.012 + 0.1));
  // A solid box: J_zz = m (l^2 + w^2) / 12.
  EXPECT_NEAR(p->inertia_kg_m2(2, 2), 0.2 * (0.01 + 0.0064) / 12.0, 1e-12);
  EXPECT_FALSE(payloadPrior(-1.0, Eigen::Vector3d(0.1, 0.1, 0.1), ShapeClass::kBox, 0.012).ok());
}

}  // namespace
}  // namespace flyaware
