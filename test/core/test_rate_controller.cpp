#include "flyaware/core/rate_controller.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace flyaware {
namespace {

constexpr double kDt = 0.002;

// Closed loop on J w_dot = tau (one axis at a time): the roll rate after t seconds.
struct Loop {
  RateController ctl;
  Eigen::Vector3d w = Eigen::Vector3d::Zero();
  Eigen::Vector3d J;
  explicit Loop(const Eigen::Vector3d& inertia) : J(inertia) {}
  void run(const Eigen::Vector3d& sp, double seconds,
           const Eigen::Vector3d& kk = Eigen::Vector3d::Ones()) {
    for (int k = 0; k < static_cast<int>(seconds / kDt); ++k) {
      const Eigen::Vector3d tau = ctl.update(w, sp, kDt, false, kk);
      w += kDt * tau.cwiseQuotient(J);
    }
  }
};

const Eigen::Vector3d kJa(0.0092, 0.0105, 0.0147);

TEST(RateControllerTest, StepResponseSettlesWithoutSteadyError) {
  Loop loop(kJa);
  const Eigen::Vector3d sp(1.0, -0.5, 0.3);
  loop.run(sp, 0.15);
  EXPECT_LT(std::abs(loop.w.x() - 1.0), 0.1);  // roll/pitch reach 90 % within 150 ms
  double peak = 0.0;
  for (int k = 0; k < 1500; ++k) {
    loop.run(sp, kDt);
    peak = std::max(peak, loop.w.x());
  }
  EXPECT_LT(peak, 1.15);  // overshoot under 15 %
  EXPECT_LT((loop.w - sp).norm(), 0.01);
}

TEST(RateControllerTest, InertiaAwareScheduleRestoresTheUnloadedResponse) {
  // Eq. (11) with K_k = J_t / J_a: the loaded loop behaves like the unloaded one.
  const Eigen::Vector3d Jt = kJa.cwiseProduct(Eigen::Vector3d(3.0, 3.0, 1.5));
  Loop unloaded(kJa), px4(Jt), iags(Jt);
  const Eigen::Vector3d sp(1.0, 1.0, 1.0);
  unloaded.run(sp, 0.05);
  px4.run(sp, 0.05);
  iags.run(sp, 0.05, Jt.cwiseQuotient(kJa));
  EXPECT_LT((iags.w - unloaded.w).norm(), 1e-9);
  EXPECT_LT(px4.w.x(), 0.8 * unloaded.w.x());  // unscheduled: sluggish
}

TEST(RateControllerTest, IntegratorIsLimited) {
  RateController ctl;
  for (int k = 0; k < 10000; ++k)
    ctl.update(Eigen::Vector3d::Zero(), Eigen::Vector3d(1.0, 1.0, 1.0), kDt, false);
  EXPECT_NEAR(ctl.status().integral.x(), 0.3, 1e-12);
  EXPECT_NEAR(ctl.status().integral.z(), 0.3, 1e-12);
}

TEST(RateControllerTest, AntiWindupFreezesTheSaturatedDirection) {
  RateController ctl;
  ctl.setSaturation(Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(0, 1, 0));
  for (int k = 0; k < 100; ++k)
    ctl.update(Eigen::Vector3d::Zero(), Eigen::Vector3d(0.5, -0.5, 0.5), kDt, false);
  EXPECT_DOUBLE_EQ(ctl.status().integral.x(), 0.0);  // positive roll saturated: no further winding
  EXPECT_DOUBLE_EQ(ctl.status().integral.y(), 0.0);  // negative pitch saturated
  EXPECT_GT(ctl.status().integral.z(), 0.0);
  // Unwinding out of saturation is allowed.
  for (int k = 0; k < 10; ++k)
    ctl.update(Eigen::Vector3d::Zero(), Eigen::Vector3d(-0.5, 0.5, 0.0), kDt, false);
  EXPECT_LT(ctl.status().integral.x(), 0.0);
  EXPECT_GT(ctl.status().integral.y(), 0.0);
}

TEST(RateControllerTest, LargeErrorsDoNotIntegrate) {
  RateController ctl;
  const double big = 400.0 * M_PI / 180.0;  // the factor max(0, 1 - (e / 400 deg/s)^2) is 0
  ctl.update(Eigen::Vector3d::Zero(), Eigen::Vector3d(big, 0.5 * big, 0.0), kDt, false);
  EXPECT_DOUBLE_EQ(ctl.status().integral.x(), 0.0);
  EXPECT_NEAR(ctl.status().integral.y(), 0.75 * 0.2 * 0.5 * big * kDt, 1e-12);
}

TEST(RateControllerTest, LandedFreezesTheIntegrator) {
  RateController ctl;
  for (int k = 0; k < 100; ++k)
    ctl.update(Eigen::Vector3d::Zero(), Eigen::Vector3d::Ones(), kDt, true);
  EXPECT_EQ(ctl.status().integral, Eigen::Vector3d::Zero());
}

TEST(RateControllerTest, NonFiniteInputHoldsTheLastGoodOutput) {
  RateController ctl;
  const Eigen::Vector3d good =
      ctl.update(Eigen::Vector3d(0.1, 0, 0), Eigen::Vector3d(0.5, 0.2, 0), kDt, false);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const Eigen::Vector3d held =
      ctl.update(Eigen::Vector3d(nan, 0, 0), Eigen::Vector3d(0.5, 0.2, 0), kDt, false);
  EXPECT_EQ(held, good);
  EXPECT_TRUE(ctl.status().holding);
  EXPECT_EQ(ctl.status().invalid_inputs, 1u);
  EXPECT_EQ(ctl.update(Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), kDt, false,
                       Eigen::Vector3d(1, nan, 1)),
            good);
  EXPECT_TRUE(ctl.status().integral.allFinite());
  ctl.update(Eigen::Vector3d(0.1, 0, 0), Eigen::Vector3d(0.5, 0.2, 0), kDt, false);
  EXPECT_FALSE(ctl.status().holding);
}

TEST(RateControllerTest, DtGuardHoldsTheOutput) {
  RateController ctl;
  const Eigen::Vector3d good =
      ctl.update(Eigen::Vector3d::Zero(), Eigen::Vector3d(0.5, 0, 0), kDt, false);
  for (double dt : {0.0, -0.002, 1.0, std::numeric_limits<double>::infinity()}) {
    EXPECT_EQ(ctl.update(Eigen::Vector3d::Zero(), Eigen::Vector3d(2.0, 0, 0), dt, false), good)
        << dt;
    EXPECT_TRUE(ctl.status().holding);
  }
}

TEST(RateControllerTest, DerivativeActsOnTheMeasurementNotTheSetpoint) {
  RateControlParams p;
  p.P.setZero();
  p.I.setZero();
  RateController ctl(p);
  ctl.update(Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), kDt, false);
  // A setpoint step alone gives no derivative kick.
  EXPECT_EQ(ctl.update(Eigen::Vector3d::Zero(), Eigen::Vector3d(5.0, 0, 0), kDt, false),
            Eigen::Vector3d::Zero());
  // A measured acceleration is opposed.
  EXPECT_LT(ctl.update(Eigen::Vector3d(0.1, 0, 0), Eigen::Vector3d(5.0, 0, 0), kDt, false).x(),
            0.0);
}

TEST(RateControllerTest, ParamsValidateNamesTheField) {
  RateControlParams p;
  EXPECT_TRUE(p.validate().empty());
  p.P.x() = -1;
  EXPECT_NE(p.validate().find("rate.P"), std::string::npos);
  p = RateControlParams();
  p.max_dt_s = 0.0;
  EXPECT_NE(p.validate().find("max_dt_s"), std::string::npos);
}

}  // namespace
}  // namespace flyaware

namespace flyaware {
namespace {

// Rate loop on one axis with the motor lag of Eq. (12) (tau_m = 30 ms) and 500 Hz sampling:
// the plant's inertia and the scheduled gain each at 1 or at the bound, all four corners.
TEST(RateControllerRobustnessTest, WorstCaseInertiaAndGainCornersStayStableWithoutOscillation) {
  const Eigen::Vector3d bounds(3.52, 3.79, 1.61);
  for (int corner = 0; corner < 4; ++corner) {
    const Eigen::Vector3d inertia_scale = (corner & 1) ? bounds : Eigen::Vector3d::Ones();
    const Eigen::Vector3d kk = (corner & 2) ? bounds : Eigen::Vector3d::Ones();
    RateController ctl;
    const Eigen::Vector3d J = kJa.cwiseProduct(inertia_scale);
    Eigen::Vector3d w = Eigen::Vector3d::Zero(), tau = Eigen::Vector3d::Zero();
    const Eigen::Vector3d sp(0.5, 0.5, 0.5);
    double peak = 0.0, late_dev = 0.0;
    Eigen::Vector3i crossings = Eigen::Vector3i::Zero();
    Eigen::Vector3d last_err = sp;
    for (int k = 0; k < 2500; ++k) {  // 5 s
      const Eigen::Vector3d cmd = ctl.update(w, sp, kDt, false, kk);
      tau += (1.0 - std::exp(-kDt / 0.03)) * (cmd - tau);  // G_m, Eq. (12)
      w += kDt * tau.cwiseQuotient(J);
      peak = std::max(peak, w.cwiseAbs().maxCoeff());
      const Eigen::Vector3d err = sp - w;
      for (int i = 0; i < 3; ++i)
        crossings[i] += (err[i] * last_err[i] < 0.0 && std::abs(err[i]) > 1e-3);
      last_err = err;
      if (k > 2000)
        late_dev = std::max(late_dev, err.cwiseAbs().maxCoeff());
    }
    EXPECT_LT(peak, 0.5 * 1.6) << "corner " << corner;          // bounded overshoot
    EXPECT_LE(crossings.maxCoeff(), 3) << "corner " << corner;  // no sustained oscillation
    EXPECT_LT(late_dev, 0.03) << "corner " << corner;           // converging, not diverging
  }
}

}  // namespace
}  // namespace flyaware
