#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "flyaware/core/post_grasp.h"

namespace flyaware {
namespace {

constexpr double kG = 9.81, kMa = 1.379, kCt = 1.81712e-6;

// A vertical flight with the payload m_o held: thrust (m_a + m_o)(g + a_z).
ThrustSample sample(double t, double m_o, double a_z) {
  ThrustSample s;
  s.time_s = t;
  s.specific_force_b = Eigen::Vector3d(0, 0, kG + a_z);
  const double w = std::sqrt((kMa + m_o) * (kG + a_z) / (4.0 * kCt));
  s.rotor_speed_rad_s = {w, w, w, w};
  return s;
}

TEST(MassObserverTest, ConvergesInHoverWithTimeConstantMaOverC) {
  MassObserver obs;
  const double m_true = 0.219, prior = 0.160;
  obs.reset(prior);
  const double dt = 0.01, tau = kMa / 10.0;
  double t = 0.0;
  for (; t < tau - 1e-9; t += dt)
    obs.update(sample(t, m_true, 0.0), kCt, dt);
  // After one time constant about e^-1 of the initial error is left (discretization: 1 %).
  EXPECT_NEAR((obs.mass() - m_true) / (prior - m_true), std::exp(-1.0), 0.02);
  for (; t < 1.0; t += dt)
    obs.update(sample(t, m_true, 0.0), kCt, dt);
  EXPECT_LT(std::abs(obs.mass() - m_true) / m_true, 0.002);
}

TEST(MassObserverTest, ConvergesInAcceleratedFlight) {
  MassObserver obs;
  const double m_true = 0.355;
  obs.reset(0.25);
  const double dt = 0.01;
  for (double t = 0.0; t < 2.0; t += dt)
    obs.update(sample(t, m_true, 3.0 * std::sin(4.0 * t)), kCt, dt);
  EXPECT_LT(std::abs(obs.mass() - m_true) / m_true, 0.005);
  // Eq. (4) as printed, m_a a - m_a g e3 + R T - m^ g e3 (vertical), would settle elsewhere:
  // its residual at the true mass is not zero when accelerating.
  const double a = 3.0;
  const double printed = kMa * a - kMa * kG + (kMa + m_true) * (kG + a) - m_true * kG;
  EXPECT_GT(std::abs(printed - 0.0), 1.0);
}

TEST(MassObserverTest, NonFiniteOrStaleInputHoldsTheEstimate) {
  MassObserver obs;
  obs.reset(0.2);
  ThrustSample bad = sample(0.0, 0.3, 0.0);
  bad.specific_force_b.z() = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(obs.update(bad, kCt, 0.01));
  EXPECT_FALSE(obs.update(sample(0.0, 0.3, 0.0), kCt, 0.0));
  EXPECT_DOUBLE_EQ(obs.mass(), 0.2);
}

TEST(MassObserverTest, EstimateStaysPhysical) {
  MassObserver obs;
  obs.reset(0.0);
  // A hard upward push (thrust below weight): the estimate does not go negative.
  for (double t = 0.0; t < 1.0; t += 0.01)
    obs.update(sample(t, -0.5, 0.0), kCt, 0.01);
  EXPECT_GE(obs.mass(), 0.0);
  EXPECT_TRUE(MassObserverParams().validate().empty());
}

// The same flight with accelerometer noise (sigma 0.05 m/s^2, a MEMS IMU at 100 Hz).
ThrustSample noisy(double t, double m_o, double a_z, std::mt19937* rng) {
  std::normal_distribution<double> n(0.0, 0.05);
  ThrustSample s = sample(t, m_o, a_z);
  s.specific_force_b.z() += n(*rng);
  return s;
}

TEST(MassFusionTest, AnUncertainPriorGivesWayToTheMeasurementAtOnce) {
  std::mt19937 rng(3);
  MassFusion fus;
  MassObserver dobm;
  const double m_true = 0.219, prior = 0.197;  // 10 % light, sigma 25 %
  fus.reset(prior, 0.25 * prior);
  dobm.reset(prior);
  const double dt = 0.01;
  double t = 0.0;
  for (; t < 0.1; t += dt) {
    const ThrustSample s = noisy(t, m_true, 0.0, &rng);
    fus.update(s, kCt, dt);
    dobm.update(s, kCt, dt);
  }
  // After 0.1 s (less than tau = 0.138 s) the fused estimate is within 2 %, the DOBm is not.
  EXPECT_LT(std::abs(fus.mass() - m_true) / m_true, 0.02);
  EXPECT_GT(std::abs(dobm.mass() - m_true) / m_true, 0.03);
  std::vector<double> fe, de;
  for (; t < 5.0; t += dt) {
    const ThrustSample s = noisy(t, m_true, 2.0 * std::sin(3.0 * t), &rng);
    fus.update(s, kCt, dt);
    dobm.update(s, kCt, dt);
    if (t > 2.0) {
      fe.push_back(std::abs(fus.mass() - m_true));
      de.push_back(std::abs(dobm.mass() - m_true));
    }
  }
  // Steady state: the filter averages the noise at least as well as the fixed-gain observer.
  std::sort(fe.begin(), fe.end());
  std::sort(de.begin(), de.end());
  EXPECT_LT(fe[fe.size() / 2], 0.004 * m_true);
  EXPECT_LE(fe[fe.size() / 2], de[de.size() / 2]);
  EXPECT_GT(fus.measurementVariance(), 0.0);
}

TEST(MassFusionTest, AConfidentPriorHoldsAgainstNoise) {
  std::mt19937 rng(4);
  MassFusion fus;
  fus.reset(0.219, 0.0005);  // known to half a gram
  for (double t = 0.0; t < 0.3; t += 0.01)
    fus.update(noisy(t, 0.219, 0.0, &rng), kCt, 0.01);
  EXPECT_NEAR(fus.mass(), 0.219, 0.001);
  EXPECT_LT(fus.variance(), 4.0 * 0.0005 * 0.0005);
}

// The ramp counts from the load's first showing. Confirmed after the detector's 0.5 s
// persistence, the object is off the table: the filter averages from the first sample instead
// of following each noisy one for another 0.5 s (the fire extinguisher's 1.08 s in Table III).
TEST(MassFusionTest, TheLoadRampCountsFromTheLoadsFirstShowing) {
  const double m_true = 0.35, prior = 0.347, sd = 0.05;
  const auto spread = [&](double load_on_for_s) {
    std::mt19937 rng(7);
    MassFusion fus;
    fus.reset(prior, sd, load_on_for_s);
    double worst = 0.0;
    for (double t = 0.0; t < 0.5; t += 0.01) {
      fus.update(noisy(t, m_true, 0.0, &rng), kCt, 0.01);
      if (t > 0.1)
        worst = std::max(worst, std::abs(fus.mass() - m_true));
    }
    return worst;
  };
  const double from_confirmation = spread(0.0), from_first_showing = spread(0.5);
  EXPECT_LT(from_first_showing, 0.5 * from_confirmation);
  EXPECT_LT(from_first_showing, 0.004);  // 4 g: 0.2 % of the loaded vehicle
}

TEST(MassFusionTest, AConfirmationInsideTheRampStillFollowsTheLoadComingOn) {
  MassFusion fus;
  fus.reset(0.15, 0.1, 0.2);  // confirmed 0.2 s after the load showed, half of it on so far
  double t = 0.0;
  for (; t < 0.2; t += 0.01)  // the rest comes on over 0.2 s
    fus.update(sample(t, 0.15 + 0.15 * t / 0.2, 0.0), kCt, 0.01);
  for (; t < 0.4; t += 0.01)
    fus.update(sample(t, 0.3, 0.0), kCt, 0.01);
  EXPECT_NEAR(fus.mass(), 0.3, 0.006);
}

// A fast arm motion (Task 2's retraction) accelerates the payload against the body: the
// measurement swings by half the load and back. The state holds through it and a settle time,
// and takes back the first sample of it, which came before the joint state that shows it.
TEST(MassFusionTest, HoldsWhileTheArmMovesFast) {
  const auto run = [](bool tell_arm_speed) {
    MassFusion fus;
    fus.reset(0.219, 0.05, 0.5);
    double t = 0.0, worst = 0.0;
    for (; t < 1.0; t += 0.01)
      fus.update(sample(t, 0.219, 0.0), kCt, 0.01);
    bool first = true;
    for (; t < 1.15; t += 0.01) {  // 0.15 s of retraction, then 0.05 s of the arm settling
      ThrustSample s = sample(t, 0.219 + 0.5 * std::cos(40.0 * (t - 1.0)), 0.0);
      s.arm_speed_rad_s = tell_arm_speed && !first ? 6.0 : 0.0;  // the joint state a sample late
      fus.update(s, kCt, 0.01);
      if (!first)
        worst = std::max(worst, std::abs(fus.mass() - 0.219));
      first = false;
    }
    for (; t < 1.2; t += 0.01) {
      fus.update(sample(t, 0.219 + 0.05 * std::sin(40.0 * (t - 1.0)), 0.0), kCt, 0.01);
      worst = std::max(worst, std::abs(fus.mass() - 0.219));
    }
    for (; t < 1.5; t += 0.01)
      fus.update(sample(t, 0.219, 0.0), kCt, 0.01);
    return std::pair{worst, fus.mass()};
  };
  const auto [held_worst, held_end] = run(true);
  const auto [blind_worst, blind_end] = run(false);
  EXPECT_LT(held_worst, 0.001);
  EXPECT_NEAR(held_end, 0.219, 0.001);
  EXPECT_GT(blind_worst, 0.02);  // without the joint speeds it takes the swing for a load change
  ThrustSample unknown = sample(2.0, 0.1, 0.0);
  unknown.arm_speed_rad_s = std::numeric_limits<double>::quiet_NaN();
  MassFusion fus;
  fus.reset(0.219, 0.05, 0.5);
  EXPECT_FALSE(fus.update(unknown, kCt, 0.01));  // an unknown arm speed is taken as moving
  EXPECT_DOUBLE_EQ(fus.mass(), 0.219);
}

TEST(MassFusionTest, FollowsAChangeAndHoldsOnBadInput) {
  MassFusion fus;
  fus.reset(0.3, 0.05);
  for (double t = 0.0; t < 1.0; t += 0.01)
    fus.update(sample(t, 0.3, 0.0), kCt, 0.01);
  for (double t = 1.0; t < 6.0; t += 0.01)  // half the load spilled
    fus.update(sample(t, 0.15, 0.0), kCt, 0.01);
  EXPECT_NEAR(fus.mass(), 0.15, 0.01);
  const double held = fus.mass();
  ThrustSample bad = sample(0.0, 0.3, 0.0);
  bad.rotor_speed_rad_s[2] = std::numeric_limits<double>::infinity();
  EXPECT_FALSE(fus.update(bad, kCt, 0.01));
  EXPECT_FALSE(fus.update(sample(0.0, 0.3, -9.0), kCt, 0.01));  // near free fall
  EXPECT_DOUBLE_EQ(fus.mass(), held);
  MassFusionParams bad_params;
  bad_params.process_noise_kg2_s = -1.0;
  EXPECT_FALSE(bad_params.validate().empty());
  MassFusionParams bad_hold;
  bad_hold.hold_arm_speed_rad_s = 0.0;
  EXPECT_FALSE(bad_hold.validate().empty());
  bad_hold.hold_arm_speed_rad_s = 1.0;
  bad_hold.hold_settle_s = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(bad_hold.validate().empty());
}

TEST(ComOffsetTest, LateralOffsetFromTheResidualTorque) {
  std::mt19937 rng(5);
  std::normal_distribution<double> n(0.0, 0.004);  // rate-loop torque ripple [N m]
  ComOffsetParams windows;  // a 0.3 s lift transient left out, 0.5 s of hover averaged
  windows.settle_s = 0.3;
  windows.loaded_time_s = 0.5;
  ComOffsetEstimator est(windows);
  const Eigen::Matrix3d level = Eigen::Matrix3d::Identity();
  const Eigen::Vector3d still = Eigen::Vector3d::Zero();  // no rotation, no acceleration
  const Eigen::Vector3d bias(0.003, -0.002, 0.0);         // the unloaded vehicle's own imbalance
  const double dt = 0.01, m = 0.3;
  for (double t = 0.0; t < 2.0; t += dt)
    est.updateUnloaded(bias + Eigen::Vector3d(n(rng), n(rng), 0.0), level, still, still, dt);
  est.startLoaded();
  const Eigen::Vector2d r(0.02, -0.01);  // ^B r_xy of the object's CoM
  const Eigen::Vector3d load(r.y() * m * 9.81, -r.x() * m * 9.81, 0.0);  // -r x m g
  double t = 0.0;
  for (; t < 0.3; t += dt) {
    est.updateLoaded(bias + load + Eigen::Vector3d(0.05, -0.05, 0.0), level, still, still, m,
                     dt);  // lift
    EXPECT_FALSE(est.ready());
  }
  for (; t < 1.5; t += dt) {
    est.updateLoaded(bias + load + Eigen::Vector3d(n(rng), n(rng), 0.0), level, still, still, m,
                     dt);
    // Manoeuvres in between (inertial torques) are left out.
    est.updateLoaded(Eigen::Vector3d(0.3, -0.2, 0.0), level, Eigen::Vector3d(0.0, 1.0, 0.0), still,
                     m, dt);
    est.updateLoaded(Eigen::Vector3d(0.3, -0.2, 0.0), level, still, Eigen::Vector3d(2.0, 0.0, 0.0),
                     m, dt);
  }
  ASSERT_TRUE(est.ready());
  EXPECT_TRUE(est.significant());  // 22 mm off the centre line
  EXPECT_NEAR(est.offset().x(), r.x(), 0.001);
  EXPECT_NEAR(est.offset().y(), r.y(), 0.001);
  // Frozen once it has seen enough quiet hover: later samples do not move it.
  for (; t < 4.0; t += dt)
    est.updateLoaded(bias + load, level, still, still, m, dt);
  const Eigen::Vector2d frozen = est.offset();
  EXPECT_FALSE(est.updateLoaded(bias, level, still, still, m, dt));
  EXPECT_EQ(est.offset(), frozen);
  // Tilted or non-finite samples are refused; a light load gives no estimate.
  const Eigen::Matrix3d tilted = Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitX()).matrix();
  EXPECT_FALSE(est.updateLoaded(bias + load, tilted, still, still, m, dt));
  EXPECT_FALSE(
      est.updateLoaded(Eigen::Vector3d::Constant(std::nan("")), level, still, still, m, dt));
  // A centred grasp: ready, but within the noise, so the box geometry stays.
  ComOffsetEstimator centred;
  centred.updateUnloaded(bias, level, still, still, dt);
  centred.startLoaded();
  for (double u = 0.0; u < 1.5; u += dt)
    centred.updateLoaded(bias + Eigen::Vector3d(0.0005 * m * 9.81, 0.0, 0.0), level, still, still,
                         m, dt);
  EXPECT_TRUE(centred.ready());
  EXPECT_FALSE(centred.significant());
  ComOffsetEstimator light;
  light.updateUnloaded(bias, level, still, still, dt);
  light.startLoaded();
  for (double u = 0.0; u < 2.0; u += dt)
    light.updateLoaded(bias, level, still, still, 0.01, dt);
  EXPECT_FALSE(light.ready());
}

// A bad window or bound is refused with its key named (onboard.yaml's name where it sets it).
TEST(ComOffsetTest, ValidateNamesTheKey) {
  EXPECT_EQ(ComOffsetParams().validate(), "");
  ComOffsetParams p;
  p.settle_s = -0.1;
  EXPECT_NE(p.validate().find("com_offset_settle_s"), std::string::npos) << p.validate();
  p = ComOffsetParams();
  p.loaded_time_s = 0.0;
  EXPECT_NE(p.validate().find("com_offset_loaded_time_s"), std::string::npos) << p.validate();
  p = ComOffsetParams();
  p.max_offset_m = std::nan("");
  EXPECT_NE(p.validate().find("com_offset.max_offset_m"), std::string::npos) << p.validate();
}

}  // namespace
}  // namespace flyaware
