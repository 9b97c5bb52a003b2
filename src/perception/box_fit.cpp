// Gravity-aligned 9D box fit and shape classification (paper Sec. III-A-2).
#include "flyaware/perception/box_fit.h"

#include <pcl/ModelCoefficients.h>
#include <pcl/PointIndices.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/sample_consensus/method_types.h>
#include <pcl/sample_consensus/model_types.h>
#include <pcl/segmentation/sac_segmentation.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <opencv2/imgproc.hpp>

namespace flyaware::perception {

std::string BoxFitParams::validate() const {
  if (!(extent_percentile >= 0.0 && extent_percentile < 20.0))
    return "extent_percentile must be in [0, 20)";
  if (!(top_min_fraction > 0.0 && top_min_fraction < 1.0))
    return "top_min_fraction must be in (0, 1)";
  if (!(top_eps_deg > 0.0 && top_eps_deg < 45.0))
    return "top_eps_deg must be in (0, 45)";
  if (!(shape_distance_m > 0.0) || !(shape_noise_sigmas > 0.0))
    return "shape_distance_m and shape_noise_sigmas must be positive";
  if (!(cylinder_max_rectangularity > 0.5 && cylinder_max_rectangularity < 1.0))
    return "cylinder_max_rectangularity must be in (0.5, 1)";
  if (!(sphere_min_fraction > 0.0 && sphere_min_fraction <= 1.0))
    return "sphere_min_fraction must be in (0, 1]";
  if (max_shape_points < 50)
    return "max_shape_points must be >= 50";
  return {};
}

namespace {

double percentile(std::vector<double> v, double pct) {
  if (v.empty())
    return 0.0;
  const std::size_t k =
      std::min(v.size() - 1,
               static_cast<std::size_t>(pct / 100.0 * static_cast<double>(v.size() - 1) + 0.5));
  std::nth_element(v.begin(), v.begin() + k, v.end());
  return v[k];
}

// Residuals of a section across a footprint, points (across, height): the mean distance, each
// capped at `cap`, to a box's section (its top at `height`, its sides at the robust across
// extents) and to the circle (centre across, centre height, radius) of `arc`.
std::pair<double, double> sectionResiduals(const pcl::PointCloud<pcl::PointXYZ>& section,
                                           double height, const std::vector<float>& arc,
                                           double cap) {
  std::vector<double> across;
  across.reserve(section.size());
  for (const pcl::PointXYZ& q : section)
    across.push_back(q.x);
  const double lo = percentile(across, 2.0), hi = percentile(across, 98.0);
  double box = 0.0, circle = 0.0;
  for (const pcl::PointXYZ& q : section) {
    box += std::min({cap, std::fabs(double(q.y) - height), std::fabs(double(q.x) - lo),
                     std::fabs(double(q.x) - hi)});
    circle +=
        std::min(cap, std::fabs(std::hypot(double(q.x) - arc[0], double(q.y) - arc[1]) - arc[2]));
  }
  const double n = std::max<double>(1.0, section.size());
  return {box / n, circle / n};
}

// A handle on a standing cylinder (a mug's): the share of the object's points that stand off its
// side, radially between r + kGap and r + kReach from the axis at mid heights, within the
// densest sector of kSector. Depth noise and flying pixels spread around the circle; a handle is
// one narrow sector.
double handleShare(const std::vector<Eigen::Vector3d>& pts, const std::vector<double>& h,
                   const Eigen::Vector3d& origin, const Eigen::Vector3d& e1,
                   const Eigen::Vector3d& e2, const Eigen::Vector2d& axis, double r, double height,
                   double thr) {
  constexpr int kBins = 36;
  constexpr int kSector = 4;  // bins of 10 deg
  const double gap = std::max(0.006, 1.5 * thr), reach = 0.04;
  if (pts.empty() || !(r > 0.0))
    return 0.0;
  std::array<int, kBins> bins{};
  for (std::size_t k = 0; k < pts.size(); ++k) {
    if (h[k] < 0.1 * height || h[k] > 0.9 * height)
      continue;
    const Eigen::Vector3d d = pts[k] - origin;
    const Eigen::Vector2d q = Eigen::Vector2d(e1.dot(d), e2.dot(d)) - axis;
    const double rho = q.norm();
    if (rho < r + gap || rho > r + reach)
      continue;
    const double a = std::atan2(q.y(), q.x()) + M_PI;
    ++bins[std::min(kBins - 1, static_cast<int>(a / (2.0 * M_PI) * kBins))];
  }
  int best = 0;
  for (int b = 0; b < kBins; ++b) {
    int n = 0;
    for (int j = 0; j < kSector; ++j)
      n += bins[(b + j) % kBins];
    best = std::max(best, n);
  }
  return static_cast<double>(best) / static_cast<double>(pts.size());
}

// An open top (a cup's, a mug's): seen from above, a closed cylinder shows its cap on the far
// half of its footprint, an open one the inside of its far wall, below the rim. Returns the share
// of the far half's ring points (0.5-1.1 r from the axis, away from the camera's foot) lying more
// than `drop` below the top; 0 when the inside (within 0.5 r) rises to the top (a bottle's neck, a
// cap) or too few points show the far half.
constexpr double kOpenDrop = 0.015;  // the inside lies at least this far below the rim [m]

double openShare(const std::vector<Eigen::Vector3d>& pts, const std::vector<double>& h,
                 const Eigen::Vector3d& origin, const Eigen::Vector3d& e1,
                 const Eigen::Vector3d& e2, const Eigen::Vector2d& axis, double r, double height,
                 double drop) {
  constexpr int kMinRing = 12;
  if (pts.empty() || !(r > 0.0) || axis.norm() < 1e-6)
    return 0.0;
  const Eigen::Vector2d away = axis.normalized();  // from the camera's foot (the origin)
  int ring = 0, low = 0;
  std::vector<double> inner;
  for (std::size_t k = 0; k < pts.size(); ++k) {
    const Eigen::Vector3d d = pts[k] - origin;
    const Eigen::Vector2d q = Eigen::Vector2d(e1.dot(d), e2.dot(d)) - axis;
    const double rho = q.norm();
    if (rho < 0.5 * r) {
      inner.push_back(h[k]);
    } else if (rho <= 1.1 * r && q.dot(away) > 0.0 && h[k] > 0.2 * height) {
      ++ring;
      low += h[k] < height - drop ? 1 : 0;
    }
  }
  if (ring < kMinRing)
    return 0.0;
  if (inner.size() >= 0.05 * pts.size()) {
    std::nth_element(inner.begin(), inner.begin() + inner.size() / 2, inner.end());
    if (inner[inner.size() / 2] > height - drop)
      return 0.0;
  }
  return static_cast<double>(low) / ring;
}

struct Rect2 {
  double angle = 0.0;  // of the first axis [rad]
  Eigen::Vector2d center = Eigen::Vector2d::Zero();
  Eigen::Vector2d extent = Eigen::Vector2d::Zero();
};

// Robust extents of the points along the axes at `angle`.
Rect2 robustRect(const std::vector<Eigen::Vector2d>& pts, double angle, double pct) {
  const Eigen::Vector2d a(std::cos(angle), std::sin(angle)), b(-a.y(), a.x());
  std::vector<double> pa(pts.size()), pb(pts.size());
  for (std::size_t i = 0; i < pts.size(); ++i) {
    pa[i] = a.dot(pts[i]);
    pb[i] = b.dot(pts[i]);
  }
  const double a0 = percentile(pa, pct), a1 = percentile(pa, 100.0 - pct);
  const double b0 = percentile(pb, pct), b1 = percentile(pb, 100.0 - pct);
  Rect2 r;
  r.angle = angle;
  r.extent = Eigen::Vector2d(a1 - a0, b1 - b0);
  r.center = 0.5 * (a0 + a1) * a + 0.5 * (b0 + b1) * b;
  return r;
}

// The minimum-area rectangle with robust extents: coarse search over [0, 90) deg, then fine.
Rect2 minAreaRobustRect(const std::vector<Eigen::Vector2d>& pts, double pct) {
  Rect2 best;
  double best_area = std::numeric_limits<double>::infinity();
  auto consider = [&](double ang) {
    const Rect2 r = robustRect(pts, ang, pct);
    if (r.extent.prod() < best_area) {
      best_area = r.extent.prod();
      best = r;
    }
  };
  for (int k = 0; k < 45; ++k)
    consider(k * M_PI / 90.0);
  const double a0 = best.angle;
  for (int k = -8; k <= 8; ++k)
    consider(a0 + k * M_PI / 720.0);
  return best;
}

template <typename T>
std::vector<T> subsample(const std::vector<T>& v, int max_n) {
  if (static_cast<int>(v.size()) <= max_n)
    return v;
  std::vector<T> out;
  const double step = static_cast<double>(v.size()) / max_n;
  for (int k = 0; k < max_n; ++k)
    out.push_back(v[static_cast<std::size_t>(k * step)]);
  return out;
}

// The footprint's rectangle: the orientation from at most kAngleSearchPoints of its points, the
// robust extents from all of them.
Rect2 footprintRect(const std::vector<Eigen::Vector2d>& foot, double pct) {
  constexpr int kAngleSearchPoints = 1500;
  return robustRect(foot, minAreaRobustRect(subsample(foot, kAngleSearchPoints), pct).angle, pct);
}

// A cylinder of radius `r` lying on the support: its section across the axis is a circle of
// centre (c, r) through the points (across, height). Each point admits two centres,
// c = across -/+ sqrt(r^2 - (height - r)^2) (one when it lies at the axis' height or above the
// top); the centres of all points pile up at the true c. Returns the c with the most centres within
// `thr` (averaged over them) and the share of points within `thr` of that circle.
std::pair<double, double> restingArc(const pcl::PointCloud<pcl::PointXYZ>& section, double r,
                                     double thr) {
  if (section.size() < 10 || !(r > 0.0) || !(thr > 0.0))
    return {0.0, 0.0};
  std::vector<double> c;
  c.reserve(2 * section.size());
  for (const pcl::PointXYZ& q : section) {
    const double dy = double(q.y) - r;
    const double dx = std::sqrt(std::max(0.0, r * r - dy * dy));
    c.push_back(q.x - dx);
    if (dx > 0.5 * thr)
      c.push_back(q.x + dx);
  }
  std::sort(c.begin(), c.end());
  // The densest window of width 2 thr over the sorted centres.
  std::size_t best_lo = 0, best_n = 0;
  for (std::size_t lo = 0, hi = 0; lo < c.size(); ++lo) {
    while (hi < c.size() && c[hi] <= c[lo] + 2.0 * thr)
      ++hi;
    if (hi - lo > best_n) {
      best_n = hi - lo;
      best_lo = lo;
    }
  }
  double centre = 0.0;
  for (std::size_t k = best_lo; k < best_lo + best_n; ++k)
    centre += c[k];
  centre /= static_cast<double>(best_n);
  int on = 0;
  for (const pcl::PointXYZ& q : section)
    on += std::fabs(std::hypot(double(q.x) - centre, double(q.y) - r) - r) < thr ? 1 : 0;
  return {centre, static_cast<double>(on) / static_cast<double>(section.size())};
}

// Inlier share of a sample-consensus fit of `model` to 2D/3D points.
double consensusFraction(const pcl::PointCloud<pcl::PointXYZ>::Ptr& cloud, int model,
                         double threshold, double r_min, double r_max, pcl::ModelCoefficients* coef,
                         pcl::PointIndices* inliers) {
  if (cloud->size() < 10)
    return 0.0;
  pcl::SACSegmentation<pcl::PointXYZ> seg;
  seg.setModelType(model);
  seg.setMethodType(pcl::SAC_RANSAC);
  seg.setDistanceThreshold(threshold);
  seg.setMaxIterations(300);
  seg.setOptimizeCoefficients(true);
  if (r_max > 0.0)
    seg.setRadiusLimits(r_min, r_max);
  seg.setInputCloud(cloud);
  seg.segment(*inliers, *coef);
  return static_cast<double>(inliers->indices.size()) / static_cast<double>(cloud->size());
}

}  // namespace

Result<BoxFit> fitBox(const ColorCloud& cloud, const Segmentation& seg, int index,
                      const BoxFitParams& p, const SegmentationParams& sp) {
  if (const std::string e = p.validate(); !e.empty())
    return makeError(ErrorCode::kInvalidArgument, "bad box-fit parameters: " + e);
  if (index < 0 || index >= static_cast<int>(seg.segments.size()))
    return makeError(ErrorCode::kInvalidArgument, "no such segment");
  const Segment& s = seg.segments[index];
  const SupportPlane& pl = seg.planes.at(s.plane);
  const Eigen::Vector3d n = pl.normal;
  // Plane basis: e1, e2 span the plane, n is up.
  Eigen::Vector3d e1 = n.unitOrthogonal();
  Eigen::Vector3d e2 = n.cross(e1);
  const Eigen::Vector3d origin = -pl.offset * n;  // foot of the camera on the plane
  const bool smoothed = !seg.filtered_depth_m.empty();
  auto point = [&](int i) -> Eigen::Vector3d {
    const Eigen::Vector3d raw = cloud.xyz[i].cast<double>();
    if (!smoothed)
      return raw;
    return raw * (seg.filtered_depth_m[i] / raw.z());
  };
  const int N = static_cast<int>(s.indices.size());
  std::vector<Eigen::Vector3d> pts(N);
  std::vector<double> h(N);
  double z_sum = 0.0;
  for (int k = 0; k < N; ++k) {
    pts[k] = point(s.indices[k]);
    h[k] = pl.height(pts[k]);
    z_sum += pts[k].z();
  }
  const double z_med = z_sum / N;
  const double sigma = sp.depth_sigma_at_1m_m * z_med * z_med *
                       (smoothed ? 1.0 / (2 * std::max(1, sp.smoothing_radius_px) + 1) : 1.0);
  const double thr = std::max(p.shape_distance_m, p.shape_noise_sigmas * sigma);

  // Top face: the consensus height of a plane parallel to the support (1D: the densest window).
  std::vector<double> hs(h);
  std::sort(hs.begin(), hs.end());
  int best_count = 0;
  double top_h = 0.0;
  for (int a = 0, b = 0; a < N; ++a) {
    while (b < N && hs[b] - hs[a] <= 2.0 * thr)
      ++b;
    if (b - a >= best_count) {  // ties: the higher window (the top, not a lower ledge)
      best_count = b - a;
      top_h = 0.5 * (hs[a] + hs[b - 1]);
    }
  }
  std::vector<int> top;
  double mean_top = 0.0;
  for (int k = 0; k < N; ++k)
    if (std::fabs(h[k] - top_h) <= thr) {
      top.push_back(k);
      mean_top += h[k];
    }
  const double height_hi = percentile(h, 100.0 - p.extent_percentile);
  BoxFit fit;
  fit.points = N;
  fit.top_face = static_cast<double>(top.size()) >= p.top_min_fraction * N && !top.empty() &&
                 mean_top / top.size() > 0.5 * height_hi && mean_top / top.size() > sp.min_height_m;
  double height = height_hi;
  std::vector<Eigen::Vector2d> foot;
  if (fit.top_face) {
    height = mean_top / static_cast<double>(top.size());
    const PinholeIntrinsics& K = cloud.intrinsics;
    const bool rays = cloud.organized() && K.fx > 0.0;
    foot.reserve(top.size() * (rays ? 4 : 1));
    // A side-face point just below the top edge would cast onto the top plane in front of the
    // edge (by its depth below the top over the ray's slope): the silhouette uses a band only as
    // wide as the noise, and a point below the top plane keeps its own height, so that it drops
    // straight onto the plane (a side face is vertical).
    const double sil_thr = std::max(0.4 * p.shape_distance_m, p.shape_noise_sigmas * sigma);
    for (int k : top) {
      if (std::fabs(h[k] - height) > sil_thr)
        continue;
      if (rays) {
        // Pixel corners cast onto the top plane (or the point's lower height): a sharp
        // silhouette without the depth noise of the points on the top.
        const double at = std::min(h[k], height);
        const int i = s.indices[k], u = i % cloud.width, v = i / cloud.width;
        for (int c = 0; c < 4; ++c) {
          const double uu = u + ((c & 1) ? 0.5 : -0.5), vv = v + ((c & 2) ? 0.5 : -0.5);
          const Eigen::Vector3d ray((uu - K.cx) / K.fx, (vv - K.cy) / K.fy, 1.0);
          const double den = n.dot(ray);
          if (std::fabs(den) < 1e-6)
            continue;
          const Eigen::Vector3d q = ray * ((at - pl.offset) / den);
          foot.emplace_back(e1.dot(q - origin), e2.dot(q - origin));
        }
      } else {
        const Eigen::Vector3d q = pts[k] - (h[k] - height) * n;
        foot.emplace_back(e1.dot(q - origin), e2.dot(q - origin));
      }
    }
  } else {
    for (int k = 0; k < N; ++k)
      foot.emplace_back(e1.dot(pts[k] - origin), e2.dot(pts[k] - origin));
  }
  if (foot.size() < 3)
    return makeError(ErrorCode::kInvalidArgument, "too few points for a footprint");
  const std::vector<Eigen::Vector2d> foot_s = subsample(foot, 4 * p.max_shape_points);
  Rect2 rect = footprintRect(foot_s, p.extent_percentile);

  // Rectangularity of the top silhouette.
  if (fit.top_face) {
    const Eigen::Vector2d a(std::cos(rect.angle), std::sin(rect.angle)), b(-a.y(), a.x());
    std::vector<cv::Point2f> inside;
    for (const Eigen::Vector2d& q : foot_s) {
      const Eigen::Vector2d d = q - rect.center;
      if (std::fabs(a.dot(d)) <= 0.5 * rect.extent.x() &&
          std::fabs(b.dot(d)) <= 0.5 * rect.extent.y())
        inside.emplace_back(static_cast<float>(d.x()), static_cast<float>(d.y()));
    }
    if (inside.size() >= 3 && rect.extent.prod() > 0.0) {
      std::vector<cv::Point2f> hull;
      cv::convexHull(inside, hull);
      fit.scores.rectangularity = cv::contourArea(hull) / rect.extent.prod();
    }
  }

  // Sample-consensus fits on the sides (a circle or lines in the footprint) and a sphere.
  pcl::PointCloud<pcl::PointXYZ>::Ptr side(new pcl::PointCloud<pcl::PointXYZ>);
  pcl::PointCloud<pcl::PointXYZ>::Ptr all(new pcl::PointCloud<pcl::PointXYZ>);
  {
    std::vector<char> is_top(N, 0);
    if (fit.top_face)
      for (int k : top)
        is_top[k] = 1;
    std::vector<int> side_k, all_k;
    for (int k = 0; k < N; ++k) {
      all_k.push_back(k);
      if (!is_top[k] && h[k] > 0.15 * height && h[k] < 0.85 * height)
        side_k.push_back(k);
    }
    for (int k : subsample(side_k, p.max_shape_points)) {
      const Eigen::Vector3d d = pts[k] - origin;
      side->push_back(
          pcl::PointXYZ(static_cast<float>(e1.dot(d)), static_cast<float>(e2.dot(d)), 0.0f));
    }
    for (int k : subsample(all_k, p.max_shape_points))
      all->push_back(pcl::PointXYZ(static_cast<float>(pts[k].x()), static_cast<float>(pts[k].y()),
                                   static_cast<float>(pts[k].z())));
  }
  const double max_r = 0.75 * std::max(rect.extent.x(), rect.extent.y()) + 0.01;
  pcl::ModelCoefficients circle, sphere, line;
  pcl::PointIndices inl;
  if (side->size() >= 30) {
    fit.scores.cylinder =
        consensusFraction(side, pcl::SACMODEL_CIRCLE2D, thr, 0.005, max_r, &circle, &inl);
    const double f1 = consensusFraction(side, pcl::SACMODEL_LINE, thr, 0, 0, &line, &inl);
    pcl::PointCloud<pcl::PointXYZ>::Ptr rest(new pcl::PointCloud<pcl::PointXYZ>);
    std::vector<char> used(side->size(), 0);
    for (int i : inl.indices)
      used[i] = 1;
    for (std::size_t i = 0; i < side->size(); ++i)
      if (!used[i])
        rest->push_back((*side)[i]);
    const double f2 = consensusFraction(rest, pcl::SACMODEL_LINE, thr, 0, 0, &line, &inl) *
                      rest->size() / static_cast<double>(side->size());
    fit.scores.box = f1 + f2;
  }
  fit.scores.sphere = consensusFraction(all, pcl::SACMODEL_SPHERE, thr, 0.01, max_r, &sphere, &inl);
  const bool circle_ok = circle.values.size() == 3 && fit.scores.cylinder > 0.5 &&
                         fit.scores.cylinder > fit.scores.box + 0.1;
  const bool sphere_ok = sphere.values.size() == 4 && fit.scores.sphere >= p.sphere_min_fraction &&
                         std::fabs(2.0 * sphere.values[3] - height_hi) < 0.25 * height_hi;
  if (fit.top_face) {
    // The top silhouette's roundness, and with enough side points the side fits too: a top that
    // is not flat (a toy brick's studs) or a few pixels wide is rounded by its hull alone.
    double round = 2.0 * (p.cylinder_max_rectangularity - fit.scores.rectangularity);
    if (side->size() >= 30)
      round += fit.scores.cylinder - fit.scores.box;
    fit.shape = round > 0.0 ? ShapeClass::kCylinder : ShapeClass::kBox;
  } else if (sphere_ok && fit.scores.sphere > fit.scores.cylinder) {
    fit.shape = ShapeClass::kSphere;
  } else {
    fit.shape = circle_ok ? ShapeClass::kCylinder : ShapeClass::kBox;
  }

  Eigen::Vector2d c2 = rect.center;
  Eigen::Vector2d ext = rect.extent;
  double angle = rect.angle;
  if (ext.y() > ext.x()) {  // l >= w: x along the long side
    std::swap(ext.x(), ext.y());
    angle += M_PI / 2.0;
  }
  // A cylinder lying along the footprint's long side: across it, the points (across, height) of
  // the middle of its length lie on a circle of the height's diameter resting on the support
  // (restingArc), nearer to it (mean capped distance below 0.8 times) than to a box's section, its
  // top and sides: a box's edges stand off the circle, a cylinder's flank off the box's faces. Its
  // box keeps x along the axis.
  // An object on another one starts at the other's top (the support closes the others).
  auto baseBelow = [&s](double top) {
    return s.base_height_m > 0.0 && s.base_height_m < top ? s.base_height_m : 0.0;
  };
  if (const double base = baseBelow(height_hi);
      fit.shape != ShapeClass::kSphere && ext.x() > 1.05 * (height_hi - base)) {
    const Eigen::Vector2d along(std::cos(angle), std::sin(angle)), across(-along.y(), along.x());
    pcl::PointCloud<pcl::PointXYZ>::Ptr section(new pcl::PointCloud<pcl::PointXYZ>);
    // The middle of the length: the end faces (a can's lids) lie off both sections.
    std::vector<int> mid_k;
    for (int k = 0; k < N; ++k) {
      const Eigen::Vector3d d = pts[k] - origin;
      if (std::fabs(along.dot(Eigen::Vector2d(e1.dot(d), e2.dot(d)) - c2)) < 0.4 * ext.x())
        mid_k.push_back(k);
    }
    constexpr int kSectionPoints = 800;  // an arc needs few points
    for (int k : subsample(mid_k, std::min(p.max_shape_points, kSectionPoints))) {
      const Eigen::Vector3d d = pts[k] - origin;
      const Eigen::Vector2d f(e1.dot(d), e2.dot(d));
      section->push_back(
          pcl::PointXYZ(static_cast<float>(across.dot(f)), static_cast<float>(h[k] - base), 0.0f));
    }
    // The arc rests on its support. Its diameter lies between the mean height of the top points
    // (below a curved crest) and the height of the highest points (above it by the noise): the
    // radius of the five between whose arc lies nearest the section.
    const double r_hi = 0.5 * (height_hi - base), r_lo = std::min(r_hi, 0.5 * (height - base));
    double r = r_hi, centre = 0.0, lying = 0.0, box_res = 0.0, arc_res = 1e9;
    for (int i = 0; i < 5; ++i) {
      const double ri = r_lo + 0.25 * i * (r_hi - r_lo);
      const auto [ci, fi] = restingArc(*section, ri, thr);
      const std::vector<float> arc = {static_cast<float>(ci), static_cast<float>(ri),
                                      static_cast<float>(ri)};
      const auto [bi, ai] = sectionResiduals(*section, height - base, arc, 3.0 * thr);
      if (ai < arc_res) {
        r = ri, centre = ci, lying = fi, box_res = bi, arc_res = ai;
      }
    }
    fit.scores.lying_cylinder = lying;
    // Is the arc nearer the section than a box is?
    const bool lies = lying > 0.4 && arc_res < 0.8 * box_res;
    if (lies) {
      fit.shape = ShapeClass::kCylinder;
      fit.lying = true;
      fit.cylinder_radius_m = r;
      // The axis through the arc's centre (across the footprint), the length along it.
      c2 = c2 - across * across.dot(c2) + across * centre;
      ext = Eigen::Vector2d(ext.x(), 2.0 * r);
      height = base + 2.0 * r;
    }
  }
  if (circle.values.size() == 3 && !fit.lying)
    fit.cylinder_radius_m = circle.values[2];
  if (fit.lying) {
    // Box set above: length along x, the diameter across and up.
  } else if (fit.shape == ShapeClass::kCylinder) {
    double d = 0.5 * (ext.x() + ext.y());
    if (!fit.top_face && circle_ok) {  // open or hidden top: the side's circle
      d = 2.0 * circle.values[2];
      c2 = Eigen::Vector2d(circle.values[0], circle.values[1]);
    }
    ext = Eigen::Vector2d(d, d);
  } else if (fit.shape == ShapeClass::kSphere) {
    const double d = 2.0 * sphere.values[3];
    ext = Eigen::Vector2d(d, d);
    height = d;
  }
  if (fit.shape == ShapeClass::kCylinder && !fit.lying) {
    fit.scores.open = openShare(pts, h, origin, e1, e2, c2, 0.5 * ext.x(), height_hi,
                                std::max(kOpenDrop, 2.0 * thr));
    if (fit.scores.open >= kOpenTopShare) {
      // Open: no cap to take the top from. The rim is the height; the near wall's outside and the
      // far wall's inside span the footprint, whose narrower extent is the diameter (a handle
      // widens the other).
      height = height_hi;
      std::vector<Eigen::Vector2d> all_foot(N);
      for (int k = 0; k < N; ++k)
        all_foot[k] = Eigen::Vector2d(e1.dot(pts[k] - origin), e2.dot(pts[k] - origin));
      const Rect2 r =
          footprintRect(subsample(all_foot, 4 * p.max_shape_points), p.extent_percentile);
      const double d = std::min(r.extent.x(), r.extent.y());
      ext = Eigen::Vector2d(d, d);
      c2 = r.center;
    }
    fit.scores.handle = handleShare(pts, h, origin, e1, e2, c2, 0.5 * ext.x(), height, thr);
  }
  Eigen::Vector3d x_axis = std::cos(angle) * e1 + std::sin(angle) * e2;
  // Point the box x axis away from the camera's left-right ambiguity: positive towards +x cam.
  if (x_axis.x() < 0.0)
    x_axis = -x_axis;
  fit.box.rotation.col(0) = x_axis;
  fit.box.rotation.col(2) = n;
  fit.box.rotation.col(1) = n.cross(x_axis);
  const double base = baseBelow(height);
  fit.box.size_m = Eigen::Vector3d(ext.x(), ext.y(), height - base);
  fit.box.center_m = origin + c2.x() * e1 + c2.y() * e2 + (base + 0.5 * (height - base)) * n;
  if (!fit.box.size_m.allFinite() || (fit.box.size_m.array() <= 0.0).any())
    return makeError(ErrorCode::kInvalidArgument, "degenerate box (flat or empty cluster)");
  return fit;
}

}  // namespace flyaware::perception
