// Pre-sensing's messages: images as the perception library's views, the physical-prior
// service's request and response, ObjectEstimate and its rviz markers.
#pragma once

#include <geometry_msgs/Pose.h>
#include <geometry_msgs/Transform.h>
#include <geometry_msgs/TransformStamped.h>
#include <sensor_msgs/Image.h>
#include <visualization_msgs/MarkerArray.h>

#include <Eigen/Geometry>
#include <optional>
#include <string>

#include "flyaware/EstimatePhysicalPrior.h"
#include "flyaware/ObjectEstimate.h"
#include "flyaware/perception/physical_prior.h"
#include "flyaware/perception/point_cloud.h"
#include "flyaware/perception/presense.h"
#include "flyaware/ros/rgbd_frames.h"

namespace flyaware {

/// The image's fields (the data not copied: valid while the message is).
perception::ImageView viewOf(const sensor_msgs::Image& m);

/// The selected RGB-D pair as a cloud; fails, saying why, when a frame or the camera info is
/// missing, the stamps differ by more than max_skew_s, or the images do not match.
Result<perception::ColorCloud> cloudOf(const RgbdFrames::Selection& f, double max_skew_s,
                                       double depth_scale);

Eigen::Isometry3d toIsometry(const geometry_msgs::Transform& t);
Eigen::Isometry3d toIsometry(const geometry_msgs::Pose& p);  ///< the inverse of toPoseMsg
geometry_msgs::Pose toPoseMsg(const Eigen::Isometry3d& T);

/// The service request for a prior query (the crop as rgb8, when there is one).
EstimatePhysicalPrior::Request toPriorRequest(const perception::PriorQuery& q);
/// The prior a successful service response carries.
perception::PhysicalPrior fromPriorResponse(const EstimatePhysicalPrior::Response& r);
/// A prior as the service's response (success unless the backend is "none").
void toPriorResponse(const perception::PhysicalPrior& p, EstimatePhysicalPrior::Response* r);

/// Fills the estimate's detection, box, prior and Eq. (3) fields from the pipeline's result
/// (found, reason and answered_by always; the rest when found).
void fillObjectEstimate(const perception::ObjectEstimateData& r, ObjectEstimate* out);

/// The tf frame `object` of a found estimate (camera frame and stamp in `camera`): under
/// world_frame when T_wc (world <- camera) is known, else under the camera frame.
geometry_msgs::TransformStamped objectTransform(const perception::ObjectEstimateData& r,
                                                const std_msgs::Header& camera,
                                                const std::optional<Eigen::Isometry3d>& T_wc,
                                                const std::string& world_frame);

/// The box (or cylinder, sphere), its CoM and a label "name mass (source)" above it for rviz,
/// after a DELETEALL; only the DELETEALL when nothing was found. In world_frame when T_wc
/// (world <- the estimate's camera frame) is known, so that the box stays where the object was
/// seen while the camera moves on; else in the camera frame.
visualization_msgs::MarkerArray objectMarkers(const ObjectEstimate& e,
                                              const std::optional<Eigen::Isometry3d>& T_wc = {},
                                              const std::string& world_frame = "world");

}  // namespace flyaware
