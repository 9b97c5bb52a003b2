// Tabletop segmentation (paper Sec. III-A-1, classical default backend).
#include "flyaware/perception/segmentation.h"

#include "flyaware/core/parallel_for.h"

#include <pcl/ModelCoefficients.h>
#include <pcl/PointIndices.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/sample_consensus/method_types.h>
#include <pcl/sample_consensus/model_types.h>
#include <pcl/segmentation/lccp_segmentation.h>
#include <pcl/segmentation/sac_segmentation.h>
#include <pcl/segmentation/supervoxel_clustering.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <numeric>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <set>
#include <unordered_map>

namespace flyaware::perception {

std::string SegmentationParams::validate() const {
  auto positive = [](double v) { return std::isfinite(v) && v > 0.0; };
  if (!(std::isfinite(depth_sigma_at_1m_m) && depth_sigma_at_1m_m >= 0.0))
    return "depth_sigma_at_1m_m must be finite and >= 0";
  if (!positive(min_depth_m) || !positive(max_depth_m) || max_depth_m <= min_depth_m)
    return "min_depth_m and max_depth_m must be positive with min < max";
  if (!positive(flying_pixel_jump))
    return "flying_pixel_jump must be positive";
  if (smoothing_radius_px < 0 || smoothing_radius_px > 5)
    return "smoothing_radius_px must be in [0, 5]";
  if (!positive(plane_distance_m) || !positive(plane_noise_sigmas))
    return "plane_distance_m and plane_noise_sigmas must be positive";
  if (plane_max_iterations < 10 || max_planes < 1 || plane_subsample_px < 1)
    return "plane_max_iterations >= 10, max_planes >= 1, plane_subsample_px >= 1 required";
  if (!(min_plane_fraction > 0.0 && min_plane_fraction < 1.0))
    return "min_plane_fraction must be in (0, 1)";
  if (!(gravity_eps_deg > 0.0 && gravity_eps_deg < 90.0))
    return "gravity_eps_deg must be in (0, 90)";
  if (!positive(min_height_m) || !positive(height_noise_sigmas) || !positive(cluster_tolerance_m))
    return "min_height_m, height_noise_sigmas and cluster_tolerance_m must be positive";
  if (min_cluster_points < 3)
    return "min_cluster_points must be >= 3";
  if (!positive(max_object_extent_m))
    return "max_object_extent_m must be positive";
  if (!(std::isfinite(lccp_voxel_m) && lccp_voxel_m >= 0.002 && lccp_voxel_m <= 0.05))
    return "lccp_voxel_m must be in [0.002, 0.05]";
  if (!(std::isfinite(lccp_seed_m) && lccp_seed_m > lccp_voxel_m && lccp_seed_m <= 0.2))
    return "lccp_seed_m must be in (lccp_voxel_m, 0.2]";
  if (!(std::isfinite(lccp_concavity_deg) && lccp_concavity_deg >= 0.0 &&
        lccp_concavity_deg <= 90.0))
    return "lccp_concavity_deg must be in [0, 90]";
  if (threads < 1 || threads > 64)
    return "threads must be in [1, 64]";
  if (!(color_split_min_share > 0.0 && color_split_min_share < 0.5))
    return "color_split_min_share must be in (0, 0.5)";
  if (!(support_cell_m >= 0.005 && support_cell_m <= 0.1))
    return "support_cell_m must be in [0.005, 0.1]";
  if (!(std::isfinite(support_margin_m) && support_margin_m >= 0.0))
    return "support_margin_m must be finite and >= 0";
  if (!(std::isfinite(edge_slope_per_px) && edge_slope_per_px >= 0.0))
    return "edge_slope_per_px must be finite and >= 0";
  if (!positive(plane_separation_m))
    return "plane_separation_m must be positive";
  if (!(std::isfinite(white_balance_max_gain) && white_balance_max_gain >= 1.0 &&
        white_balance_max_gain <= 3.0))
    return "white_balance_max_gain must be in [1, 3]";
  if (!(std::isfinite(support_color_max_height_m) && support_color_max_height_m >= 0.0))
    return "support_color_max_height_m must be finite and >= 0";
  return {};
}

Eigen::Matrix<double, 2, 3> SupportPlane::basis() const {
  const Eigen::Vector3d e1 = normal.unitOrthogonal();
  Eigen::Matrix<double, 2, 3> b;
  b.row(0) = e1.transpose();
  b.row(1) = normal.cross(e1).transpose();
  return b;
}

std::vector<std::pair<std::string, double>> colorShares(const ColorCloud& cloud,
                                                        const std::vector<int>& indices) {
  std::vector<std::pair<std::string, double>> out;
  if (indices.empty())
    return out;
  // Pale colours (a sage-green mug, a faded label) count in part as their hue and in part as
  // grey or white, by their saturation between kGrey and kChroma.
  constexpr double kGrey = 0.10, kChroma = 0.25;
  std::unordered_map<std::string, double> count;
  for (int i : indices) {
    const HsvColor c = rgbToHsv(cloud.rgb[i]);
    if (c.value < 0.22 || c.saturation >= kChroma || c.saturation < kGrey) {
      count[colorName(c)] += 1.0;
      continue;
    }
    const double w = (c.saturation - kGrey) / (kChroma - kGrey);
    HsvColor hue = c, grey = c;
    hue.saturation = kChroma;
    grey.saturation = 0.0;
    count[colorName(hue)] += w;
    count[colorName(grey)] += 1.0 - w;
  }
  for (const auto& [name, k] : count)
    out.emplace_back(name, k / static_cast<double>(indices.size()));
  std::sort(out.begin(), out.end(), [](const auto& a, const auto& b) {
    return a.second != b.second ? a.second > b.second : a.first < b.first;
  });
  return out;
}

HsvColor robustColor(const ColorCloud& cloud, const std::vector<int>& indices) {
  HsvColor out;
  if (indices.empty())
    return out;
  std::vector<double> s, v;
  s.reserve(indices.size());
  v.reserve(indices.size());
  double hx = 0.0, hy = 0.0;
  for (int i : indices) {
    const HsvColor c = rgbToHsv(cloud.rgb[i]);
    s.push_back(c.saturation);
    v.push_back(c.value);
    const double w = c.saturation * c.value;  // grey and dark pixels carry no hue
    hx += w * std::cos(c.hue_deg * M_PI / 180.0);
    hy += w * std::sin(c.hue_deg * M_PI / 180.0);
  }
  auto median = [](std::vector<double>& x) {
    std::nth_element(x.begin(), x.begin() + x.size() / 2, x.end());
    return x[x.size() / 2];
  };
  out.saturation = median(s);
  out.value = median(v);
  double h = std::atan2(hy, hx) * 180.0 / M_PI;
  out.hue_deg = h < 0.0 ? h + 360.0 : h;
  return out;
}

namespace {

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();

float depthSigma(const SegmentationParams& p, float z) {
  return static_cast<float>(p.depth_sigma_at_1m_m) * z * z;
}

// Flying pixels sit between a nearer and a farther neighbour; isolated pixels have no valid
// neighbour. Both are dropped. Then an edge-aware mean: neighbours within 3 sigma(z) (plus a
// floor) of the centre pixel are averaged, so depth edges stay sharp.
std::vector<float> filterDepth(const ColorCloud& c, const SegmentationParams& p) {
  const int W = c.width, H = c.height;
  std::vector<float> z(c.xyz.size(), kNaN);
  for (std::size_t i = 0; i < z.size(); ++i) {
    const float zi = c.xyz[i].z();
    if (std::isfinite(zi) && zi >= p.min_depth_m && zi <= p.max_depth_m)
      z[i] = zi;
  }
  std::vector<float> kept(z);
  const float r = static_cast<float>(p.flying_pixel_jump);
  for (int v = 0; v < H; ++v) {
    for (int u = 0; u < W; ++u) {
      const int i = v * W + u;
      const float zi = z[i];
      if (!std::isfinite(zi))
        continue;
      bool nearer = false, farther = false, any = false;
      const int nb[4][2] = {{-1, 0}, {1, 0}, {0, -1}, {0, 1}};
      for (const auto& d : nb) {
        const int uu = u + d[0], vv = v + d[1];
        if (uu < 0 || vv < 0 || uu >= W || vv >= H)
          continue;
        const float zn = z[vv * W + uu];
        if (!std::isfinite(zn))
          continue;
        any = true;
        nearer |= zn < zi * (1.0f - r);
        farther |= zn > zi * (1.0f + r);
      }
      if (!any || (nearer && farther))
        kept[i] = kNaN;
    }
  }
  const int R = p.smoothing_radius_px;
  if (R == 0 || p.depth_sigma_at_1m_m <= 0.0)
    return kept;
  std::vector<float> out(kept.size(), kNaN);
  for (int v = 0; v < H; ++v) {
    for (int u = 0; u < W; ++u) {
      const int i = v * W + u;
      const float zi = kept[i];
      if (!std::isfinite(zi))
        continue;
      const float tol = 3.0f * depthSigma(p, zi) + 0.002f;
      float sum = 0.0f;
      int n = 0;
      for (int vv = std::max(0, v - R); vv <= std::min(H - 1, v + R); ++vv) {
        const float* row = kept.data() + static_cast<std::size_t>(vv) * W;
        for (int uu = std::max(0, u - R); uu <= std::min(W - 1, u + R); ++uu) {
          const float zn = row[uu];
          if (std::fabs(zn - zi) < tol) {  // false for NaN
            sum += zn;
            ++n;
          }
        }
      }
      out[i] = sum / static_cast<float>(n);
    }
  }
  return out;
}

// A sensor that smooths its depth (a D435's spatial filter) bridges an occlusion edge with a
// ramp of pixels a few wide, and the ramp joins the objects in front of and behind it. A depth
// slope steeper than edge_slope_per_px of z per pixel over +-2 px is such an edge (a table at a
// grazing 20 deg slopes 0.5 % per pixel). Marks the edge pixels (empty when off or unorganized).
std::vector<std::uint8_t> occlusionEdges(const std::vector<float>& z, int W, int H,
                                         const SegmentationParams& p) {
  if (!(p.edge_slope_per_px > 0.0) || H < 5 || W < 5)
    return {};
  std::vector<std::uint8_t> edge(z.size(), 0);
  const float slope = static_cast<float>(p.edge_slope_per_px);
  for (int v = 2; v < H - 2; ++v)
    for (int u = 2; u < W - 2; ++u) {
      const int i = v * W + u;
      const float zi = z[i];
      if (!std::isfinite(zi))
        continue;
      const float lim = 4.0f * slope * zi;
      const float du = z[i + 2] - z[i - 2], dv = z[i + 2 * W] - z[i - 2 * W];
      if (std::fabs(du) > lim || std::fabs(dv) > lim)  // false for NaN
        edge[i] = 1;
    }
  return edge;
}

// Edge pixels left out of the clustering go back to the cluster of an image neighbour (within
// +-2 px) that is near in 3D: an object's own steep flanks (a cylinder's limb) are kept, the ramp
// between two objects is dropped.
void reattachEdges(const std::vector<Eigen::Vector3f>& pts, int W, int H,
                   const std::vector<std::uint8_t>& edge, const SegmentationParams& p,
                   std::vector<std::vector<int>>* comps) {
  std::vector<int> comp_of(pts.size(), -1);
  for (std::size_t c = 0; c < comps->size(); ++c)
    for (int i : (*comps)[c])
      comp_of[i] = static_cast<int>(c);
  std::vector<std::pair<int, int>> add;  // point, cluster
  for (int v = 2; v < H - 2; ++v)
    for (int u = 2; u < W - 2; ++u) {
      const int i = v * W + u;
      if (!edge[i] || comp_of[i] >= 0 || !pts[i].allFinite())
        continue;
      const float tol = std::max(0.01f, 3.0f * depthSigma(p, pts[i].z()));
      float best = tol * tol;
      int to = -1;
      for (int dv = -2; dv <= 2; ++dv)
        for (int du = -2; du <= 2; ++du) {
          const int j = i + dv * W + du;
          if (comp_of[j] < 0 || edge[j])
            continue;
          const float d = (pts[j] - pts[i]).squaredNorm();
          if (d < best) {
            best = d;
            to = comp_of[j];
          }
        }
      if (to >= 0)
        add.emplace_back(i, to);
    }
  for (const auto& [i, c] : add)
    (*comps)[c].push_back(i);
}

Eigen::Vector3d mean_of(const std::vector<Eigen::Vector3f>& pts, const std::vector<int>& idx) {
  Eigen::Vector3d m = Eigen::Vector3d::Zero();
  for (int i : idx)
    m += pts[i].cast<double>();
  return idx.empty() ? m : Eigen::Vector3d(m / static_cast<double>(idx.size()));
}

// Weighted least-squares plane through the points within k sigma of `plane`; two passes. With
// `only`, just those points count (the plane's connected region).
SupportPlane refinePlane(const std::vector<Eigen::Vector3f>& pts, const SupportPlane& seed,
                         const SegmentationParams& p, const std::vector<int>* only = nullptr) {
  SupportPlane plane = seed;
  std::vector<std::pair<Eigen::Vector3d, double>> in;  // inlier, weight
  const std::size_t n_all = only ? only->size() : pts.size();
  for (int pass = 0; pass < 2; ++pass) {
    in.clear();
    double wsum = 0.0;
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    for (std::size_t k = 0; k < n_all; ++k) {
      const Eigen::Vector3f& pf = pts[only ? (*only)[k] : k];
      if (!pf.allFinite())
        continue;
      const Eigen::Vector3d q = pf.cast<double>();
      const double sig = std::max(1e-4, static_cast<double>(depthSigma(p, pf.z())));
      const double tol = std::max(p.plane_distance_m, p.plane_noise_sigmas * sig);
      if (std::fabs(plane.height(q)) > tol)
        continue;
      const double w = 1.0 / (sig * sig + 1e-6);
      in.emplace_back(q, w);
      mean += w * q;
      wsum += w;
    }
    const int n = static_cast<int>(in.size());
    if (n < 3)
      return plane;
    mean /= wsum;
    Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
    for (const auto& [q, w] : in)
      cov += w * (q - mean) * (q - mean).transpose();
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(cov);
    Eigen::Vector3d nrm = es.eigenvectors().col(0);
    if (nrm.dot(plane.normal) < 0.0)
      nrm = -nrm;
    plane.normal = nrm.normalized();
    plane.offset = -plane.normal.dot(mean);
    plane.inliers = n;
  }
  return plane;
}

// The largest connected region of a plane's inliers on a grid of support_cell_m in plane
// coordinates (8-connected): sets the plane's hull and span, returns the region's points.
std::vector<int> planeRegion(const std::vector<Eigen::Vector3f>& pts, const std::vector<int>& among,
                             SupportPlane* plane, const SegmentationParams& p) {
  const double cell = 0.5 * p.support_cell_m;
  std::vector<int> in;
  std::vector<Eigen::Vector2d> uv;
  Eigen::Vector2d lo = Eigen::Vector2d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector2d hi = -lo;
  const Eigen::Matrix<double, 2, 3> basis = plane->basis();
  for (int i : among) {
    const Eigen::Vector3f& pf = pts[i];
    if (!pf.allFinite())
      continue;
    const Eigen::Vector3d q = pf.cast<double>();
    const double sig = std::max(1e-4, static_cast<double>(depthSigma(p, pf.z())));
    if (std::fabs(plane->height(q)) > std::max(p.plane_distance_m, p.plane_noise_sigmas * sig))
      continue;
    in.push_back(i);
    uv.push_back(basis * q);
    lo = lo.cwiseMin(uv.back());
    hi = hi.cwiseMax(uv.back());
  }
  plane->hull_m.clear();
  plane->span_m = 0.0;
  if (in.size() < 3)
    return {};
  const int gw = std::min(2000, static_cast<int>((hi.x() - lo.x()) / cell) + 3);
  const int gh = std::min(2000, static_cast<int>((hi.y() - lo.y()) / cell) + 3);
  cv::Mat occ = cv::Mat::zeros(gh, gw, CV_8U);
  std::vector<cv::Point> at(in.size());
  for (std::size_t k = 0; k < in.size(); ++k) {
    at[k] = cv::Point(std::clamp(static_cast<int>((uv[k].x() - lo.x()) / cell) + 1, 0, gw - 1),
                      std::clamp(static_cast<int>((uv[k].y() - lo.y()) / cell) + 1, 0, gh - 1));
    occ.at<std::uint8_t>(at[k]) = 1;
  }
  // Close one-cell gaps: a far or steeply seen surface samples the grid sparsely.
  cv::morphologyEx(occ, occ, cv::MORPH_CLOSE, cv::getStructuringElement(cv::MORPH_RECT, {3, 3}));
  cv::Mat labels, stats, centroids;
  const int n = cv::connectedComponentsWithStats(occ, labels, stats, centroids, 8, CV_32S);
  // The largest region by its points (its share of the image), not by its area on the plane:
  // a far surface at the same height covers more area with fewer pixels.
  std::vector<int> count(n, 0);
  for (const cv::Point& c : at)
    ++count[labels.at<int>(c)];
  int best = -1, best_area = 0;
  for (int l = 1; l < n; ++l)
    if (count[l] > best_area) {
      best_area = count[l];
      best = l;
    }
  std::vector<int> region;
  // The region's first and last cell of each grid row: their convex hull (and so its minimum-area
  // rectangle) is the hull of all its cells, from at most two points per row.
  std::vector<cv::Point2f> cells;
  for (int y = 0; y < gh; ++y) {
    const int* row = labels.ptr<int>(y);
    int x0 = 0, x1 = gw - 1;
    while (x0 < gw && row[x0] != best)
      ++x0;
    if (x0 == gw)
      continue;
    while (row[x1] != best)
      --x1;
    for (const int x : {x0, x1})
      cells.emplace_back(static_cast<float>(lo.x() + (x - 0.5) * cell),
                         static_cast<float>(lo.y() + (y - 0.5) * cell));
  }
  for (std::size_t k = 0; k < in.size(); ++k)
    if (labels.at<int>(at[k]) == best)
      region.push_back(in[k]);

  if (cells.size() >= 3) {
    std::vector<cv::Point2f> hull;
    cv::convexHull(cells, hull);
    for (const cv::Point2f& h : hull)
      plane->hull_m.emplace_back(h.x, h.y);
    const cv::RotatedRect r = cv::minAreaRect(cells);
    plane->span_m = std::hypot(r.size.width, r.size.height);
  }
  return region;
}

// Whether plane b crosses or nearly touches plane a's region (a spurious plane through object
// sides, or the same surface again): some hull corner of a lies within `sep` of b, or corners lie
// on both sides of it.
bool planesMeet(const SupportPlane& a, const SupportPlane& b, double sep) {
  const Eigen::Matrix<double, 2, 3> basis = a.basis();
  bool pos = false, neg = false;
  for (const Eigen::Vector2d& h : a.hull_m) {
    const Eigen::Vector3d q = basis.transpose() * h - a.offset * a.normal;
    const double d = b.height(q);
    if (std::fabs(d) < sep)
      return true;
    (d > 0.0 ? pos : neg) = true;
  }
  return pos && neg;
}

// Robust diagonal of a plane's inlier patch [m] (2nd to 98th percentile in the plane).
double planeSpan(const pcl::PointCloud<pcl::PointXYZ>& sample, const pcl::PointIndices& inl,
                 const SupportPlane& plane) {
  const Eigen::Matrix<double, 2, 3> basis = plane.basis();
  std::vector<double> a, b;
  a.reserve(inl.indices.size());
  b.reserve(inl.indices.size());
  for (int i : inl.indices) {
    const Eigen::Vector3d q = sample[i].getVector3fMap().cast<double>();
    const Eigen::Vector2d f = basis * q;
    a.push_back(f.x());
    b.push_back(f.y());
  }
  if (a.size() < 10)
    return 0.0;
  auto range = [](std::vector<double>& v) {
    const std::size_t lo = v.size() / 50, hi = v.size() - 1 - v.size() / 50;
    std::nth_element(v.begin(), v.begin() + lo, v.end());
    const double vlo = v[lo];
    std::nth_element(v.begin(), v.begin() + hi, v.end());
    return v[hi] - vlo;
  };
  return std::hypot(range(a), range(b));
}

// RANSAC for up to max_planes horizontal planes on a subsample, each refined on the full cloud.
std::vector<SupportPlane> findPlanes(const std::vector<Eigen::Vector3f>& pts, int width, int height,
                                     const SegmentationParams& p,
                                     const std::optional<Eigen::Vector3d>& up,
                                     std::size_t /*valid_count*/) {
  pcl::PointCloud<pcl::PointXYZ>::Ptr sample(new pcl::PointCloud<pcl::PointXYZ>);
  const int s = p.plane_subsample_px;
  if (height > 1) {
    for (int v = 0; v < height; v += s)
      for (int u = 0; u < width; u += s) {
        const Eigen::Vector3f& q = pts[static_cast<std::size_t>(v) * width + u];
        if (q.allFinite())
          sample->push_back(pcl::PointXYZ(q.x(), q.y(), q.z()));
      }
  } else {
    for (std::size_t i = 0; i < pts.size(); i += static_cast<std::size_t>(s * s))
      if (pts[i].allFinite())
        sample->push_back(pcl::PointXYZ(pts[i].x(), pts[i].y(), pts[i].z()));
  }
  std::vector<SupportPlane> planes;
  // The plane normal's constraint: gravity, or the first plane found (a plain pair, not an
  // optional: GCC 12 warns falsely about optional<Vector3d> here).
  bool have_axis = up.has_value();
  Eigen::Vector3d axis = up.value_or(Eigen::Vector3d::UnitZ());
  const std::size_t min_sample =
      static_cast<std::size_t>(p.min_plane_fraction * static_cast<double>(sample->size()));
  // Plane refinement and regions on every second row and column of a frame at least 400 px wide:
  // a quarter of the points.
  std::vector<int> fit_points;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const bool kept = height <= 1 || width < 400 || ((i % width) % 2 == 0 && (i / width) % 2 == 0);
    if (kept && pts[i].allFinite())
      fit_points.push_back(static_cast<int>(i));
  }
  const std::size_t fit_valid = fit_points.size();
  for (int round = 0; round < 2 * p.max_planes && static_cast<int>(planes.size()) < p.max_planes &&
                      sample->size() >= 3 && sample->size() >= min_sample;
       ++round) {
    pcl::SACSegmentation<pcl::PointXYZ> seg;
    seg.setOptimizeCoefficients(false);
    seg.setMethodType(pcl::SAC_RANSAC);
    seg.setDistanceThreshold(p.plane_distance_m);
    seg.setMaxIterations(p.plane_max_iterations);
    if (have_axis) {
      seg.setModelType(pcl::SACMODEL_PERPENDICULAR_PLANE);
      seg.setAxis(axis.cast<float>());
      seg.setEpsAngle(p.gravity_eps_deg * M_PI / 180.0);
    } else {
      seg.setModelType(pcl::SACMODEL_PLANE);
    }
    seg.setInputCloud(sample);
    pcl::PointIndices inl;
    pcl::ModelCoefficients coef;
    seg.segment(inl, coef);
    if (inl.indices.size() < std::max<std::size_t>(min_sample, 3) || coef.values.size() != 4)
      break;
    SupportPlane plane;
    plane.normal = Eigen::Vector3d(coef.values[0], coef.values[1], coef.values[2]);
    plane.offset = coef.values[3] / plane.normal.norm();
    plane.normal.normalize();
    // Up: against gravity when known, else towards the camera (the camera is above a support).
    const bool flip = up ? plane.normal.dot(*up) < 0.0 : plane.offset < 0.0;
    if (flip) {
      plane.normal = -plane.normal;
      plane.offset = -plane.offset;
    }
    plane = refinePlane(pts, plane, p, &fit_points);
    // Refit on the largest connected region only: a plane's stray inliers (object sides at its
    // height) must not tilt it. Too few inliers or too small a patch: no support, no region.
    const bool candidate = static_cast<double>(plane.inliers) >= p.min_plane_fraction * fit_valid &&
                           planeSpan(*sample, inl, plane) > p.max_object_extent_m;
    if (candidate) {
      const std::vector<int> region = planeRegion(pts, fit_points, &plane, p);
      // A region of nearly all the inliers would refit to the same plane.
      if (region.size() >= 3 && region.size() < 0.95 * static_cast<double>(plane.inliers)) {
        plane = refinePlane(pts, plane, p, &region);
        planeRegion(pts, fit_points, &plane, p);
      }
    }
    // A support is larger than any object: a small horizontal patch is an object's top face, and
    // scattered inliers (carpet texture, object sides) have no large connected region.
    bool clear = true;
    for (const SupportPlane& q : planes)
      clear = clear && !planesMeet(q, plane, p.plane_separation_m) &&
              !planesMeet(plane, q, p.plane_separation_m);
    if (candidate && static_cast<double>(plane.inliers) >= p.min_plane_fraction * fit_valid &&
        plane.span_m > p.max_object_extent_m && clear)
      planes.push_back(plane);

    if (!have_axis) {
      axis = plane.normal;  // the first plane fixes "horizontal" when gravity is unknown
      have_axis = true;
    }
    // Drop this plane's sample points and look for the next one.
    pcl::PointCloud<pcl::PointXYZ>::Ptr rest(new pcl::PointCloud<pcl::PointXYZ>);
    std::vector<char> on(sample->size(), 0);
    for (int i : inl.indices)
      on[i] = 1;
    for (std::size_t i = 0; i < sample->size(); ++i)
      if (!on[i])
        rest->push_back((*sample)[i]);
    sample = rest;
  }
  // The support is the nearest plane to the camera (the highest surface under it).
  std::stable_sort(planes.begin(), planes.end(), [](const SupportPlane& a, const SupportPlane& b) {
    return std::fabs(a.offset) < std::fabs(b.offset);
  });
  return planes;
}

// Euclidean clusters of the points of each label, on a voxel grid: points are binned into voxels
// of half the tolerance and face-, edge- and corner-adjacent occupied voxels are joined
// (union-find). Points within the tolerance are always joined; points up to ~1.7 tolerances apart
// may be. O(n), where PCL's EuclideanClusterExtraction costs a kd-tree radius search per point
// (140 ms for 30k points on the 2-core target).
std::vector<std::vector<int>> euclideanComponents(const std::vector<Eigen::Vector3f>& pts,
                                                  const std::vector<int>& label,
                                                  const SegmentationParams& p) {
  const double leaf = 0.5 * p.cluster_tolerance_m;
  auto key = [](std::int64_t x, std::int64_t y, std::int64_t z, std::int64_t l) {
    return ((x & 0xffff) << 48) | ((y & 0xffff) << 32) | ((z & 0xffff) << 16) | (l & 0xffff);
  };
  std::unordered_map<std::int64_t, int> voxel_of_key;
  std::vector<std::array<std::int64_t, 4>> cell;  // x, y, z, label of each voxel
  std::vector<int> voxel_of_point(pts.size(), -1);
  for (std::size_t i = 0; i < pts.size(); ++i) {
    if (label[i] < 0)
      continue;
    const Eigen::Vector3f& q = pts[i];
    const std::array<std::int64_t, 4> c = {static_cast<std::int64_t>(std::floor(q.x() / leaf)),
                                           static_cast<std::int64_t>(std::floor(q.y() / leaf)),
                                           static_cast<std::int64_t>(std::floor(q.z() / leaf)),
                                           label[i]};
    auto [it, fresh] =
        voxel_of_key.emplace(key(c[0], c[1], c[2], c[3]), static_cast<int>(cell.size()));
    if (fresh)
      cell.push_back(c);
    voxel_of_point[i] = it->second;
  }
  std::vector<int> parent(cell.size());
  for (std::size_t v = 0; v < cell.size(); ++v)
    parent[v] = static_cast<int>(v);
  auto find = [&parent](int v) {
    while (parent[v] != v) {
      parent[v] = parent[parent[v]];
      v = parent[v];
    }
    return v;
  };
  for (std::size_t v = 0; v < cell.size(); ++v) {
    const auto& c = cell[v];
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dz = -1; dz <= 1; ++dz) {
          auto it = voxel_of_key.find(key(c[0] + dx, c[1] + dy, c[2] + dz, c[3]));
          if (it == voxel_of_key.end())
            continue;
          const int a = find(static_cast<int>(v)), b = find(it->second);
          if (a != b)
            parent[a] = b;
        }
  }
  std::unordered_map<int, int> comp_of_root;
  std::vector<std::vector<int>> comps;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    if (voxel_of_point[i] < 0)
      continue;
    auto [it, fresh] =
        comp_of_root.emplace(find(voxel_of_point[i]), static_cast<int>(comps.size()));
    if (fresh)
      comps.emplace_back();
    comps[it->second].push_back(static_cast<int>(i));
  }
  return comps;
}

// Splits a cluster of touching objects into its colours' parts: k-means (k up to kMaxColours) on
// (s cos h, s sin h, v / 2), centres nearer than kSameColour joined, then each colour's Euclidean
// parts; parts smaller than 3 min_cluster_points join the nearest large part. mergeStacked then
// joins the parts of one object again (a lid and its box). Returns {idx} when nothing splits.
std::vector<std::vector<int>> splitByColor(const ColorCloud& cloud,
                                           const std::vector<Eigen::Vector3f>& pts,
                                           const std::vector<int>& idx,
                                           const SegmentationParams& p) {
  constexpr int kMaxColours = 6, kMaxKmeans = 3000;
  constexpr double kSameColour = 0.3;
  const int n = static_cast<int>(idx.size());
  const int k = std::min(kMaxColours, n / std::max(1, p.min_cluster_points));
  if (k < 2)
    return {idx};
  cv::Mat feats(n, 3, CV_32F);
  for (int j = 0; j < n; ++j) {
    const HsvColor c = rgbToHsv(cloud.rgb[idx[j]]);
    const double a = c.hue_deg * M_PI / 180.0;
    feats.at<float>(j, 0) = static_cast<float>(c.saturation * std::cos(a));
    feats.at<float>(j, 1) = static_cast<float>(c.saturation * std::sin(a));
    feats.at<float>(j, 2) = static_cast<float>(0.5 * c.value);
  }
  cv::Mat sample = feats;
  if (n > kMaxKmeans) {
    sample = cv::Mat(kMaxKmeans, 3, CV_32F);
    for (int j = 0; j < kMaxKmeans; ++j)
      feats.row(static_cast<int>(static_cast<long>(j) * n / kMaxKmeans)).copyTo(sample.row(j));
  }
  cv::Mat sample_labels, centers;
  cv::setRNGSeed(1);
  cv::kmeans(sample, k, sample_labels,
             cv::TermCriteria(cv::TermCriteria::COUNT + cv::TermCriteria::EPS, 20, 1e-3), 1,
             cv::KMEANS_PP_CENTERS, centers);
  // Join centres of one colour (union-find over the k centres).
  std::vector<int> root(k);
  std::iota(root.begin(), root.end(), 0);
  auto find = [&root](int a) {
    while (root[a] != a)
      a = root[a] = root[root[a]];
    return a;
  };
  for (int a = 0; a < k; ++a)
    for (int b = a + 1; b < k; ++b)
      if (cv::norm(centers.row(a) - centers.row(b)) < kSameColour)
        root[find(a)] = find(b);
  std::vector<int> label(pts.size(), -1);
  std::set<int> colours;
  for (int j = 0; j < n; ++j) {
    int best = 0;
    float best_d = std::numeric_limits<float>::infinity();
    const float* f = feats.ptr<float>(j);
    for (int c = 0; c < k; ++c) {
      const float* m = centers.ptr<float>(c);
      const float d = (f[0] - m[0]) * (f[0] - m[0]) + (f[1] - m[1]) * (f[1] - m[1]) +
                      (f[2] - m[2]) * (f[2] - m[2]);
      if (d < best_d) {
        best_d = d;
        best = c;
      }
    }
    label[idx[j]] = find(best);
    colours.insert(label[idx[j]]);
  }
  if (colours.size() < 2)
    return {idx};
  std::vector<std::vector<int>> parts = euclideanComponents(pts, label, p);
  std::vector<std::vector<int>> big, small;
  std::size_t in_big = 0;
  for (std::vector<int>& part : parts) {
    if (static_cast<int>(part.size()) >= 3 * p.min_cluster_points) {
      in_big += part.size();
      big.push_back(std::move(part));
    } else {
      small.push_back(std::move(part));
    }
  }
  // Printed texture gives confetti, not parts.
  if (big.size() < 2 || static_cast<double>(in_big) < 0.6 * n)
    return {idx};
  // Small parts join the large part whose centre is nearest.
  std::vector<Eigen::Vector3d> centre(big.size(), Eigen::Vector3d::Zero());
  for (std::size_t a = 0; a < big.size(); ++a) {
    for (int i : big[a])
      centre[a] += pts[i].cast<double>();
    centre[a] /= static_cast<double>(big[a].size());
  }
  for (const std::vector<int>& sp : small) {
    Eigen::Vector3d c = Eigen::Vector3d::Zero();
    for (int i : sp)
      c += pts[i].cast<double>();
    c /= static_cast<double>(sp.size());
    std::size_t best = 0;
    for (std::size_t a = 1; a < big.size(); ++a)
      if ((centre[a] - c).squaredNorm() < (centre[best] - c).squaredNorm())
        best = a;
    big[best].insert(big[best].end(), sp.begin(), sp.end());
  }
  return big;
}

// Parts stacked on one footprint are one object: a lid and its box, the bands of a label, a
// box's top and the sides a steep view cut off from it. A part below another (the other's lower
// quartile height over its median) whose footprint lies within the other's (its convex hull on the
// support grown by kStackMargin) joins it, and so do two parts each within the other's footprint.
// Objects standing side by side, behind one another, or on top of a larger one keep apart.
std::vector<std::vector<int>> mergeStacked(std::vector<std::vector<int>> parts,
                                           const std::vector<Eigen::Vector3f>& pts, int width,
                                           const SupportPlane& plane) {
  constexpr double kStackMargin = 0.02, kInside = 0.7;
  constexpr std::size_t kMaxPts = 150;
  const Eigen::Matrix<double, 2, 3> basis = plane.basis();
  const int m = static_cast<int>(parts.size());
  if (m < 2)
    return parts;
  std::vector<std::vector<cv::Point2f>> foot(m), hull(m);
  std::vector<double> h25(m), h50(m);
  for (int a = 0; a < m; ++a) {
    const std::vector<int>& part = parts[a];
    const std::size_t step = std::max<std::size_t>(1, part.size() / kMaxPts);
    std::vector<double> h;
    for (std::size_t k = 0; k < part.size(); k += step) {
      const Eigen::Vector3d q = pts[part[k]].cast<double>();
      const Eigen::Vector2d f = basis * q;
      foot[a].emplace_back(static_cast<float>(f.x()), static_cast<float>(f.y()));
      h.push_back(plane.height(q));
    }
    std::sort(h.begin(), h.end());
    h25[a] = h[h.size() / 4];
    h50[a] = h[h.size() / 2];
    cv::convexHull(foot[a], hull[a]);
  }
  std::vector<int> group(m);
  std::iota(group.begin(), group.end(), 0);
  auto find = [&group](int a) {
    while (group[a] != a)
      a = group[a] = group[group[a]];
    return a;
  };
  // Each hull's bounding box grown by the margin: a point outside it is farther from the hull.
  std::vector<cv::Rect2f> grown(m);
  for (int b = 0; b < m; ++b) {
    cv::Point2f lo(std::numeric_limits<float>::max(), std::numeric_limits<float>::max());
    cv::Point2f hi = -lo;
    for (const cv::Point2f& q : hull[b]) {
      lo = cv::Point2f(std::min(lo.x, q.x), std::min(lo.y, q.y));
      hi = cv::Point2f(std::max(hi.x, q.x), std::max(hi.y, q.y));
    }
    const float g = static_cast<float>(kStackMargin);
    grown[b] = cv::Rect2f(cv::Point2f(lo.x - g, lo.y - g), cv::Point2f(hi.x + g, hi.y + g));
  }
  auto inside = [&](int a, int b) {  // share of a's footprint within b's grown hull
    if (hull[b].size() < 3 || (grown[a] & grown[b]).empty())
      return 0.0;
    int in = 0;
    for (const cv::Point2f& q : foot[a])
      in += grown[b].contains(q) && cv::pointPolygonTest(hull[b], q, true) > -kStackMargin ? 1 : 0;
    return static_cast<double>(in) / static_cast<double>(foot[a].size());
  };
  // In an organized cloud, one part hidden behind another also lies within its footprint and
  // below it; their shared image border tells them apart: a lid meets its box at one depth, an
  // object in front meets what it hides nearer by kOcclusion. Walking up the image from each
  // point of the lower part to the first point of the upper part (within kLook px) gives the
  // depth step at the border; its median decides.
  constexpr double kOcclusion = 0.03;
  constexpr int kLook = 15;
  std::vector<int> part_of;
  if (width > 0) {
    part_of.assign(pts.size(), -1);
    for (int a = 0; a < m; ++a)
      for (int i : parts[a])
        part_of[i] = a;
  }
  auto occludes = [&](int lower, int upper) {
    if (part_of.empty())
      return false;
    std::vector<double> step;
    for (int i : parts[lower]) {
      for (int k = 1; k <= kLook && i - k * width >= 0; ++k) {
        const int j = i - k * width;
        if (part_of[j] == upper) {
          step.push_back(pts[j].norm() - pts[i].norm());
          break;
        }
        if (part_of[j] == lower)
          break;
      }
    }
    if (step.size() < 5)
      return false;
    std::nth_element(step.begin(), step.begin() + step.size() / 2, step.end());
    return step[step.size() / 2] > kOcclusion;
  };
  // The upper part must cover the lower one (a lid over its box, a top over the sides): a part
  // standing on a larger one (a box on a box) is an object of its own.
  for (int a = 0; a < m; ++a)
    for (int b = 0; b < m; ++b) {
      if (a == b || find(a) == find(b))
        continue;
      const bool a_below = h25[b] > h50[a];
      const double a_in_b = inside(a, b);
      // Bands of one label share one footprint, each within the other's.
      const bool bands = a_in_b >= kInside && inside(b, a) >= kInside;
      if (((a_below && a_in_b >= kInside) || bands) && !occludes(a, b) && !occludes(b, a))
        group[find(a)] = find(b);
    }
  std::map<int, std::vector<int>> merged;
  for (int a = 0; a < m; ++a) {
    std::vector<int>& dst = merged[find(a)];
    dst.insert(dst.end(), parts[a].begin(), parts[a].end());
  }
  std::vector<std::vector<int>> out;
  for (auto& [r, v] : merged)
    out.push_back(std::move(v));
  return out;
}

}  // namespace

// White balance of a frame (white patch): the brightest near-neutral pixels, chroma
// (max - min) / max below kNeutral, are taken as white. The top kBrightShare of the frame by
// brightness among them, or the brightest third of them when fewer, and at least kMinShare of
// the frame. A camera's colour cast on a white label or a wall (a few percent of chroma) goes;
// a tinted surface (a blue-grey carpet, a wooden table: chroma 0.25-0.5) is not white, and a
// frame without white keeps its colours rather than taking its mean as grey. Each gain is
// bounded by [1 / max_gain, max_gain].
ColorCloud whiteBalanced(const ColorCloud& c, double max_gain) {
  constexpr double kNeutral = 0.15, kBrightShare = 0.03, kMinShare = 0.005;
  ColorCloud out = c;
  if (c.rgb.empty())
    return out;
  std::vector<std::pair<int, int>> neutral;  // brightness, index
  for (std::size_t i = 0; i < c.rgb.size(); ++i) {
    const auto& q = c.rgb[i];
    const int mx = std::max({q[0], q[1], q[2]}), mn = std::min({q[0], q[1], q[2]});
    if (mx > 40 && mx < 250 && (mx - mn) < kNeutral * mx)
      neutral.emplace_back(q[0] + q[1] + q[2], static_cast<int>(i));
  }
  const std::size_t take = std::min(static_cast<std::size_t>(kBrightShare * c.rgb.size()),
                                    std::max<std::size_t>(neutral.size() / 3, 1));
  if (take < std::max(50.0, kMinShare * c.rgb.size()))
    return out;
  std::nth_element(neutral.begin(), neutral.begin() + take, neutral.end(),
                   [](const auto& a, const auto& b) { return a.first > b.first; });
  Eigen::Vector3d ref = Eigen::Vector3d::Zero();
  for (std::size_t k = 0; k < take; ++k) {
    const auto& q = c.rgb[neutral[k].second];
    ref += Eigen::Vector3d(q[0], q[1], q[2]);
  }
  ref /= static_cast<double>(take);
  if (ref.minCoeff() <= 0.0)
    return out;
  const double grey = ref.mean();
  std::array<float, 3> gain{};
  for (int k = 0; k < 3; ++k)
    gain[k] = static_cast<float>(std::clamp(grey / ref[k], 1.0 / max_gain, max_gain));
  for (auto& q : out.rgb)
    for (int k = 0; k < 3; ++k)
      q[k] = static_cast<std::uint8_t>(std::min(255.0f, q[k] * gain[k] + 0.5f));
  return out;
}

namespace {

// Chromaticity-and-brightness bin of a colour for the support's colour model.
int colorBin(const std::array<std::uint8_t, 3>& c) {
  constexpr int kChroma = 20, kValue = 6;
  const double sum = c[0] + c[1] + c[2] + 1.0;
  const int r = std::min(kChroma - 1, static_cast<int>(kChroma * c[0] / sum));
  const int g = std::min(kChroma - 1, static_cast<int>(kChroma * c[1] / sum));
  const int v = std::min(kValue - 1, static_cast<int>(kValue * sum / (3.0 * 256.0)));
  return (r * kChroma + g) * kValue + v;
}

// A stereo depth image smears objects' edges over the support around them, and the smear joins
// touching objects. Such low points coloured like the support (more likely under its colour
// histogram than under the candidates') are the support, not an object.
void dropSupportColoured(const ColorCloud& cloud, const std::vector<Eigen::Vector3f>& pts,
                         const SupportPlane& support, const std::vector<std::uint8_t>& on_support,
                         const SegmentationParams& p, std::vector<int>* label) {
  constexpr int kBins = 20 * 20 * 6;
  std::vector<double> hs(kBins, 0.0), ho(kBins, 0.0);
  double ns = 0.0, no = 0.0;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    if (on_support[i]) {
      hs[colorBin(cloud.rgb[i])] += 1.0;
      ns += 1.0;
    } else if ((*label)[i] >= 0) {
      ho[colorBin(cloud.rgb[i])] += 1.0;
      no += 1.0;
    }
  }
  if (ns < 100.0 || no < 1.0)
    return;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    if ((*label)[i] < 0)
      continue;
    const int b = colorBin(cloud.rgb[i]);
    if (hs[b] / ns > ho[b] / no &&
        support.height(pts[i].cast<double>()) < p.support_color_max_height_m)
      (*label)[i] = -1;
  }
}

// An object standing on another one starts at the other's top: a segment whose footprint lies
// within another's (convex hull grown by kMargin) and whose low points (10th percentile) are at
// or above the other's high points (90th, less kMargin) gets the other's top (95th) as its base.
void standOnOthers(const std::vector<Eigen::Vector3f>& pts, const SupportPlane& plane,
                   std::vector<Segment>* segments) {
  constexpr double kMargin = 0.01, kInside = 0.7;
  constexpr std::size_t kMaxPts = 150;
  const Eigen::Matrix<double, 2, 3> basis = plane.basis();
  const std::size_t m = segments->size();
  std::vector<std::vector<cv::Point2f>> foot(m), hull(m);
  std::vector<double> h10(m), h90(m), h95(m);
  for (std::size_t a = 0; a < m; ++a) {
    const std::vector<int>& idx = (*segments)[a].indices;
    std::vector<double> h;
    h.reserve(idx.size());
    for (int i : idx)
      h.push_back(plane.height(pts[i].cast<double>()));
    const std::size_t step = std::max<std::size_t>(1, idx.size() / kMaxPts);
    for (std::size_t k = 0; k < idx.size(); k += step) {
      const Eigen::Vector3d q = pts[idx[k]].cast<double>();
      const Eigen::Vector2d f = basis * q;
      foot[a].emplace_back(static_cast<float>(f.x()), static_cast<float>(f.y()));
    }
    cv::convexHull(foot[a], hull[a]);
    std::sort(h.begin(), h.end());
    h10[a] = h[h.size() / 10];
    h90[a] = h[h.size() * 9 / 10];
    h95[a] = h[h.size() * 95 / 100];
  }
  for (std::size_t a = 0; a < m; ++a)
    for (std::size_t b = 0; b < m; ++b) {
      if (a == b || hull[b].size() < 3 || h10[a] < h90[b] - kMargin)
        continue;
      int in = 0;
      for (const cv::Point2f& q : foot[a])
        in += cv::pointPolygonTest(hull[b], q, true) > -kMargin ? 1 : 0;
      if (in >= kInside * static_cast<double>(foot[a].size()))
        (*segments)[a].base_height_m = std::max((*segments)[a].base_height_m, h95[b]);
    }
}

}  // namespace

namespace {

// Supervoxels over the candidate points (label >= 0), joined by LCCP across convex edges (Stein
// et al., "Object partitioning using local convexity", CVPR 2014): one part per object.
std::vector<std::vector<int>> lccpComponents(const ColorCloud& cloud,
                                             const std::vector<Eigen::Vector3f>& pts,
                                             const std::vector<int>& label,
                                             const SegmentationParams& p) {
  using Point = pcl::PointXYZRGBA;
  pcl::PointCloud<Point>::Ptr in(new pcl::PointCloud<Point>);
  std::vector<int> index;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    if (label[i] < 0 || !pts[i].allFinite())
      continue;
    Point q;
    q.x = pts[i].x();
    q.y = pts[i].y();
    q.z = pts[i].z();
    q.r = cloud.rgb[i][0];
    q.g = cloud.rgb[i][1];
    q.b = cloud.rgb[i][2];
    q.a = 255;
    in->push_back(q);
    index.push_back(static_cast<int>(i));
  }
  if (static_cast<int>(in->size()) < p.min_cluster_points)
    return {};
  pcl::SupervoxelClustering<Point> super(static_cast<float>(p.lccp_voxel_m),
                                         static_cast<float>(p.lccp_seed_m));
  super.setUseSingleCameraTransform(false);
  super.setInputCloud(in);
  super.setColorImportance(0.5f);
  super.setSpatialImportance(1.0f);
  super.setNormalImportance(4.0f);
  std::map<std::uint32_t, pcl::Supervoxel<Point>::Ptr> voxels;
  super.extract(voxels);
  if (voxels.empty())
    return {};
  std::multimap<std::uint32_t, std::uint32_t> adjacency;
  super.getSupervoxelAdjacency(adjacency);
  pcl::LCCPSegmentation<Point> lccp;
  lccp.setConcavityToleranceThreshold(static_cast<float>(p.lccp_concavity_deg));
  lccp.setSanityCheck(true);
  lccp.setSmoothnessCheck(true, static_cast<float>(p.lccp_voxel_m),
                          static_cast<float>(p.lccp_seed_m), 0.1f);
  lccp.setKFactor(0);
  lccp.setInputSupervoxels(voxels, adjacency);
  lccp.setMinSegmentSize(3);
  lccp.segment();
  pcl::PointCloud<pcl::PointXYZL>::Ptr labeled = super.getLabeledCloud();
  lccp.relabelCloud(*labeled);
  std::map<std::uint32_t, std::vector<int>> parts;
  for (std::size_t k = 0; k < labeled->size() && k < index.size(); ++k)
    if ((*labeled)[k].label != 0)
      parts[(*labeled)[k].label].push_back(index[k]);
  std::vector<std::vector<int>> out;
  for (auto& [l, v] : parts)
    out.push_back(std::move(v));
  return out;
}

Segmentation segmentImpl(const ColorCloud& raw, const SegmentationParams& p,
                         const std::optional<Eigen::Vector3d>& up,
                         const std::vector<std::vector<std::uint8_t>>* masks) {
  Segmentation out;
  if (const std::string e = p.validate(); !e.empty()) {
    out.reason = "bad segmentation parameters: " + e;
    return out;
  }
  if (raw.xyz.size() != raw.rgb.size() ||
      (raw.organized() && raw.xyz.size() != static_cast<std::size_t>(raw.width) * raw.height)) {
    out.reason = "malformed cloud: point, colour and image sizes disagree";
    return out;
  }
  const ColorCloud balanced =
      p.white_balance_max_gain > 1.0 ? whiteBalanced(raw, p.white_balance_max_gain) : ColorCloud{};
  const ColorCloud& cloud = p.white_balance_max_gain > 1.0 ? balanced : raw;
  std::vector<Eigen::Vector3f> pts = cloud.xyz;
  if (cloud.organized()) {
    out.filtered_depth_m = filterDepth(cloud, p);
    for (std::size_t i = 0; i < pts.size(); ++i) {
      const float z = out.filtered_depth_m[i];
      pts[i] = std::isfinite(z) ? Eigen::Vector3f(pts[i] * (z / pts[i].z()))
                                : Eigen::Vector3f::Constant(kNaN);
    }
  } else {
    for (Eigen::Vector3f& q : pts)
      if (!(q.allFinite() && q.norm() >= p.min_depth_m && q.norm() <= p.max_depth_m))
        q = Eigen::Vector3f::Constant(kNaN);
  }
  std::size_t valid = 0, raw_valid = 0;
  for (const Eigen::Vector3f& q : pts)
    valid += q.allFinite() ? 1 : 0;
  for (const Eigen::Vector3f& q : cloud.xyz)
    raw_valid += q.allFinite() && q.z() > 0.0f ? 1 : 0;
  const std::size_t total = std::max<std::size_t>(1, cloud.xyz.size());
  if (raw_valid < 200) {
    out.reason = "empty depth: " + std::to_string(raw_valid) + " valid points";
    return out;
  }
  if (cloud.organized() && (valid < total / 20 || valid < 200)) {
    // Isolated returns do not survive the flying-pixel filter: holes, not an empty image.
    out.reason =
        "depth image is mostly holes: " + std::to_string(100.0 * raw_valid / total).substr(0, 4) +
        " % valid, " + std::to_string(valid) + " points left after filtering";
    return out;
  }
  if (valid < 200) {
    out.reason = "empty depth: " + std::to_string(valid) + " valid points in range";
    return out;
  }
  std::optional<Eigen::Vector3d> up_n;
  if (up && up->allFinite() && up->norm() > 1e-6)
    up_n = up->normalized();
  out.planes = findPlanes(pts, cloud.width, cloud.height, p, up_n, valid);
  if (out.planes.empty()) {
    out.reason = "no support plane found";
    return out;
  }
  // Candidate points: off every plane and above at least one of them (in its noise).
  std::vector<int> label(pts.size(), -1);
  std::vector<std::uint8_t> on_support(pts.size(), 0);
  const Eigen::Matrix<double, 2, 3> basis = out.planes[0].basis();
  // The support's hull grown by support_margin_m, rasterised on a 1 cm grid.
  constexpr double kHullCell = 0.01;
  cv::Mat hull_mask;
  Eigen::Vector2d hull_lo = Eigen::Vector2d::Zero();
  if (out.planes[0].hull_m.size() >= 3) {
    Eigen::Vector2d lo = out.planes[0].hull_m.front(), hi = lo;
    for (const Eigen::Vector2d& h : out.planes[0].hull_m) {
      lo = lo.cwiseMin(h);
      hi = hi.cwiseMax(h);
    }
    const int grow = static_cast<int>(std::ceil(p.support_margin_m / kHullCell));
    hull_lo = lo - Eigen::Vector2d::Constant((grow + 1) * kHullCell);
    const int gw = static_cast<int>((hi.x() - hull_lo.x()) / kHullCell) + grow + 3;
    const int gh = static_cast<int>((hi.y() - hull_lo.y()) / kHullCell) + grow + 3;
    hull_mask = cv::Mat::zeros(std::min(gh, 4000), std::min(gw, 4000), CV_8U);
    std::vector<cv::Point> poly;
    for (const Eigen::Vector2d& h : out.planes[0].hull_m)
      poly.emplace_back(static_cast<int>(std::lround((h.x() - hull_lo.x()) / kHullCell)),
                        static_cast<int>(std::lround((h.y() - hull_lo.y()) / kHullCell)));
    cv::fillConvexPoly(hull_mask, poly, cv::Scalar(1));
    if (grow > 0)
      cv::dilate(
          hull_mask, hull_mask,
          cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(2 * grow + 1, 2 * grow + 1)));
  }
  auto inHull = [&](const Eigen::Vector3d& q) {
    if (hull_mask.empty())
      return true;
    const Eigen::Vector2d f = basis * q - hull_lo;
    const int x = static_cast<int>(std::floor(f.x() / kHullCell));
    const int y = static_cast<int>(std::floor(f.y() / kHullCell));
    return x >= 0 && y >= 0 && x < hull_mask.cols && y < hull_mask.rows &&
           hull_mask.at<std::uint8_t>(y, x) != 0;
  };
  const double smooth =
      p.smoothing_radius_px > 0 && cloud.organized() ? 1.0 / (2 * p.smoothing_radius_px + 1) : 1.0;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    if (!pts[i].allFinite())
      continue;
    const Eigen::Vector3d q = pts[i].cast<double>();
    const Eigen::Vector3d ray = q.normalized();
    bool on_plane = false, above = false;
    for (std::size_t k = 0; k < out.planes.size(); ++k) {
      const SupportPlane& pl = out.planes[k];
      const double sig_raw = depthSigma(p, pts[i].z()) * std::fabs(pl.normal.dot(ray));
      const double h = pl.height(q);
      const bool on =
          std::fabs(h) < std::max(p.plane_distance_m, p.plane_noise_sigmas * sig_raw * smooth);
      on_plane = on_plane || on;
      if (k == 0 && on)
        on_support[i] = 1;
      if (k == 0 && h > std::max(p.min_height_m, p.height_noise_sigmas * sig_raw * smooth))
        above = inHull(q);
    }
    if (!on_plane && above)
      label[i] = 0;
  }
  if (cloud.organized() && p.support_color_max_height_m > 0.0)
    dropSupportColoured(cloud, pts, out.planes[0], on_support, p, &label);
  std::vector<std::vector<int>> comps;
  std::vector<int> comp_mask;
  if (masks) {
    // External masks: each mask's candidates, its largest 3D cluster.
    for (std::size_t m = 0; m < masks->size(); ++m) {
      std::vector<int> in_mask(pts.size(), -1);
      for (std::size_t i = 0; i < pts.size(); ++i)
        if (label[i] == 0 && (*masks)[m][i] != 0)
          in_mask[i] = 0;
      std::vector<std::vector<int>> parts = euclideanComponents(pts, in_mask, p);
      std::vector<int> biggest;
      for (std::vector<int>& part : parts)
        if (part.size() > biggest.size())
          biggest = std::move(part);
      comps.push_back(std::move(biggest));
      comp_mask.push_back(static_cast<int>(m));
    }
  } else {
    // Euclidean clusters in 3D (not image connectivity): they bridge the holes a real stereo
    // sensor leaves inside an object.
    std::vector<std::uint8_t> edge;
    if (cloud.organized()) {
      std::vector<float> z(cloud.xyz.size());
      for (std::size_t i = 0; i < z.size(); ++i)
        z[i] = cloud.xyz[i].z();
      edge = occlusionEdges(z, cloud.width, cloud.height, p);
    }
    if (p.lccp) {
      comps = lccpComponents(cloud, pts, label, p);
    } else if (edge.empty()) {
      comps = euclideanComponents(pts, label, p);
    } else {
      std::vector<int> inner(label);
      for (std::size_t i = 0; i < inner.size(); ++i)
        if (edge[i])
          inner[i] = -1;
      comps = euclideanComponents(pts, inner, p);
      std::vector<std::uint8_t> edge_candidate(edge.size(), 0);
      for (std::size_t i = 0; i < edge.size(); ++i)
        edge_candidate[i] = edge[i] && label[i] >= 0;
      reattachEdges(pts, cloud.width, cloud.height, edge_candidate, p, &comps);
    }
  }
  // Split clusters of touching objects by colour.
  if (p.split_by_color && !masks) {
    // Each cluster's parts in its own slot: the order does not depend on the threads.
    std::vector<std::vector<std::vector<int>>> parts(comps.size());
    parallelFor(static_cast<int>(comps.size()), p.threads, [&](int k) {
      if (static_cast<int>(comps[k].size()) < 2 * p.min_cluster_points)
        parts[k].push_back(std::move(comps[k]));
      else
        parts[k] = splitByColor(cloud, pts, comps[k], p);
    });
    std::vector<std::vector<int>> split;
    for (std::vector<std::vector<int>>& c : parts)
      for (std::vector<int>& part : c)
        split.push_back(std::move(part));
    comps = std::move(split);
  }
  {
    std::vector<std::vector<int>> large, rest;
    for (std::vector<int>& c : comps)
      (static_cast<int>(c.size()) >= p.min_cluster_points ? large : rest).push_back(std::move(c));
    comps = mergeStacked(std::move(large), pts, cloud.organized() ? cloud.width : 0, out.planes[0]);
    for (std::vector<int>& c : rest)
      comps.push_back(std::move(c));
  }
  int too_small = 0, too_large = 0, unsupported = 0;
  for (std::size_t ci = 0; ci < comps.size(); ++ci) {
    std::vector<int>& c = comps[ci];
    if (static_cast<int>(c.size()) < p.min_cluster_points) {
      ++too_small;
      continue;
    }
    // Objects stand on the support, planes[0]. Their foot may be hidden (behind another object,
    // or it stands on one): only a cluster reaching below the support is refused.
    const int best = 0;
    {
      std::vector<double> h;
      h.reserve(c.size());
      for (int i : c)
        h.push_back(out.planes[0].height(pts[i].cast<double>()));
      const std::size_t lo = h.size() / 50;
      std::nth_element(h.begin(), h.begin() + lo, h.end());
      if (h[lo] <= -0.02) {
        ++unsupported;
        continue;
      }
    }
    // It must stand clearly out of the (smoothed) height noise of its support: noise blobs on a
    // far floor poke 2.5 to 4 sigma out of it, objects many sigma.
    {
      const SupportPlane& pl = out.planes[best];
      std::vector<double> h;
      h.reserve(c.size());
      double z = 0.0;
      for (int i : c) {
        h.push_back(pl.height(pts[i].cast<double>()));
        z += pts[i].z();
      }
      z /= static_cast<double>(c.size());
      const std::size_t k90 = h.size() * 9 / 10;
      std::nth_element(h.begin(), h.begin() + k90, h.end());
      const Eigen::Vector3d ray = mean_of(pts, c).normalized();
      const double sig =
          depthSigma(p, static_cast<float>(z)) * std::fabs(pl.normal.dot(ray)) * smooth;
      if (h[k90] < std::max(p.min_height_m, 5.0 * sig)) {
        ++too_small;
        continue;
      }
    }
    // Extent across the plane (robust).
    const SupportPlane& pl = out.planes[best];
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    for (int i : c)
      mean += pts[i].cast<double>();
    mean /= static_cast<double>(c.size());
    std::vector<double> r;
    r.reserve(c.size());
    for (int i : c) {
      Eigen::Vector3d d = pts[i].cast<double>() - mean;
      d -= pl.normal * pl.normal.dot(d);
      r.push_back(d.norm());
    }
    std::nth_element(r.begin(), r.begin() + r.size() * 95 / 100, r.end());
    if (2.0 * r[r.size() * 95 / 100] > p.max_object_extent_m) {
      ++too_large;
      continue;
    }
    Segment s;
    s.plane = best;
    s.centroid_m = mean;
    s.color = robustColor(cloud, c);
    s.color_name = colorName(s.color);
    s.color_shares = colorShares(cloud, c);
    {
      std::vector<double> h(c.size());
      for (std::size_t k = 0; k < c.size(); ++k)
        h[k] = pl.height(pts[c[k]].cast<double>());
      std::vector<double> hs(h);
      const std::size_t k98 = hs.size() * 98 / 100;
      std::nth_element(hs.begin(), hs.begin() + k98, hs.end());
      std::vector<int> top;
      for (std::size_t k = 0; k < c.size(); ++k)
        if (h[k] >= 0.75 * hs[k98])
          top.push_back(c[k]);
      s.top_color_shares = colorShares(cloud, top);
    }
    if (cloud.organized()) {
      s.u_min = cloud.width;
      s.v_min = cloud.height;
      for (int i : c) {
        s.u_min = std::min(s.u_min, i % cloud.width);
        s.u_max = std::max(s.u_max, i % cloud.width);
        s.v_min = std::min(s.v_min, i / cloud.width);
        s.v_max = std::max(s.v_max, i / cloud.width);
      }
    }
    s.indices = std::move(c);
    s.source_mask = masks ? comp_mask[ci] : -1;
    out.segments.push_back(std::move(s));
  }
  standOnOthers(pts, out.planes[0], &out.segments);
  if (out.segments.empty())
    out.reason = "no object on the support plane (" + std::to_string(comps.size()) +
                 " clusters: " + std::to_string(too_small) + " too small, " +
                 std::to_string(too_large) + " too large, " + std::to_string(unsupported) +
                 " not standing on a plane)";
  return out;
}

}  // namespace

Segmentation segmentTabletop(const ColorCloud& cloud, const SegmentationParams& p,
                             const std::optional<Eigen::Vector3d>& up) {
  return segmentImpl(cloud, p, up, nullptr);
}

Segmentation segmentWithMasks(const ColorCloud& cloud, const SegmentationParams& p,
                              const std::optional<Eigen::Vector3d>& up,
                              const std::vector<std::vector<std::uint8_t>>& masks) {
  if (!cloud.organized()) {
    Segmentation out;
    out.reason = "masks need an organized cloud";
    return out;
  }
  for (const std::vector<std::uint8_t>& m : masks)
    if (m.size() != cloud.xyz.size()) {
      Segmentation out;
      out.reason = "a mask's size differs from the image's";
      return out;
    }
  Segmentation out = segmentImpl(cloud, p, up, &masks);
  if (out.segments.empty() && out.reason.find("no object") == 0)
    out.reason = "no mask covers an object standing on the support plane (" +
                 std::to_string(masks.size()) + " masks)";
  return out;
}

}  // namespace flyaware::perception
