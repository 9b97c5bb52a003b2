#include "flyaware/core/latency_estimator.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace flyaware {
namespace {

constexpr double kSlackS = 1e-6;      // the nanosecond rounding of stamps
constexpr double kMaxGapS = 0.02;     // a longer gap between gyro samples is a dropout
constexpr double kValidWeight = 0.5;  // about 0.7 time constants of samples in

}  // namespace

std::string LatencyEstimatorParams::validate() const {
  const auto pos = [](double v) { return std::isfinite(v) && v > 0.0; };
  if (!pos(max_lag_s) || !pos(step_s) || !pos(time_constant_s) || !pos(average_s))
    return "latency max_lag_s, step_s, time_constant_s and average_s must be positive numbers";
  if (max_lag_s / step_s > 1000.0 || step_s > max_lag_s)
    return "latency: need step_s <= max_lag_s and at most 1000 candidate lags";
  if (!(std::isfinite(min_contrast) && min_contrast >= 1.0))
    return "latency min_contrast must be a number >= 1";
  return "";
}

LatencyEstimator::LatencyEstimator(const LatencyEstimatorParams& p)
    : p_(p),
      cost_(static_cast<std::size_t>(std::floor(p.max_lag_s / p.step_s + kSlackS)) + 1, 0.0) {}

void LatencyEstimator::gyro(double t_s, const Eigen::Vector3d& w) {
  if (!std::isfinite(t_s) || !w.allFinite() || (!gyro_.empty() && t_s <= gyro_.back().first))
    return;
  if (!gyro_.empty() && t_s - gyro_.back().first > kMaxGapS)
    gyro_.clear();  // a dropout: no window spans it
  gyro_.emplace_back(t_s, w);
  const double keep = t_s - p_.max_lag_s - p_.average_s - 2.0 * kMaxGapS;
  while (gyro_.size() > 1 && gyro_.front().first < keep)
    gyro_.pop_front();
}

bool LatencyEstimator::gyroMean(double t_s, Eigen::Vector3d* mean) const {
  const auto after = [](double t, const std::pair<double, Eigen::Vector3d>& s) {
    return t < s.first;
  };
  // Samples in (t_s - average_s / 2, t_s + average_s / 2], the ones there are (none beyond the
  // latest): from the first after the window's start to the last at its end.
  const double half = 0.5 * p_.average_s;
  auto first = std::upper_bound(gyro_.begin(), gyro_.end(), t_s - half + kSlackS, after);
  auto last = std::upper_bound(first, gyro_.end(), t_s + half + kSlackS, after);
  if (first == last)
    return false;
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (auto it = first; it != last; ++it)
    sum += it->second;
  *mean = sum / static_cast<double>(last - first);
  return true;
}

void LatencyEstimator::reference(double t_s, const Eigen::Vector3d& w) {
  if (!std::isfinite(t_s) || !w.allFinite() || (have_ref_ && t_s <= last_ref_t_))
    return;
  if (gyro_.empty() || gyro_.front().first > t_s - p_.max_lag_s - 0.5 * p_.average_s + kSlackS ||
      gyro_.back().first < t_s - kSlackS)
    return;  // the gyro does not cover every candidate's window (yet, or across a dropout)
  std::vector<double> e(cost_.size());
  for (std::size_t k = 0; k < cost_.size(); ++k) {
    Eigen::Vector3d g;
    if (!gyroMean(t_s - static_cast<double>(k) * p_.step_s, &g))
      return;
    e[k] = (w - g).squaredNorm();
  }
  const double dt = have_ref_ ? std::min(t_s - last_ref_t_, p_.time_constant_s) : 0.01;
  const double a = std::exp(-dt / p_.time_constant_s);
  for (std::size_t k = 0; k < cost_.size(); ++k)
    cost_[k] = a * cost_[k] + (1.0 - a) * e[k];
  weight_ = a * weight_ + (1.0 - a);
  last_ref_t_ = t_s;
  have_ref_ = true;
}

LatencyEstimator::Estimate LatencyEstimator::estimate() const {
  Estimate out;
  if (weight_ < kValidWeight)
    return out;
  const auto best = std::min_element(cost_.begin(), cost_.end());
  const std::size_t j = static_cast<std::size_t>(best - cost_.begin());
  const double mean = std::accumulate(cost_.begin(), cost_.end(), 0.0) / cost_.size();
  out.contrast = *best > 0.0 ? mean / *best : (mean > 0.0 ? 1e9 : 1.0);
  double lag = static_cast<double>(j) * p_.step_s;
  if (j > 0 && j + 1 < cost_.size()) {
    const double l = cost_[j - 1], c = cost_[j], r = cost_[j + 1];
    const double curvature = l - 2.0 * c + r;
    if (curvature > 0.0)
      lag += 0.5 * p_.step_s * (l - r) / curvature;  // the parabola's vertex, within a step
  }
  out.lag_s = std::clamp(lag, 0.0, p_.max_lag_s);
  out.valid = out.contrast >= p_.min_contrast;
  return out;
}

}  // namespace flyaware
