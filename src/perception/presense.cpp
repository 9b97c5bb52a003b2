#include "flyaware/perception/presense.h"

#include "flyaware/core/parallel_for.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numeric>
#include <opencv2/imgcodecs.hpp>

#include "flyaware/perception/prompt_grounding.h"
#include "yaml_fields.h"

namespace flyaware::perception {

std::string PresenseParams::validate() const {
  if (std::string e = segmentation.validate(); !e.empty())
    return "segmentation." + e;
  if (std::string e = box.validate(); !e.empty())
    return "box." + e;
  if (decimation < 1 || decimation > 4)
    return "decimation must be in [1, 4]";
  if (decimation_min_width < 1)
    return "decimation_min_width must be >= 1";
  if (!(std::isfinite(decimation_max_depth_m) && decimation_max_depth_m > 0.0))
    return "decimation_max_depth_m must be positive";
  if (!(mask_server_below_confidence >= 0.0 && mask_server_below_confidence <= 1.0))
    return "mask_server_below_confidence must be in [0, 1]";
  return {};
}

Result<PresenseParams> loadPresenseParams(const std::string& path) {
  Result<std::string> text = readTextFile(path, "presensing config");
  if (!text)
    return text.error();
  Result<YAML::Node> root = parseYamlMapping(*text, path);
  if (!root)
    return root.error();
  YamlFields f(*root, path);
  PresenseParams p;
  SegmentationParams& s = p.segmentation;
  double v = 0.0;
  auto integer = [&](const std::string& key, int* out) {
    v = *out;
    if (f.number(key, false, &v)) {
      if (v != std::floor(v) || std::fabs(v) > 1e9)
        f.fail(key, "must be an integer of at most 10^9");
      else
        *out = static_cast<int>(v);
    }
  };
  bool split = s.split_by_color;
  f.number("segmentation.depth_sigma_at_1m_m", false, &s.depth_sigma_at_1m_m);
  f.number("segmentation.min_depth_m", false, &s.min_depth_m);
  f.number("segmentation.max_depth_m", false, &s.max_depth_m);
  f.number("segmentation.flying_pixel_jump", false, &s.flying_pixel_jump);
  integer("segmentation.smoothing_radius_px", &s.smoothing_radius_px);
  f.number("segmentation.plane_distance_m", false, &s.plane_distance_m);
  f.number("segmentation.plane_noise_sigmas", false, &s.plane_noise_sigmas);
  integer("segmentation.plane_max_iterations", &s.plane_max_iterations);
  integer("segmentation.max_planes", &s.max_planes);
  integer("segmentation.threads", &s.threads);
  f.number("segmentation.min_plane_fraction", false, &s.min_plane_fraction);
  f.number("segmentation.gravity_eps_deg", false, &s.gravity_eps_deg);
  integer("segmentation.plane_subsample_px", &s.plane_subsample_px);
  f.number("segmentation.min_height_m", false, &s.min_height_m);
  f.number("segmentation.height_noise_sigmas", false, &s.height_noise_sigmas);
  f.number("segmentation.cluster_tolerance_m", false, &s.cluster_tolerance_m);
  integer("segmentation.min_cluster_points", &s.min_cluster_points);
  f.number("segmentation.max_object_extent_m", false, &s.max_object_extent_m);
  bool lccp = s.lccp;
  f.boolean("segmentation.lccp", false, &lccp);
  s.lccp = lccp;
  f.number("segmentation.lccp_voxel_m", false, &s.lccp_voxel_m);
  f.number("segmentation.lccp_seed_m", false, &s.lccp_seed_m);
  f.number("segmentation.lccp_concavity_deg", false, &s.lccp_concavity_deg);
  f.boolean("segmentation.split_by_color", false, &split);
  s.split_by_color = split;
  f.number("segmentation.color_split_min_share", false, &s.color_split_min_share);
  f.number("segmentation.edge_slope_per_px", false, &s.edge_slope_per_px);
  f.number("segmentation.support_cell_m", false, &s.support_cell_m);
  f.number("segmentation.support_margin_m", false, &s.support_margin_m);
  f.number("segmentation.plane_separation_m", false, &s.plane_separation_m);
  f.number("segmentation.support_color_max_height_m", false, &s.support_color_max_height_m);
  f.number("segmentation.white_balance_max_gain", false, &s.white_balance_max_gain);
  integer("decimation", &p.decimation);
  integer("decimation_min_width", &p.decimation_min_width);
  f.number("decimation_max_depth_m", false, &p.decimation_max_depth_m);
  f.number("mask_server_below_confidence", false, &p.mask_server_below_confidence);
  BoxFitParams& b = p.box;
  f.number("box.extent_percentile", false, &b.extent_percentile);
  f.number("box.top_min_fraction", false, &b.top_min_fraction);
  f.number("box.top_eps_deg", false, &b.top_eps_deg);
  f.number("box.shape_distance_m", false, &b.shape_distance_m);
  f.number("box.shape_noise_sigmas", false, &b.shape_noise_sigmas);
  f.number("box.cylinder_max_rectangularity", false, &b.cylinder_max_rectangularity);
  f.number("box.sphere_min_fraction", false, &b.sphere_min_fraction);
  integer("box.max_shape_points", &b.max_shape_points);
  if (!f.ok())
    return makeError(ErrorCode::kInvalidArgument, f.error());
  if (const std::string e = p.validate(); !e.empty())
    return makeError(ErrorCode::kInvalidArgument, path + ": " + e);
  return p;
}

namespace {

// Every n-th pixel of every n-th row of an organized cloud, with its intrinsics.
ColorCloud decimated(const ColorCloud& c, int n) {
  ColorCloud out;
  out.width = (c.width + n - 1) / n;
  out.height = (c.height + n - 1) / n;
  out.intrinsics = c.intrinsics;
  out.intrinsics.fx /= n;
  out.intrinsics.fy /= n;
  out.intrinsics.cx /= n;
  out.intrinsics.cy /= n;
  out.xyz.reserve(static_cast<std::size_t>(out.width) * out.height);
  out.rgb.reserve(out.xyz.capacity());
  for (int v = 0; v < c.height; v += n)
    for (int u = 0; u < c.width; u += n) {
      const std::size_t i = static_cast<std::size_t>(v) * c.width + u;
      out.xyz.push_back(c.xyz[i]);
      out.rgb.push_back(c.rgb[i]);
    }
  return out;
}

std::vector<ObjectMask> decimated(const std::vector<ObjectMask>& masks, int width, int height,
                                  int n) {
  std::vector<ObjectMask> out = masks;
  for (ObjectMask& m : out) {
    std::vector<std::uint8_t> small;
    for (int v = 0; v < height; v += n)
      for (int u = 0; u < width; u += n)
        small.push_back(m.mask[static_cast<std::size_t>(v) * width + u]);
    m.mask = std::move(small);
  }
  return out;
}

Detection detectFull(const ColorCloud& cloud, const std::string& prompt,
                     const PresenseParams& params, const std::optional<Eigen::Vector3d>& up,
                     const std::vector<ObjectMask>* masks);

// Detection on the frame decimated by params.decimation when it is at least
// params.decimation_min_width wide and its median depth is at most decimation_max_depth_m (a
// 640 x 480 frame at 320 x 240: a quarter of the points); the pixel bounds come back in the full
// frame's pixels.
Detection detectImpl(const ColorCloud& cloud, const std::string& prompt,
                     const PresenseParams& params, const std::optional<Eigen::Vector3d>& up,
                     const std::vector<ObjectMask>* masks) {
  const int n = params.decimation;
  if (n <= 1 || !cloud.organized() || cloud.width < params.decimation_min_width ||
      cloud.xyz.size() != static_cast<std::size_t>(cloud.width) * cloud.height ||
      cloud.rgb.size() != cloud.xyz.size())
    return detectFull(cloud, prompt, params, up, masks);
  // A far scene keeps every pixel: its objects are few pixels wide already.
  std::vector<float> z;
  for (std::size_t i = 0; i < cloud.xyz.size(); i += 97)
    if (std::isfinite(cloud.xyz[i].z()) && cloud.xyz[i].z() > 0.0f)
      z.push_back(cloud.xyz[i].z());
  if (z.empty())
    return detectFull(cloud, prompt, params, up, masks);
  std::nth_element(z.begin(), z.begin() + z.size() / 2, z.end());
  if (z[z.size() / 2] > params.decimation_max_depth_m)
    return detectFull(cloud, prompt, params, up, masks);
  const ColorCloud small = decimated(cloud, n);
  std::vector<ObjectMask> small_masks;
  if (masks) {
    for (const ObjectMask& m : *masks)
      if (m.mask.size() != cloud.xyz.size())
        return detectFull(cloud, prompt, params, up, masks);  // it reports the bad mask
    small_masks = decimated(*masks, cloud.width, cloud.height, n);
  }
  // Pixel-counted parameters scale with the decimation.
  PresenseParams q = params;
  SegmentationParams& sp = q.segmentation;
  sp.min_cluster_points = std::max(10, sp.min_cluster_points / (n * n));
  sp.smoothing_radius_px = std::max(1, sp.smoothing_radius_px / n);
  Detection d = detectFull(small, prompt, q, up, masks ? &small_masks : nullptr);
  if (d.found) {
    d.u_min *= n;
    d.v_min *= n;
    d.u_max = std::min(cloud.width - 1, d.u_max * n + n - 1);
    d.v_max = std::min(cloud.height - 1, d.v_max * n + n - 1);
  }
  return d;
}

Detection detectFull(const ColorCloud& cloud, const std::string& prompt,
                     const PresenseParams& params, const std::optional<Eigen::Vector3d>& up,
                     const std::vector<ObjectMask>* masks) {
  Detection d;
  if (const std::string e = params.validate(); !e.empty()) {
    d.reason = "bad parameters: " + e;
    return d;
  }
  Segmentation seg;
  if (masks) {
    std::vector<std::vector<std::uint8_t>> m;
    for (const ObjectMask& om : *masks)
      m.push_back(om.mask);
    seg = segmentWithMasks(cloud, params.segmentation, up, m);
  } else {
    seg = segmentTabletop(cloud, params.segmentation, up);
  }
  if (seg.segments.empty()) {
    d.reason = seg.reason;
    return d;
  }
  // Fit every candidate: grounding needs their shapes and sizes.
  std::vector<BoxFit> fits;
  std::vector<GroundingCandidate> cands;
  std::vector<int> seg_index;
  const int n_seg = static_cast<int>(seg.segments.size());
  std::vector<std::optional<Result<BoxFit>>> fitted(n_seg);
  parallelFor(n_seg, params.segmentation.threads, [&](int k) {
    fitted[k].emplace(fitBox(cloud, seg, k, params.box, params.segmentation));
  });
  for (int k = 0; k < n_seg; ++k) {
    const Result<BoxFit>& fit = *fitted[k];
    if (!fit)
      continue;
    GroundingCandidate c;
    c.color_name = seg.segments[k].color_name;
    c.shape = fit->shape;
    c.size_m = fit->box.size_m;
    c.center_m = fit->box.center_m;
    c.points = fit->points;
    c.color_shares = seg.segments[k].color_shares;
    c.top_color_shares = seg.segments[k].top_color_shares;
    c.handle_share = fit->scores.handle;
    c.open_share = fit->scores.open;
    cands.push_back(c);
    fits.push_back(*fit);
    seg_index.push_back(k);
  }
  d.candidates = static_cast<int>(cands.size());
  if (cands.empty()) {
    d.reason = "no candidate gave a valid box";
    return d;
  }
  Grounding g;
  if (masks) {
    // The mask server grounded the prompt: its scores rank the candidates.
    std::vector<double> score;
    for (int k : seg_index)
      score.push_back((*masks)[seg.segments[k].source_mask].score);
    const double total = std::accumulate(score.begin(), score.end(), 0.0);
    g.ranking.resize(score.size());
    std::iota(g.ranking.begin(), g.ranking.end(), 0);
    std::stable_sort(g.ranking.begin(), g.ranking.end(),
                     [&](int a, int b) { return score[a] > score[b]; });
    if (total > 0.0) {
      for (double x : score)
        g.probability.push_back(x / total);
      g.best = g.ranking.front();
      g.confidence = score[g.best];
    } else {
      g.reason = "the mask server scored every mask 0";
    }
  } else {
    g = groundPrompt(parsePrompt(prompt), cands);
  }
  for (int i : g.ranking) {
    CandidateSummary c;
    c.label = candidateLabel(cands[i]);
    c.center_m = cands[i].center_m;
    c.size_m = cands[i].size_m;
    c.probability = g.probability.empty() ? 0.0 : g.probability[i];
    c.points = fits[i].points;
    c.color_shares = cands[i].color_shares;
    d.all.push_back(c);
  }
  if (g.best < 0) {
    d.reason = g.reason;
    return d;
  }
  const Segment& s = seg.segments[seg_index[g.best]];
  d.found = true;
  d.fit = fits[g.best];
  d.label = candidateLabel(cands[g.best]);
  d.color_name = s.color_name;
  d.confidence = g.confidence;
  d.plane = seg.planes[s.plane];
  d.u_min = s.u_min;
  d.v_min = s.v_min;
  d.u_max = s.u_max;
  d.v_max = s.v_max;
  for (std::size_t r = 1; r < g.ranking.size(); ++r) {
    const int i = g.ranking[r];
    if (g.probability[i] < 0.1 * g.confidence)
      break;
    d.alternatives.push_back(candidateLabel(cands[i]));
    d.alternative_confidences.push_back(g.probability[i]);
  }
  if (masks) {
    const ObjectMask& om = (*masks)[s.source_mask];
    if (!om.label.empty())
      d.label = om.label + " (" + d.label + ")";
  }
  return d;
}

}  // namespace

Detection detectObject(const ColorCloud& cloud, const std::string& prompt,
                       const PresenseParams& params, const std::optional<Eigen::Vector3d>& up) {
  return detectImpl(cloud, prompt, params, up, nullptr);
}

Detection detectObjectWithMasks(const ColorCloud& cloud, const std::string& prompt,
                                const PresenseParams& params,
                                const std::optional<Eigen::Vector3d>& up,
                                const std::vector<ObjectMask>& masks) {
  if (masks.empty()) {
    Detection d;
    d.reason = "the mask server found nothing for the prompt";
    return d;
  }
  return detectImpl(cloud, prompt, params, up, &masks);
}

RgbImage cropRgb(const ColorCloud& cloud, const Detection& d, int margin) {
  RgbImage out;
  if (!cloud.organized() || !d.found || d.u_max < d.u_min)
    return out;
  const int u0 = std::max(0, d.u_min - margin), v0 = std::max(0, d.v_min - margin);
  const int u1 = std::min(cloud.width - 1, d.u_max + margin);
  const int v1 = std::min(cloud.height - 1, d.v_max + margin);
  out.width = u1 - u0 + 1;
  out.height = v1 - v0 + 1;
  out.rgb.reserve(3 * out.width * out.height);
  for (int v = v0; v <= v1; ++v)
    for (int u = u0; u <= u1; ++u) {
      const auto& c = cloud.rgb[static_cast<std::size_t>(v) * cloud.width + u];
      out.rgb.insert(out.rgb.end(), c.begin(), c.end());
    }
  return out;
}

std::vector<std::uint8_t> encodePng(const RgbImage& img) {
  if (img.width <= 0 || img.height <= 0 ||
      img.rgb.size() != 3 * static_cast<std::size_t>(img.width) * img.height)
    return {};
  cv::Mat bgr(img.height, img.width, CV_8UC3);
  for (int v = 0; v < img.height; ++v)
    for (int u = 0; u < img.width; ++u) {
      const std::uint8_t* c = &img.rgb[3 * (static_cast<std::size_t>(v) * img.width + u)];
      bgr.at<cv::Vec3b>(v, u) = cv::Vec3b(c[2], c[1], c[0]);
    }
  std::vector<std::uint8_t> png;
  cv::imencode(".png", bgr, png);
  return png;
}

ObjectEstimateData presense(const ColorCloud& cloud, const std::string& prompt,
                            const PresenseParams& params, const PriorSource& prior,
                            const std::optional<Eigen::Vector3d>& up,
                            const std::vector<ObjectMask>* masks) {
  const auto t0 = std::chrono::steady_clock::now();
  ObjectEstimateData out;
  out.detection = masks ? detectObjectWithMasks(cloud, prompt, params, up, *masks)
                        : detectObject(cloud, prompt, params, up);
  if (out.detection.found) {
    PriorQuery q;
    q.description = prompt;
    q.shape = out.detection.fit.shape;
    q.size_m = out.detection.fit.box.size_m;
    q.crop = cropRgb(cloud, out.detection);
    q.crop_png = encodePng(q.crop);
    out.prior = prior(q);
    // The knowledge base's cylinder factors take the axis along h; a lying one's is along l.
    if (out.detection.fit.lying && out.prior.backend == "knowledge_base") {
      const Eigen::Vector3d& l = q.size_m;
      Result<ShapeFactors> f =
          analyticShapeFactors(ShapeClass::kCylinder, Eigen::Vector3d(l.y(), l.z(), l.x()));
      if (f)
        out.prior.alpha = Eigen::Vector3d(f->alpha.z(), f->alpha.x(), f->alpha.y());
    }
    Result<ObjectPrior> eq3 = objectPrior(q.size_m, out.prior.density_kg_m3, out.prior.beta,
                                          out.prior.alpha);  // Eq. (3)
    if (!eq3) {
      out.detection.found = false;
      out.detection.reason =
          "Eq. (3) refused the prior (" + out.prior.rationale + "): " + eq3.error().message;
    } else {
      out.mass_properties = *eq3;
      out.mass_stddev_kg = priorMassStddevKg(out.prior, out.mass_properties.volume_m3);
    }
  }
  out.latency_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

RgbImage colorImage(const ColorCloud& cloud) {
  RgbImage img{cloud.width, cloud.height, {}};
  img.rgb.reserve(3 * cloud.rgb.size());
  for (const auto& px : cloud.rgb)
    img.rgb.insert(img.rgb.end(), px.begin(), px.end());
  return img;
}

ObjectEstimateData presense(const ColorCloud& cloud, const std::string& prompt,
                            const PresenseParams& params, const PriorSource& prior,
                            const std::optional<Eigen::Vector3d>& up,
                            const MaskSource& mask_server) {
  const auto t0 = std::chrono::steady_clock::now();
  ObjectEstimateData out = presense(cloud, prompt, params, prior, up);
  const bool sure =
      out.detection.found && out.detection.confidence >= params.mask_server_below_confidence;
  if (sure || !mask_server || !cloud.organized())
    return out;
  Result<std::vector<ObjectMask>> masks = mask_server(colorImage(cloud), prompt);
  if (!masks) {
    out.mask_server_error = masks.error().message;
  } else {
    ObjectEstimateData m = presense(cloud, prompt, params, prior, up, &*masks);
    if (m.detection.found) {
      out = std::move(m);
      out.answered_by = "mask_server";
    } else {
      out.mask_server_error = m.detection.reason;
    }
  }
  out.latency_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

ObjectEstimateData presense(const ColorCloud& cloud, const std::string& prompt,
                            const PresenseParams& params, const PhysicalPriorEstimator& estimator,
                            const std::optional<Eigen::Vector3d>& up) {
  return presense(
      cloud, prompt, params, [&](const PriorQuery& q) { return estimator.estimate(q); }, up);
}

}  // namespace flyaware::perception
