#include "flyaware/core/robustness.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace flyaware {
namespace {

const Eigen::Matrix3d kJa = Eigen::Vector3d(0.0092, 0.0105, 0.0147).asDiagonal();

TEST(RobustnessTest, PureIntegratorLoopHasTheAnalyticMargins) {
  // L = P / (J s): crossover at P / J, phase margin 90 deg, no phase crossover.
  AxisLoop l;
  l.P_nm = 0.3;
  l.inertia_kg_m2 = 0.01;
  ActuatorModel ideal;
  ideal.tau_m_s = 0.0;
  ideal.delay_s = 0.0;
  const Margins m = margins(l, ideal);
  EXPECT_NEAR(m.crossover_rad_s, 30.0, 0.05);
  EXPECT_NEAR(m.phase_margin_deg, 90.0, 0.1);
  EXPECT_GT(m.gain_margin_db, 1e8);
  // A first-order lag: phase margin 180 - 90 - atan(w_c tau).
  ActuatorModel lag;
  lag.tau_m_s = 0.03;
  lag.delay_s = 0.0;
  const Margins ml = margins(l, lag);
  const double wc = ml.crossover_rad_s;
  EXPECT_NEAR(std::abs(openLoop(l, lag, wc)), 1.0, 1e-3);
  EXPECT_NEAR(ml.phase_margin_deg, 90.0 - std::atan(wc * 0.03) * 180.0 / M_PI, 0.1);
}

TEST(RobustnessTest, SchedulingTheGainWithTheInertiaLeavesTheLoopUnchanged) {
  const AxisLoop l = axisLoop(RateControlParams(), kJa, 0);
  const ActuatorModel a;
  for (double w : {1.0, 10.0, 50.0, 300.0}) {
    // K_k = J_t / J_a: ratio 1 whatever the load (Eq. 13b with Eq. 14).
    AxisLoop loaded = l;
    loaded.inertia_kg_m2 *= 3.0;
    EXPECT_LT(std::abs(openLoop(loaded, a, w, 3.0) - openLoop(l, a, w)), 1e-12);
  }
}

TEST(RobustnessTest, MuBelowOneOverTheBoundsForTheDefaultGains) {
  const Eigen::Vector3d bounds(3.52, 3.79, 1.61);
  for (int axis = 0; axis < 3; ++axis) {
    const MuResult r =
        muAnalysis(axisLoop(RateControlParams(), kJa, axis), ActuatorModel(), bounds[axis]);
    EXPECT_LT(r.mu_peak, 1.0) << "axis " << axis;
    EXPECT_GT(r.critical.phase_margin_deg, 30.0) << "axis " << axis;
  }
}

TEST(RobustnessTest, FrequencyResponseEstimateAndFitRecoverAFirstOrderSystem) {
  // y = K / (tau s + 1) u, discretized exactly, driven by a chirp with noise on y.
  const double dt = 0.002, K = 0.9, tau = 0.035;
  std::vector<double> u, y;
  double state = 0.0;
  std::mt19937 rng(3);
  std::normal_distribution<double> noise(0.0, 0.01);
  for (int k = 0; k < 20000; ++k) {
    const double t = k * dt;
    // A linear chirp from 0.5 to 40 Hz over 40 s.
    const double in = std::sin(2.0 * M_PI * (0.5 * t + 0.5 * (40.0 - 0.5) * t * t / 40.0));
    u.push_back(in);
    state += (1.0 - std::exp(-dt / tau)) * (K * in - state);
    y.push_back(state + noise(rng));
  }
  std::vector<double> freqs;
  for (double w = 5.0; w < 200.0; w *= 1.15)
    freqs.push_back(w);
  const auto G = estimateFrequencyResponse(u, y, dt, freqs, 2048);
  const ActuatorModel fit = fitFirstOrder(freqs, G);
  EXPECT_NEAR(fit.K_m, K, 0.05);
  EXPECT_NEAR(fit.tau_m_s, tau, 0.005);
}

}  // namespace
}  // namespace flyaware
