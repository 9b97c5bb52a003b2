// Micro-benchmarks of the core (make bench): FK, IK, Jacobian and the full inertia + K_k update.
// The baseline, measured in the same run, is FK by Newton iteration on the loop-closure
// constraints (what a solver without Codourey's closed form would do).
#include <benchmark/benchmark.h>

#include <Eigen/Dense>

#include "flyaware/core/delta_kinematics.h"
#include "flyaware/core/inertia_model.h"
#include "flyaware/core/latency_estimator.h"
#include "flyaware/core/rate_controller.h"

namespace {

using flyaware::DeltaGeometry;
using flyaware::DeltaKinematics;

const DeltaKinematics& kinematics() {
  static const DeltaKinematics kin{DeltaGeometry{}};
  return kin;
}

// Varying inputs so the compiler cannot hoist the computation.
Eigen::Vector3d thetaAt(std::int64_t i) {
  const double s = 0.01 * static_cast<double>(i % 64);
  return Eigen::Vector3d(0.3 + s, 0.6 - 0.5 * s, 0.5 + 0.3 * s);
}

void BM_DeltaForward(benchmark::State& state) {
  std::int64_t i = 0;
  for (auto _ : state)
    benchmark::DoNotOptimize(kinematics().forward(thetaAt(i++)));
}
BENCHMARK(BM_DeltaForward);

void BM_DeltaInverse(benchmark::State& state) {
  std::vector<Eigen::Vector3d> targets;
  for (int k = 0; k < 64; ++k)
    targets.push_back(*kinematics().forward(thetaAt(k)));
  std::size_t i = 0;
  for (auto _ : state)
    benchmark::DoNotOptimize(kinematics().inverse(targets[i++ % 64]));
}
BENCHMARK(BM_DeltaInverse);

void BM_DeltaJacobian(benchmark::State& state) {
  std::int64_t i = 0;
  for (auto _ : state)
    benchmark::DoNotOptimize(kinematics().jacobian(thetaAt(i++)));
}
BENCHMARK(BM_DeltaJacobian);

void BM_InertiaAndGainUpdate(benchmark::State& state) {
  const flyaware::InertiaModel model{flyaware::PlatformParams{}};
  flyaware::Payload can;
  can.mass_kg = 0.219;
  can.inertia_kg_m2 = Eigen::Vector3d(2.4e-4, 2.4e-4, 2.0e-4).asDiagonal();
  can.p_eo_m = Eigen::Vector3d(0.0, 0.0, -0.07);
  const std::optional<flyaware::Payload> payload = can;
  std::int64_t i = 0;
  for (auto _ : state)
    benchmark::DoNotOptimize(model.update(thetaAt(i++), payload));
}
BENCHMARK(BM_InertiaAndGainUpdate);

void BM_RateControllerUpdate(benchmark::State& state) {
  flyaware::RateController ctl;
  const Eigen::Vector3d kk(2.4, 2.2, 1.0);
  std::int64_t i = 0;
  for (auto _ : state) {
    const double s = 0.001 * static_cast<double>(i++ % 100);
    benchmark::DoNotOptimize(ctl.update(Eigen::Vector3d(s, -s, 0.5 * s),
                                        Eigen::Vector3d(0.2, 0.1, -0.1), 0.002, false, kk));
  }
}
BENCHMARK(BM_RateControllerUpdate);

// One odometry sample into the latency estimator (21 candidate lags), with the five gyro samples
// of its period: the estimator's share of the rate loop's work per odometry sample.
void BM_LatencyEstimatorOdometrySample(benchmark::State& state) {
  flyaware::LatencyEstimator est;
  std::int64_t k = 0;
  const auto w = [](double t) {
    return Eigen::Vector3d(std::sin(8.0 * t), std::cos(4.0 * t), 0.1);
  };
  for (; k < 500; ++k)  // the history the windows need
    est.gyro(0.002 * k, w(0.002 * k));
  for (auto _ : state) {
    for (int j = 0; j < 5; ++j, ++k)
      est.gyro(0.002 * k, w(0.002 * k));
    est.reference(0.002 * (k - 1), w(0.002 * (k - 1) - 0.02));
    benchmark::DoNotOptimize(est.estimate());
  }
}
BENCHMARK(BM_LatencyEstimatorOdometrySample);

// Baseline: Newton's method on |p + r u_i - elbow_i|^2 = l^2 from the workspace centre.
void BM_BaselineNewtonForward(benchmark::State& state) {
  const DeltaKinematics& kin = kinematics();
  const DeltaGeometry& g = kin.geometry();
  std::int64_t i = 0;
  for (auto _ : state) {
    const Eigen::Vector3d th = thetaAt(i++);
    Eigen::Vector3d p(0.0, 0.0, -0.17);
    for (int it = 0; it < 20; ++it) {
      Eigen::Vector3d f;
      Eigen::Matrix3d Jf;
      for (int k = 0; k < 3; ++k) {
        const Eigen::Vector3d d =
            p + g.platform_radius_m * kin.armDirection(k) - kin.elbow(k, th[k]);
        f[k] = d.squaredNorm() - g.forearm_m * g.forearm_m;
        Jf.row(k) = 2.0 * d.transpose();
      }
      const Eigen::Vector3d step = Jf.partialPivLu().solve(f);
      p -= step;
      if (step.norm() < 1e-13)
        break;
    }
    benchmark::DoNotOptimize(p);
  }
}
BENCHMARK(BM_BaselineNewtonForward);

}  // namespace

BENCHMARK_MAIN();
