#include "flyaware/core/rate_controller.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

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

// PX4 v1.14's rate loop, computed in float32 from its published algorithm by
// test/data/px4_rate_reference.py (its docstring gives each step): 2000 samples at 1 kHz with
// dt jitter, two late and two early samples, NaN gyro samples on pitch, a NaN roll setpoint, a
// landed start, an integral driven into its limit and two steps of K (MC_*RATE_K).
TEST(RateControllerTest, Px4SemanticsMatchThePx4Reference) {
  std::ifstream in(std::string(FLYAWARE_SOURCE_DIR) + "/test/data/px4_rate_reference.csv");
  ASSERT_TRUE(in.good());
  RateControlParams p;
  p.torque_scale_nm = Eigen::Vector3d::Ones();  // compare normalized torque
  p.iags_form = IagsForm::kPx4Param;
  p.usePx4Semantics();
  p.gyro_rate_hz = 1000.0;
  RateController ctl(p);
  std::string line;
  std::getline(in, line);  // the comment
  std::getline(in, line);  // the header
  int rows = 0, zeroed = 0;
  double worst = 0.0;
  while (std::getline(in, line)) {
    std::vector<double> v;
    std::stringstream cells(line);
    for (std::string cell; std::getline(cells, cell, ',');)
      v.push_back(std::stod(cell));
    ASSERT_EQ(v.size(), 15u) << line;
    const Eigen::Vector3d u =
        ctl.update(Eigen::Vector3d(v[3], v[4], v[5]), Eigen::Vector3d(v[6], v[7], v[8]), v[1],
                   v[2] != 0.0, Eigen::Vector3d(v[9], v[10], v[11]));
    EXPECT_FALSE(ctl.status().holding) << "row " << rows;
    zeroed += ctl.status().zeroed_axes != 0;
    for (int i = 0; i < 3; ++i) {
      EXPECT_NEAR(u[i], v[12 + i], 1e-5) << "row " << rows << " axis " << i;
      worst = std::max(worst, std::abs(u[i] - v[12 + i]));
    }
    ++rows;
  }
  EXPECT_EQ(rows, 2000);
  EXPECT_EQ(zeroed, 6);  // five NaN pitch samples and one NaN roll setpoint
  std::ostringstream worst_text;
  worst_text << worst;
  RecordProperty("max_abs_error", worst_text.str());
}

// The two IAGS forms agree with K_k = 1 and differ where the issue says: the paper's form scales
// the stored integral at a K_k step, PX4's only the increments after it, and its limit holds on
// the scaled integral.
TEST(RateControllerTest, PaperAndPx4ParamFormsDifferOnlyInTheIntegral) {
  RateControlParams paper_p, px4_p;
  px4_p.iags_form = IagsForm::kPx4Param;
  RateController paper(paper_p), px4(px4_p);
  const Eigen::Vector3d w = Eigen::Vector3d::Zero(), sp(0.5, 0.5, 0.5);
  for (int k = 0; k < 400; ++k)  // K_k = 1: the same output to the last bit
    ASSERT_EQ(paper.update(w, sp, kDt, false), px4.update(w, sp, kDt, false));
  const Eigen::Vector3d integral = paper.status().integral;
  ASSERT_GT(integral.x(), 0.05);
  const Eigen::Vector3d kk(2.0, 2.0, 2.0);
  const Eigen::Vector3d a = paper.update(w, sp, kDt, false, kk);
  const Eigen::Vector3d b = px4.update(w, sp, kDt, false, kk);
  // The step: paper's output holds 2 * integral, PX4's 1 * integral (torque scale applied).
  EXPECT_NEAR(a.x() - b.x(), integral.x() * paper_p.torque_scale_nm.x(), 1e-12);
  for (int k = 0; k < 2000; ++k) {
    paper.update(w, sp, kDt, false, kk);
    px4.update(w, sp, kDt, false, kk);
  }
  // Both integrals stop at the limit; only the paper's is multiplied by K_k after it.
  EXPECT_DOUBLE_EQ(paper.status().integral.x(), paper_p.integrator_limit.x());
  EXPECT_DOUBLE_EQ(px4.status().integral.x(), px4_p.integrator_limit.x());
  const Eigen::Vector3d a2 = paper.update(w, sp, kDt, false, kk);
  const Eigen::Vector3d b2 = px4.update(w, sp, kDt, false, kk);
  EXPECT_NEAR((a2.x() - b2.x()) / paper_p.torque_scale_nm.x(), paper_p.integrator_limit.x(), 1e-9);
}

TEST(RateControllerTest, Px4PerAxisNanZeroesTheAxisAndRunsTheOthers) {
  RateControlParams p;
  p.nan_handling = NanHandling::kPx4PerAxis;
  RateController ctl(p);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  ctl.update(Eigen::Vector3d::Zero(), Eigen::Vector3d(0.5, 0.5, 0.5), kDt, false);
  const Eigen::Vector3d before = ctl.status().integral;
  const Eigen::Vector3d u =
      ctl.update(Eigen::Vector3d(0, nan, 0), Eigen::Vector3d(0.5, 0.5, 0.5), kDt, false);
  EXPECT_FALSE(ctl.status().holding);
  EXPECT_EQ(ctl.status().zeroed_axes, 2u);
  EXPECT_EQ(u.y(), 0.0);
  EXPECT_GT(u.x(), 0.0);
  EXPECT_EQ(ctl.status().integral.y(), before.y());  // the NaN axis does not integrate
  EXPECT_GT(ctl.status().integral.x(), before.x());  // the others do
  // The next good sample runs the axis again, from the filter state before the NaN.
  EXPECT_GT(ctl.update(Eigen::Vector3d::Zero(), Eigen::Vector3d(0.5, 0.5, 0.5), kDt, false).y(),
            0.0);
}

TEST(RateControllerTest, Px4DtClampUsesTheClampedDtInsteadOfHolding) {
  RateControlParams p;
  p.dt_handling = DtHandling::kPx4Clamp;
  RateController clamped(p), reference(p);
  const Eigen::Vector3d w = Eigen::Vector3d::Zero(), sp(0.5, 0, 0);
  clamped.update(w, sp, 0.5, false);  // a late sample: 20 ms
  reference.update(w, sp, 0.02, false);
  EXPECT_FALSE(clamped.status().holding);
  EXPECT_EQ(clamped.status().integral, reference.status().integral);
  clamped.update(w, sp, 1e-6, false);  // an early one: 0.125 ms
  reference.update(w, sp, 0.000125, false);
  EXPECT_EQ(clamped.status().integral, reference.status().integral);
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
