// The 9D box of a segmented object (paper Sec. III-A-2): aligned with gravity (the support
// plane's normal is its z axis), footprint the minimum-area rectangle with robust extents, and a
// shape class (box, cylinder or sphere) from the inlier fractions of sample-consensus fits.
#pragma once

#include <Eigen/Core>
#include <string>

#include "flyaware/core/inertia_model.h"
#include "flyaware/core/result.h"
#include "flyaware/perception/segmentation.h"

namespace flyaware::perception {

/// A box in the camera optical frame.
struct OrientedBox {
  Eigen::Vector3d center_m = Eigen::Vector3d::Zero();
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();  ///< columns: box x, y, z axes
  Eigen::Vector3d size_m = Eigen::Vector3d::Zero();        ///< l >= w along x, y; h along z
};

/// Tuning of the box fit.
struct BoxFitParams {
  double extent_percentile = 0.5;   ///< robust extents: this percentile at each end [%]
  double top_min_fraction = 0.15;   ///< a top face holds this share of the points, at least [-]
  double top_eps_deg = 10.0;        ///< top-face normal within this of the plane normal [deg]
  double shape_distance_m = 0.004;  ///< shape-fit inlier distance, at least [m]
  double shape_noise_sigmas = 2.0;  ///< ... and this many depth sigmas [-]
  double cylinder_max_rectangularity = 0.89;  ///< top silhouette hull/rectangle below: round
  double sphere_min_fraction = 0.7;           ///< sphere inlier share to call it a sphere [-]
  int max_shape_points = 3000;                ///< points used by the shape fits (subsampled) [-]
  std::string validate() const;
};

/// ShapeScores::open at which a standing cylinder's top is open (a cup's, a mug's) [-].
constexpr double kOpenTopShare = 0.3;

/// Inlier fractions of the shape hypotheses, and the top silhouette's rectangularity.
struct ShapeScores {
  double box = 0.0;             ///< two vertical planes (lines in the footprint) [-]
  double cylinder = 0.0;        ///< a vertical cylinder (a circle in the footprint) [-]
  double sphere = 0.0;          ///< a sphere [-]
  double rectangularity = 1.0;  ///< top face: convex-hull area / rectangle area [-]
  double lying_cylinder = 0.0;  ///< a circle across the footprint's long side [-]
  double handle = 0.0;          ///< standing cylinder: share of points on a handle off its side [-]
  /// Standing cylinder: share of its far half's ring points below the rim, the inside of an open
  /// top (a cup) seen from above; 0 for a cap [-]
  double open = 0.0;
};

/// The fitted box, its shape and how it was found.
struct BoxFit {
  OrientedBox box;
  ShapeClass shape = ShapeClass::kBox;
  ShapeScores scores;
  double cylinder_radius_m = 0.0;  ///< of the circle fit (0 when none)
  bool top_face = false;           ///< a flat top was found and used for the footprint
  bool lying = false;  ///< a cylinder lying along the box's x axis (else a cylinder's axis is z)
  int points = 0;
};

/// Fits the box of segment `index` of `seg` (made from `cloud`).
Result<BoxFit> fitBox(const ColorCloud& cloud, const Segmentation& seg, int index,
                      const BoxFitParams& params, const SegmentationParams& seg_params);

}  // namespace flyaware::perception
