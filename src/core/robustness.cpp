#include "flyaware/core/robustness.h"

#include <algorithm>
#include <cmath>

namespace flyaware {
namespace {

constexpr double kPi = 3.14159265358979323846;
using cd = std::complex<double>;

double phaseDeg(const cd& z) {
  return std::arg(z) * 180.0 / kPi;
}

}  // namespace

AxisLoop axisLoop(const RateControlParams& r, const Eigen::Matrix3d& J_a, int axis) {
  AxisLoop l;
  const double s = r.torque_scale_nm[axis] * r.K[axis];
  l.P_nm = r.P[axis] * s;
  l.I_nm = r.I[axis] * s;
  l.D_nm = r.D[axis] * s;
  l.d_cutoff_rad_s = 2.0 * kPi * r.dgyro_cutoff_hz;
  l.inertia_kg_m2 = J_a(axis, axis);
  return l;
}

cd openLoop(const AxisLoop& l, const ActuatorModel& a, double w, double ratio) {
  const cd s(0.0, w);
  const cd pid = l.P_nm + l.I_nm / s + l.D_nm * s / (s / l.d_cutoff_rad_s + 1.0);  // Eq. (10)
  const cd gm = a.K_m / (a.tau_m_s * s + 1.0) * std::exp(-s * a.delay_s);          // Eq. (12)
  const cd gd = 1.0 / (l.inertia_kg_m2 * s);                                       // Eq. (13)
  return ratio * pid * gm * gd;                                                    // Eq. (13b)
}

Margins margins(const AxisLoop& l, const ActuatorModel& a, double ratio, double w_min,
                double w_max) {
  Margins m;
  m.gain_margin_db = 1e9;
  const int n = 20000;
  double prev_w = w_min;
  cd prev = openLoop(l, a, w_min, ratio);
  double prev_phase = phaseDeg(prev);
  double unwrap = 0.0;
  bool found_c = false, found_p = false;
  for (int i = 1; i <= n; ++i) {
    const double w = w_min * std::pow(w_max / w_min, static_cast<double>(i) / n);
    const cd L = openLoop(l, a, w, ratio);
    double phase = phaseDeg(L) + unwrap;
    while (phase - prev_phase > 180.0)
      phase -= 360.0, unwrap -= 360.0;
    while (phase - prev_phase < -180.0)
      phase += 360.0, unwrap += 360.0;
    if (!found_c && std::abs(prev) >= 1.0 && std::abs(L) < 1.0) {
      const double f = (std::abs(prev) - 1.0) / (std::abs(prev) - std::abs(L));
      m.crossover_rad_s = prev_w + f * (w - prev_w);
      m.phase_margin_deg = 180.0 + prev_phase + f * (phase - prev_phase);
      found_c = true;
    }
    if (!found_p && prev_phase > -180.0 && phase <= -180.0) {
      const double f = (prev_phase + 180.0) / (prev_phase - phase);
      m.phase_crossover_rad_s = prev_w + f * (w - prev_w);
      const double mag = std::abs(prev) + f * (std::abs(L) - std::abs(prev));
      m.gain_margin_db = -20.0 * std::log10(mag);
      found_p = true;
    }
    prev = L;
    prev_w = w;
    prev_phase = phase;
  }
  return m;
}

MuResult muAnalysis(const AxisLoop& l, const ActuatorModel& a, double bound, double w_min,
                    double w_max, int points) {
  MuResult r;
  const double lo = 1.0 / bound, hi = bound;
  const double r0 = 0.5 * (lo + hi), wgt = (hi - lo) / (hi + lo);
  for (int i = 0; i < points; ++i) {
    const double w = w_min * std::pow(w_max / w_min, static_cast<double>(i) / (points - 1));
    const cd L0 = openLoop(l, a, w);
    const double mu = std::abs(wgt * r0 * L0 / (1.0 + r0 * L0));
    r.freq_rad_s.push_back(w);
    r.mu.push_back(mu);
    if (mu > r.mu_peak) {
      r.mu_peak = mu;
      r.mu_peak_freq_rad_s = w;
    }
  }
  // The corner with the least phase margin.
  r.critical.phase_margin_deg = 1e9;
  for (double ratio : {lo, 1.0, hi}) {
    const Margins m = margins(l, a, ratio);
    if (m.phase_margin_deg < r.critical.phase_margin_deg) {
      r.critical = m;
      r.critical_gain_ratio = ratio;
    }
  }
  return r;
}

std::vector<cd> estimateFrequencyResponse(const std::vector<double>& u,
                                          const std::vector<double>& y, double dt,
                                          const std::vector<double>& freqs, int segment) {
  std::vector<cd> G(freqs.size(), cd(0.0, 0.0));
  const int n = static_cast<int>(std::min(u.size(), y.size()));
  if (segment < 16 || n < segment)
    return G;
  std::vector<double> window(segment);
  for (int k = 0; k < segment; ++k)
    window[k] = 0.5 - 0.5 * std::cos(2.0 * kPi * k / (segment - 1));
  for (std::size_t f = 0; f < freqs.size(); ++f) {
    cd Suy(0.0, 0.0), Suu(0.0, 0.0);
    for (int start = 0; start + segment <= n; start += segment / 2) {
      cd U(0.0, 0.0), Y(0.0, 0.0);
      for (int k = 0; k < segment; ++k) {
        const cd e = std::polar(1.0, -freqs[f] * k * dt);
        U += window[k] * u[start + k] * e;
        Y += window[k] * y[start + k] * e;
      }
      Suy += std::conj(U) * Y;  // cross-spectrum
      Suu += std::conj(U) * U;
    }
    G[f] = Suy / Suu;
  }
  return G;
}

ActuatorModel fitFirstOrder(const std::vector<double>& freqs, const std::vector<cd>& G) {
  ActuatorModel best;
  double best_cost = 1e300;
  for (double tau = 0.002; tau <= 0.3; tau *= 1.002) {
    // For fixed tau the model is K h(w) with h = 1 / (j w tau + 1): K = Re(sum h* G) / sum |h|^2.
    cd num(0.0, 0.0);
    double den = 0.0;
    for (std::size_t i = 0; i < freqs.size(); ++i) {
      const cd h = 1.0 / cd(1.0, freqs[i] * tau);
      num += std::conj(h) * G[i];
      den += std::norm(h);
    }
    const double K = num.real() / den;
    double cost = 0.0;
    for (std::size_t i = 0; i < freqs.size(); ++i)
      cost += std::norm(G[i] - K / cd(1.0, freqs[i] * tau));
    if (cost < best_cost) {
      best_cost = cost;
      best.K_m = K;
      best.tau_m_s = tau;
    }
  }
  best.delay_s = 0.0;
  return best;
}

}  // namespace flyaware
