// Tabletop segmentation (paper Sec. III-A-1, classical default backend).
#include "flyaware/perception/segmentation.h"

#include <pcl/ModelCoefficients.h>
#include <pcl/PointIndices.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/sample_consensus/method_types.h>
#include <pcl/sample_consensus/model_types.h>
#include <pcl/segmentation/sac_segmentation.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <opencv2/core.hpp>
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
  if (!positive(max_object_extent_m) || !positive(support_gap_m))
    return "max_object_extent_m and support_gap_m must be positive";
  if (!(color_split_min_share > 0.0 && color_split_min_share < 0.5))
    return "color_split_min_share must be in (0, 0.5)";
  return {};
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

Eigen::Vector3d mean_of(const std::vector<Eigen::Vector3f>& pts, const std::vector<int>& idx) {
  Eigen::Vector3d m = Eigen::Vector3d::Zero();
  for (int i : idx)
    m += pts[i].cast<double>();
  return idx.empty() ? m : Eigen::Vector3d(m / static_cast<double>(idx.size()));
}

// Weighted least-squares plane through the points within k sigma of `plane`; two passes.
SupportPlane refinePlane(const std::vector<Eigen::Vector3f>& pts, const SupportPlane& seed,
                         const SegmentationParams& p) {
  SupportPlane plane = seed;
  std::vector<std::pair<Eigen::Vector3d, double>> in;  // inlier, weight
  for (int pass = 0; pass < 2; ++pass) {
    in.clear();
    double wsum = 0.0;
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    for (const Eigen::Vector3f& pf : pts) {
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

// Robust diagonal of a plane's inlier patch [m] (2nd to 98th percentile in the plane).
double planeSpan(const pcl::PointCloud<pcl::PointXYZ>& sample, const pcl::PointIndices& inl,
                 const SupportPlane& plane) {
  const Eigen::Vector3d e1 = plane.normal.unitOrthogonal(), e2 = plane.normal.cross(e1);
  std::vector<double> a, b;
  a.reserve(inl.indices.size());
  b.reserve(inl.indices.size());
  for (int i : inl.indices) {
    const Eigen::Vector3d q = sample[i].getVector3fMap().cast<double>();
    a.push_back(e1.dot(q));
    b.push_back(e2.dot(q));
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
                                     std::size_t valid_count) {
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
  while (static_cast<int>(planes.size()) < p.max_planes && sample->size() >= 3 &&
         sample->size() >= min_sample) {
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
    plane = refinePlane(pts, plane, p);
    // A support is larger than any object: a small horizontal patch is an object's top face.
    if (static_cast<double>(plane.inliers) >= p.min_plane_fraction * valid_count &&
        planeSpan(*sample, inl, plane) > p.max_object_extent_m)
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

// Two-colour k-means on (s cos h, s sin h, v); labels per point, or empty when one colour.
std::vector<int> colorSplit(const ColorCloud& cloud, const std::vector<int>& idx,
                            const SegmentationParams& p) {
  if (idx.size() < static_cast<std::size_t>(2 * p.min_cluster_points))
    return {};
  cv::Mat feats(static_cast<int>(idx.size()), 3, CV_32F);
  for (std::size_t k = 0; k < idx.size(); ++k) {
    const HsvColor c = rgbToHsv(cloud.rgb[idx[k]]);
    const double a = c.hue_deg * M_PI / 180.0;
    feats.at<float>(static_cast<int>(k), 0) = static_cast<float>(c.saturation * std::cos(a));
    feats.at<float>(static_cast<int>(k), 1) = static_cast<float>(c.saturation * std::sin(a));
    feats.at<float>(static_cast<int>(k), 2) = static_cast<float>(0.5 * c.value);
  }
  cv::Mat labels, centers;
  cv::setRNGSeed(1);
  cv::kmeans(feats, 2, labels,
             cv::TermCriteria(cv::TermCriteria::COUNT + cv::TermCriteria::EPS, 20, 1e-3), 2,
             cv::KMEANS_PP_CENTERS, centers);
  const double dist = cv::norm(centers.row(0) - centers.row(1));
  const int n1 = cv::countNonZero(labels);
  const double share = std::min(n1, labels.rows - n1) / static_cast<double>(labels.rows);
  if (dist < 0.35 || share < p.color_split_min_share)
    return {};
  std::vector<int> out(idx.size());
  for (std::size_t k = 0; k < idx.size(); ++k)
    out[k] = labels.at<int>(static_cast<int>(k));
  // Two colours, not shading of one: distinct hues, or a coloured and a colourless half.
  // Brightness alone (a lit top and a shaded side, black vs grey) never splits.
  std::vector<int> a, b;
  for (std::size_t k = 0; k < idx.size(); ++k)
    (out[k] ? b : a).push_back(idx[k]);
  const HsvColor ca = robustColor(cloud, a), cb = robustColor(cloud, b);
  const bool chroma_a = ca.saturation > 0.35 && ca.value > 0.25;
  const bool chroma_b = cb.saturation > 0.35 && cb.value > 0.25;
  double dh = std::fabs(ca.hue_deg - cb.hue_deg);
  dh = std::min(dh, 360.0 - dh);
  const bool distinct = (chroma_a && chroma_b && dh > 35.0) ||
                        (chroma_a != chroma_b && std::fabs(ca.saturation - cb.saturation) > 0.3);
  if (!distinct)
    return {};
  return out;
}

}  // namespace

namespace {

Segmentation segmentImpl(const ColorCloud& cloud, const SegmentationParams& p,
                         const std::optional<Eigen::Vector3d>& up,
                         const std::vector<std::vector<std::uint8_t>>* masks) {
  Segmentation out;
  if (const std::string e = p.validate(); !e.empty()) {
    out.reason = "bad segmentation parameters: " + e;
    return out;
  }
  if (cloud.xyz.size() != cloud.rgb.size() ||
      (cloud.organized() &&
       cloud.xyz.size() != static_cast<std::size_t>(cloud.width) * cloud.height)) {
    out.reason = "malformed cloud: point, colour and image sizes disagree";
    return out;
  }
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
  const double smooth =
      p.smoothing_radius_px > 0 && cloud.organized() ? 1.0 / (2 * p.smoothing_radius_px + 1) : 1.0;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    if (!pts[i].allFinite())
      continue;
    const Eigen::Vector3d q = pts[i].cast<double>();
    const Eigen::Vector3d ray = q.normalized();
    bool on_plane = false, above = false;
    for (const SupportPlane& pl : out.planes) {
      const double sig_raw = depthSigma(p, pts[i].z()) * std::fabs(pl.normal.dot(ray));
      const double h = pl.height(q);
      if (std::fabs(h) < std::max(p.plane_distance_m, p.plane_noise_sigmas * sig_raw * smooth))
        on_plane = true;
      if (h > std::max(p.min_height_m, p.height_noise_sigmas * sig_raw * smooth))
        above = true;
    }
    if (!on_plane && above)
      label[i] = 0;
  }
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
    comps = euclideanComponents(pts, label, p);
  }
  // Split two-coloured clusters.
  if (p.split_by_color && !masks) {
    std::vector<std::vector<int>> split;
    for (std::vector<int>& c : comps) {
      const std::vector<int> lab = colorSplit(cloud, c, p);
      if (lab.empty()) {
        split.push_back(std::move(c));
        continue;
      }
      std::fill(label.begin(), label.end(), -1);
      for (std::size_t k = 0; k < c.size(); ++k)
        label[c[k]] = lab[k];
      std::vector<std::vector<int>> parts = euclideanComponents(pts, label, p);
      // Two objects side by side give two compact parts; a printed texture gives confetti.
      std::size_t in_big = 0;
      for (const std::vector<int>& part : parts)
        if (part.size() >= static_cast<std::size_t>(p.min_cluster_points))
          in_big += part.size();
      if (static_cast<double>(in_big) < 0.8 * static_cast<double>(c.size())) {
        split.push_back(std::move(c));
        continue;
      }
      // ... and two objects stand apart: a two-tone object has overlapping colour parts.
      if (parts.size() >= 2) {
        std::sort(parts.begin(), parts.end(),
                  [](const auto& x, const auto& y) { return x.size() > y.size(); });
        auto stats = [&](const std::vector<int>& part, Eigen::Vector3d* mean) {
          *mean = Eigen::Vector3d::Zero();
          for (int i : part)
            *mean += pts[i].cast<double>();
          *mean /= static_cast<double>(part.size());
          double r2 = 0.0;
          for (int i : part)
            r2 += (pts[i].cast<double>() - *mean).squaredNorm();
          return std::sqrt(r2 / part.size());
        };
        Eigen::Vector3d m0, m1;
        const double r0 = stats(parts[0], &m0), r1 = stats(parts[1], &m1);
        if ((m0 - m1).norm() < 0.75 * (r0 + r1)) {
          split.push_back(std::move(c));
          continue;
        }
      }
      for (std::vector<int>& part : parts)
        split.push_back(std::move(part));
    }
    comps = std::move(split);
  }
  int too_small = 0, too_large = 0, unsupported = 0;
  for (std::size_t ci = 0; ci < comps.size(); ++ci) {
    std::vector<int>& c = comps[ci];
    if (static_cast<int>(c.size()) < p.min_cluster_points) {
      ++too_small;
      continue;
    }
    // The support: the plane its lowest points rest on.
    int best = -1;
    double best_gap = std::numeric_limits<double>::infinity();
    for (std::size_t k = 0; k < out.planes.size(); ++k) {
      std::vector<double> h;
      h.reserve(c.size());
      for (int i : c)
        h.push_back(out.planes[k].height(pts[i].cast<double>()));
      const std::size_t lo = h.size() / 50;
      std::nth_element(h.begin(), h.begin() + lo, h.end());
      const double z = pts[c[0]].z();
      const double gap = h[lo];
      if (gap > -0.02 && gap < p.support_gap_m + 3.0 * depthSigma(p, static_cast<float>(z)) &&
          gap < best_gap) {
        best_gap = gap;
        best = static_cast<int>(k);
      }
    }
    if (best < 0) {
      ++unsupported;
      continue;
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
