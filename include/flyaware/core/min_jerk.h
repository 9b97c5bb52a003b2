// Minimum-jerk point-to-point segments (rest to rest) for the mission's flat-output references:
// p(s) = p0 + (p1 - p0)(10 s^3 - 15 s^4 + 6 s^5), s = t / T. The peak speed is 1.875 |p1 - p0| / T,
// so a speed limit v_max gives T = 1.875 d / v_max.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cmath>

namespace flyaware {

struct FlatSample {
  Eigen::Vector3d p = Eigen::Vector3d::Zero();
  Eigen::Vector3d v = Eigen::Vector3d::Zero();
  Eigen::Vector3d a = Eigen::Vector3d::Zero();
  Eigen::Vector3d j = Eigen::Vector3d::Zero();  ///< jerk [m/s^3]
};

class MinJerkSegment {
 public:
  MinJerkSegment() = default;
  /// From p0 to p1 within the speed limit v_max [m/s] and the acceleration limit a_max [m/s^2]
  /// (peak of 5.77 d / T^2), at least min_duration_s long.
  MinJerkSegment(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1, double v_max, double a_max,
                 double min_duration_s = 0.5)
      : p0_(p0), d_(p1 - p0) {
    const double dist = d_.norm();
    T_ = std::max({min_duration_s, 1.875 * dist / std::max(1e-6, v_max),
                   std::sqrt(5.7735 * dist / std::max(1e-6, a_max))});
  }
  double duration() const { return T_; }
  Eigen::Vector3d end() const { return p0_ + d_; }
  FlatSample at(double t) const {
    const double s = std::clamp(t / T_, 0.0, 1.0);
    const double s2 = s * s, s3 = s2 * s;
    FlatSample out;
    out.p = p0_ + d_ * (10.0 * s3 - 15.0 * s3 * s + 6.0 * s3 * s2);
    if (t > 0.0 && t < T_) {
      out.v = d_ * (30.0 * s2 - 60.0 * s3 + 30.0 * s3 * s) / T_;
      out.a = d_ * (60.0 * s - 180.0 * s2 + 120.0 * s3) / (T_ * T_);
      out.j = d_ * (60.0 - 360.0 * s + 360.0 * s2) / (T_ * T_ * T_);
    }
    return out;
  }

 private:
  Eigen::Vector3d p0_ = Eigen::Vector3d::Zero(), d_ = Eigen::Vector3d::Zero();
  double T_ = 1.0;
};

}  // namespace flyaware
