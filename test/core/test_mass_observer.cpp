#include <gtest/gtest.h>

#include <cmath>
#include <limits>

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

}  // namespace
}  // namespace flyaware
