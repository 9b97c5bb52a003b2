// The classical default segmentation backend of pre-sensing (paper Sec. III-A-1): support planes
// by RANSAC (constrained by gravity when it is known), flying-pixel and depth-edge filtering,
// clustering of what stands on a plane, and touching objects split by colour.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "flyaware/perception/point_cloud.h"

namespace flyaware::perception {

/// Tuning of the tabletop segmentation; defaults suit a D435-class sensor at 0.3 to 3 m.
struct SegmentationParams {
  double depth_sigma_at_1m_m = 0.0025;  ///< sensor noise sigma(z) = s z^2 [m at 1 m]
  double min_depth_m = 0.2;             ///< nearer returns are ignored [m]
  double max_depth_m = 4.0;             ///< farther returns are ignored [m]
  double flying_pixel_jump = 0.03;      ///< a pixel between a nearer and a farther neighbour,
                                        ///< both this fraction of z away, is a flying pixel [-]
  /// A depth slope steeper than this share of z per pixel is an occlusion edge (0: off) [-]
  double edge_slope_per_px = 0.02;
  int smoothing_radius_px = 2;        ///< edge-aware mean filter of the depth (0 = off) [px]
  double plane_distance_m = 0.012;    ///< RANSAC inlier distance, at least [m]
  double plane_noise_sigmas = 3.0;    ///< ... and this many sigma(z) in the refinement [-]
  int plane_max_iterations = 300;     ///< RANSAC iterations per plane
  int max_planes = 3;                 ///< horizontal planes extracted (table, floor, shelf)
  double min_plane_fraction = 0.05;   ///< a plane holds at least this share of valid points [-]
  double gravity_eps_deg = 15.0;      ///< plane normal within this of gravity, when known [deg]
  int plane_subsample_px = 3;         ///< RANSAC on every n-th row and column [px]
  double min_height_m = 0.008;        ///< objects start this far above their plane, at least [m]
  double height_noise_sigmas = 2.5;   ///< ... and this many (smoothed) height sigmas [-]
  double cluster_tolerance_m = 0.02;  ///< neighbour distance within one object [m]
  int min_cluster_points = 40;        ///< smaller clusters are noise [points]
  double max_object_extent_m = 0.6;   ///< larger clusters are furniture, not objects [m]
  /// Supervoxels + LCCP (locally convex connected patches, pcl::LCCPSegmentation) instead of
  /// Euclidean clusters [-]
  bool lccp = false;
  double lccp_voxel_m = 0.008;       ///< supervoxel voxel resolution [m]
  double lccp_seed_m = 0.03;         ///< supervoxel seed resolution [m]
  double lccp_concavity_deg = 10.0;  ///< a concave edge up to this joins patches [deg]
  bool split_by_color = true;        ///< split a cluster of two distinct colours [-]
  int threads = 2;  ///< threads for the per-cluster work: colour split, box fits [-]
  double color_split_min_share = 0.2;  ///< each colour holds at least this share [-]
  double support_cell_m = 0.02;        ///< grid cell of a plane's connected inlier region [m]
  double support_margin_m = 0.03;    ///< objects stand within the support's hull grown by this [m]
  double plane_separation_m = 0.04;  ///< a further plane clears the support's region by this [m]
  /// Points lower than this, coloured like the support, are the support's depth smear (0: off) [m]
  double support_color_max_height_m = 0.06;
  /// White balance of the colours (bright neutral pixels as white), each channel's gain within
  /// [1/g, g] (1: off) [-]
  double white_balance_max_gain = 1.5;
  /// Empty when valid, else the offending key.
  std::string validate() const;
};

/// A support plane n.p + d = 0 in the camera frame, n pointing up (against gravity, or towards
/// the camera when gravity is unknown), with the extent of its largest connected inlier region.
struct SupportPlane {
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
  double offset = 0.0;  ///< d [m]
  int inliers = 0;      ///< points of the full cloud on it
  /// Convex hull of the largest connected inlier region, in basis() coordinates [m] (empty:
  /// unbounded).
  std::vector<Eigen::Vector2d> hull_m;
  double span_m = 0.0;  ///< diagonal of that region's minimum-area rectangle [m]
  /// Signed height of p above the plane [m].
  double height(const Eigen::Vector3d& p) const { return normal.dot(p) + offset; }
  /// Rows e1 = normal.unitOrthogonal() and e2 = normal x e1: basis * p are the coordinates of
  /// p's foot on the plane [m].
  Eigen::Matrix<double, 2, 3> basis() const;
};

/// One object candidate.
struct Segment {
  std::vector<int> indices;  ///< into the cloud
  int plane = -1;            ///< index of its support plane
  HsvColor color;            ///< robust mean colour
  std::string color_name;
  Eigen::Vector3d centroid_m = Eigen::Vector3d::Zero();
  int u_min = 0, v_min = 0, u_max = -1, v_max = -1;  ///< pixel bounds (organized clouds)
  int source_mask = -1;  ///< the external mask it came from (-1: classical clustering)
  /// Height above the support where it starts: 0 on the support, the top of the object it
  /// stands on otherwise [m].
  double base_height_m = 0.0;
  /// Share of its points per colour name (colorName), largest first.
  std::vector<std::pair<std::string, double>> color_shares;
  /// The same for its top part (points above 3/4 of its height): a lid, a cap.
  std::vector<std::pair<std::string, double>> top_color_shares;
};

/// Share of the points per colour name, largest first.
std::vector<std::pair<std::string, double>> colorShares(const ColorCloud& cloud,
                                                        const std::vector<int>& indices);

/// The segmentation of one frame. No segments means nothing was found; `reason` says why.
struct Segmentation {
  /// planes[0] is the support the objects stand on: the nearest to the camera of the horizontal
  /// planes whose connected region is larger than any object. The others (a floor below, a table
  /// behind) only bound it.
  std::vector<SupportPlane> planes;
  std::vector<Segment> segments;
  std::string reason;
  /// The depth after filtering and smoothing (organized clouds; same layout; NaN = dropped).
  std::vector<float> filtered_depth_m;
};

/// Segments the objects standing on the planes of a cloud. up_camera: the unit "up" direction
/// (against gravity) in the camera frame when known.
Segmentation segmentTabletop(const ColorCloud& cloud, const SegmentationParams& params,
                             const std::optional<Eigen::Vector3d>& up_camera = std::nullopt);

/// The same with the objects given by image masks (an external segmentation backend, e.g. a
/// Grounded-SAM server): the support planes as above, then each mask's points off and above
/// them (its largest 3D cluster, dropping mask bleed) is one segment, with `source_mask` set.
/// Masks are width x height of an organized cloud, non-zero = object.
Segmentation segmentWithMasks(const ColorCloud& cloud, const SegmentationParams& params,
                              const std::optional<Eigen::Vector3d>& up_camera,
                              const std::vector<std::vector<std::uint8_t>>& masks);

/// The frame white-balanced on its brightest near-neutral pixels (a white label, a wall), each
/// channel's gain within [1 / max_gain, max_gain]; unchanged when it shows too little white.
ColorCloud whiteBalanced(const ColorCloud& cloud, double max_gain);

/// The robust colour of a set of points: circular-mean hue of the saturated points, median
/// saturation and value.
HsvColor robustColor(const ColorCloud& cloud, const std::vector<int>& indices);

}  // namespace flyaware::perception
