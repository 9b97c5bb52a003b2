// Frequency-domain analysis of the angular-rate loop (Eq. 12, 13, 13b): the open-loop
// response, gain and phase margins, and a mu analysis with the inertia and the scheduled gain
// co-varying per axis in [1, bound].
#pragma once

#include <Eigen/Core>
#include <complex>
#include <string>
#include <vector>

#include "flyaware/core/rate_controller.h"

namespace flyaware {

/// The actuator model G_m(s) = K_m / (tau_m s + 1) of Eq. (12), from system identification.
struct ActuatorModel {
  double K_m = 1.0;
  double tau_m_s = 0.03;
  double delay_s = 0.002;  ///< sampling and transport delay of the digital loop [s]
};

/// One axis' loop: PID (Eq. 10) with the D filter, G_m, and G_d = 1 / (J s) (Eq. 13).
struct AxisLoop {
  double P_nm = 0.0, I_nm = 0.0,
         D_nm = 0.0;              ///< PID gains in N m per rad/s (and per rad, per rad/s^2)
  double d_cutoff_rad_s = 188.5;  ///< derivative low-pass
  double inertia_kg_m2 = 0.01;    ///< J_a of this axis
};

/// The loop of axis `axis` of the rate controller's parameters on the unloaded vehicle.
AxisLoop axisLoop(const RateControlParams& rate, const Eigen::Matrix3d& J_a, int axis);

/// Eq. (13b) at s = j w, scaled by k_k / j_t (the scheduled gain over the inertia ratio).
std::complex<double> openLoop(const AxisLoop& loop, const ActuatorModel& act, double w_rad_s,
                              double gain_ratio = 1.0);

/// Margins of one open loop.
struct Margins {
  double crossover_rad_s = 0.0;  ///< |L| = 1
  double phase_margin_deg = 0.0;
  double phase_crossover_rad_s = 0.0;  ///< angle L = -180 deg (0 if none in range)
  double gain_margin_db = 0.0;         ///< infinity reported as 1e9
};

Margins margins(const AxisLoop& loop, const ActuatorModel& act, double gain_ratio = 1.0,
                double w_min = 0.1, double w_max = 5000.0);

/// Structured-singular-value analysis of one axis with J_t / J_a = d_J and K_k = d_K both in
/// [1, bound]: the loop gain r = d_K / d_J spans [1/bound, bound], written r0 (1 + w delta)
/// with |delta| <= 1. For this single (real) parameter mu(w) = |w r0 L0 / (1 + r0 L0)| if the
/// parameter is taken complex (an upper bound of the real mu).
struct MuResult {
  double mu_peak = 0.0;
  double mu_peak_freq_rad_s = 0.0;
  /// The mu-critical corner: the gain ratio with the least phase margin, and its margins.
  double critical_gain_ratio = 1.0;
  Margins critical;
  std::vector<double> freq_rad_s, mu;
};

MuResult muAnalysis(const AxisLoop& loop, const ActuatorModel& act, double bound,
                    double w_min = 1.0, double w_max = 600.0, int points = 400);

/// Frequency response estimate from input u and output y sampled at dt: G(jw) = S_uy / S_uu
/// averaged over Hann-windowed segments with 50 % overlap, at the given frequencies [rad/s].
std::vector<std::complex<double>> estimateFrequencyResponse(const std::vector<double>& u,
                                                            const std::vector<double>& y, double dt,
                                                            const std::vector<double>& freq_rad_s,
                                                            int segment);

/// Least-squares fit of K / (tau s + 1) to a measured response: tau by a fine search, K in
/// closed form for each tau.
ActuatorModel fitFirstOrder(const std::vector<double>& freq_rad_s,
                            const std::vector<std::complex<double>>& G);

}  // namespace flyaware
