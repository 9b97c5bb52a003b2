// A rotor short of thrust, seen in the rotor torque's shift (thrust_loss.h).
#include "flyaware/core/thrust_loss.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include <Eigen/Geometry>

#include "flyaware/core/mixer.h"

namespace flyaware {
namespace {

constexpr double kG = 9.81, kDt = 0.01;

// A level hover of the 1.379 kg vehicle holding m_o: the rotor thrusts the rate loop settles
// on when rotor `weak` (1-4, 0: none) gives `share` of its modelled thrust and the object's CoM
// sits at r (body xy) [m], with the vehicle's own imbalance `bias` [N m]; the rotor torque the
// mixer computes from those speeds (what the estimator sees), with ripple.
struct Hover {
  Mixer mixer;
  MixerParams mp;
  std::mt19937 rng{3};
  std::normal_distribution<double> ripple{0.0, 0.004};
  Eigen::Vector2d bias{0.004, -0.003};

  // Returns the torque; `thrust` the modelled thrusts.
  Eigen::Vector3d sample(double m_o, int weak, double share, const Eigen::Vector2d& r,
                         std::array<double, 4>* thrust) {
    // What the rotors must really give: (m_a + m_o) g up, the object's torque -r x m_o g, the
    // bias.
    const double m = 1.379 + m_o;
    const Eigen::Vector3d need(bias.x() + r.y() * m_o * kG, bias.y() - r.x() * m_o * kG, 0.0);
    Eigen::Matrix4d A;
    const double a = mp.arm_xy_m, k = mp.torque_coefficient / mp.thrust_coefficient;
    A << 1, 1, 1, 1, -a, a, a, -a, -a, a, -a, a, -k, -k, k, k;
    Eigen::Vector4d real = A.inverse() * Eigen::Vector4d(m * kG, need.x(), need.y(), need.z());
    std::array<double, 4> w{};
    for (int i = 0; i < 4; ++i) {
      const double modelled = (weak == i + 1) ? real[i] / share : real[i];  // turned faster
      (*thrust)[i] = modelled;
      w[i] = std::sqrt(modelled / mp.thrust_coefficient);
    }
    Eigen::Vector3d tau = mixer.wrench(w).tail<3>();
    tau.x() += ripple(rng);
    tau.y() += ripple(rng);
    return tau;
  }
};

const Eigen::Matrix3d kLevel = Eigen::Matrix3d::Identity();
const Eigen::Vector3d kStill = Eigen::Vector3d::Zero();

// 3 s of the unloaded hover: the monitor's baseline (nothing detected meanwhile).
void learnBaseline(Hover* h, ThrustLossMonitor* mon, std::array<double, 4>* T) {
  for (double t = 0.0; t < 3.0; t += kDt)
    EXPECT_FALSE(
        mon->update(h->sample(0.0, 0, 1.0, {0, 0}, T), *T, kLevel, kStill, kStill, 0.0, true, kDt)
            .detected);
}

TEST(ThrustLossTest, AWeakRotorIsNamedWithItsShare) {
  for (int weak = 1; weak <= 4; ++weak) {
    Hover h;
    ThrustLossMonitor mon;
    std::array<double, 4> T{};
    learnBaseline(&h, &mon, &T);
    ThrustLoss out;
    double detected_after = -1.0;
    for (double t = 0.0; t < 1.0; t += kDt) {
      out = mon.update(h.sample(0.0, weak, 0.7, {0, 0}, &T), T, kLevel, kStill, kStill, 0.0, true,
                       kDt);
      if (out.detected && detected_after < 0.0)
        detected_after = t;
    }
    ASSERT_TRUE(out.detected) << weak;
    EXPECT_EQ(out.rotor, weak);
    EXPECT_NEAR(out.thrust_share, 0.7, 0.03) << weak;
    EXPECT_LT(detected_after, 0.7) << weak;  // the average's rise and hold_s
    EXPECT_NE(out.describe().find("rotor " + std::to_string(weak) + " short of thrust"),
              std::string::npos)
        << out.describe();
  }
}

TEST(ThrustLossTest, AHeldObjectOffTheCentreIsNoFault) {
  Hover h;
  ThrustLossMonitor mon;
  std::array<double, 4> T{};
  learnBaseline(&h, &mon, &T);
  // A 0.5 kg object 4 cm off the centre line: 0.2 N m of shift, within its weight x 5 cm.
  for (double t = 0.0; t < 3.0; t += kDt)
    EXPECT_FALSE(mon.update(h.sample(0.5, 0, 1.0, {0.03, -0.025}, &T), T, kLevel, kStill, kStill,
                            0.5, false, kDt)
                     .detected);
  // The same rotor loss while holding a light object: still found.
  ThrustLoss out;
  for (double t = 0.0; t < 1.0; t += kDt)
    out = mon.update(h.sample(0.22, 3, 0.6, {0.01, 0.0}, &T), T, kLevel, kStill, kStill, 0.22,
                     false, kDt);
  EXPECT_TRUE(out.detected);
  EXPECT_EQ(out.rotor, 3);
  // The rotor back to its thrust: cleared.
  for (double t = 0.0; t < 2.0; t += kDt)
    out = mon.update(h.sample(0.22, 0, 1.0, {0.01, 0.0}, &T), T, kLevel, kStill, kStill, 0.22,
                     false, kDt);
  EXPECT_FALSE(out.detected);
  EXPECT_EQ(out.describe(), "");
}

// A 0.35 kg object held 5 cm off the centre line (0.17 N m, within its bound) and let go; after
// the release the vehicle trims 0.04 N m off its baseline (under the unloaded bound of 0.06 N m).
// The average restarts at the release, so the held torque does not pass for a shift after it.
TEST(ThrustLossTest, TheTorqueHeldBeforeAReleaseIsNoShiftAfterIt) {
  Hover h;
  ThrustLossMonitor mon;
  std::array<double, 4> T{};
  learnBaseline(&h, &mon, &T);
  for (double t = 0.0; t < 2.0; t += kDt)
    EXPECT_FALSE(mon.update(h.sample(0.35, 0, 1.0, {0.05, 0.0}, &T), T, kLevel, kStill, kStill,
                            0.35, false, kDt)
                     .detected);
  EXPECT_GT(mon.state().shift_nm.norm(), 0.15);
  h.bias.y() -= 0.04;  // (the same way as the held torque)
  const Eigen::Vector3d turning(0.0, 0.5, 0.0);
  for (int i = 0; i < 400; ++i) {  // released, one sample in five quiet (the vehicle climbs away)
    const bool quiet = i % 5 == 0;
    EXPECT_FALSE(mon.update(h.sample(0.0, 0, 1.0, {0, 0}, &T), T, kLevel, quiet ? kStill : turning,
                            kStill, 0.0, true, kDt)
                     .detected)
        << i;
  }
  EXPECT_NEAR(mon.state().shift_nm.norm(), 0.04, 0.01);
}

TEST(ThrustLossTest, ManoeuvresAndBadSamplesAreLeftOut) {
  Hover h;
  ThrustLossMonitor mon;
  std::array<double, 4> T{};
  learnBaseline(&h, &mon, &T);
  const Eigen::Vector3d big(0.4, -0.3, 0.0);  // inertial torque of a manoeuvre
  const Eigen::Matrix3d tilted = Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitX()).matrix();
  for (double t = 0.0; t < 2.0; t += kDt) {
    EXPECT_FALSE(
        mon.update(big, T, kLevel, Eigen::Vector3d(0, 1.0, 0), kStill, 0.0, true, kDt).detected);
    EXPECT_FALSE(mon.update(big, T, tilted, kStill, kStill, 0.0, true, kDt).detected);
    EXPECT_FALSE(
        mon.update(big, T, kLevel, kStill, Eigen::Vector3d(2.0, 0, 0), 0.0, true, kDt).detected);
    EXPECT_FALSE(mon.update(Eigen::Vector3d::Constant(std::nan("")), T, kLevel, kStill, kStill, 0.0,
                            true, kDt)
                     .detected);
  }
  // Without a baseline yet nothing is judged.
  ThrustLossMonitor fresh;
  for (double t = 0.0; t < 1.0; t += kDt)
    EXPECT_FALSE(fresh.update(big, T, kLevel, kStill, kStill, 0.0, false, kDt).detected);
  ThrustLossParams bad;
  bad.hold_s = 0.0;
  EXPECT_NE(bad.validate().find("thrust_loss_hold_s"), std::string::npos);
  EXPECT_EQ(ThrustLossParams().validate(), "");
}

}  // namespace
}  // namespace flyaware
