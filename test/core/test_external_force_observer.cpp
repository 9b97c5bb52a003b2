#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <limits>

#include "flyaware/core/post_grasp.h"

namespace flyaware {
namespace {

constexpr double kG = 9.81, kMa = 1.379, kCt = 1.81712e-6;

// Rotor speeds that produce thrust T equally on all rotors.
std::array<double, 4> speedsFor(double T) {
  const double w = std::sqrt(T / (4.0 * kCt));
  return {w, w, w, w};
}

TEST(ExternalForceObserverTest, UnloadedHoverReadsNoForce) {
  ExternalForceObserver dob;
  ThrustSample s;
  s.specific_force_b = Eigen::Vector3d(0, 0, kG);
  s.rotor_speed_rad_s = speedsFor(kMa * kG);
  for (int k = 0; k < 10; ++k, s.time_s += 0.01)
    ASSERT_TRUE(dob.update(s));
  EXPECT_LT(dob.force().norm(), 1e-9);
}

TEST(ExternalForceObserverTest, HeldPayloadReadsItsWeightEvenWhenTiltedAndAccelerating) {
  ExternalForceObserver dob;
  const double m_o = 0.219;
  const Eigen::Vector3d a_w(0.5, -0.3, 0.8);  // accelerating
  // With no other force, (m_a + m_o)(a + g e3) = R T e3: the body z axis carries the thrust.
  const Eigen::Vector3d f_w = a_w + Eigen::Vector3d(0, 0, kG);
  ThrustSample s;
  s.R_wb = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), f_w.normalized())
               .toRotationMatrix();
  s.specific_force_b = s.R_wb.transpose() * f_w;
  s.rotor_speed_rad_s = speedsFor((kMa + m_o) * f_w.norm());
  for (int k = 0; k < 20; ++k, s.time_s += 0.01)
    dob.update(s);
  EXPECT_LT((dob.force() - m_o * -f_w).norm(), 1e-9);  // F_ext = -m_o (a + g e3)
}

TEST(ExternalForceObserverTest, LowPassSmoothsNoise) {
  ExternalForceObserver dob;
  ThrustSample s;
  s.rotor_speed_rad_s = speedsFor(kMa * kG);
  double peak = 0.0;
  for (int k = 0; k < 200; ++k, s.time_s += 0.01) {
    s.specific_force_b = Eigen::Vector3d(0, 0, kG + ((k % 2) ? 0.2 : -0.2));  // Nyquist-rate noise
    dob.update(s);
    if (k > 10)
      peak = std::max(peak, std::abs(dob.force().z()));
  }
  EXPECT_LT(peak, kMa * 0.2);  // attenuated below the raw +-0.28 N
}

TEST(ExternalForceObserverTest, BadSamplesAreRefusedAndTheEstimateHeld) {
  ExternalForceObserver dob;
  ThrustSample s;
  s.specific_force_b = Eigen::Vector3d(0, 0, kG);
  s.rotor_speed_rad_s = speedsFor(kMa * kG + 1.0);
  s.time_s = 1.0;
  ASSERT_TRUE(dob.update(s));
  const Eigen::Vector3d held = dob.force();
  ThrustSample bad = s;
  bad.time_s = 1.01;
  bad.rotor_speed_rad_s[2] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(dob.update(bad));
  EXPECT_EQ(dob.force(), held);
  EXPECT_FALSE(dob.update(s));  // a stale (repeated) time stamp
  EXPECT_TRUE(ExternalForceParams().validate().empty());
}

}  // namespace
}  // namespace flyaware
