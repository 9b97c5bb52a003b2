// Rendered views of the object set for evaluating pre-sensing against exact ground truth: the
// scenario object on the table, the camera a given distance from it along its 40 deg down axis.
#pragma once

#include <Eigen/Geometry>
#include <string>

#include "flyaware/core/result.h"
#include "flyaware/perception/point_cloud.h"
#include "flyaware/sim/simulator.h"

namespace flyaware::sim {

/// One view to render.
struct ViewSpec {
  std::string object;       ///< from the object set
  double distance_m = 1.0;  ///< camera to the object's centre [m]
  double object_yaw_rad = 0.0;
  std::uint64_t seed = 1;
  bool noise = true;
};

/// A rendered frame and the truth about its object.
struct RenderedView {
  perception::ColorCloud cloud;
  Eigen::Isometry3d T_world_optical = Eigen::Isometry3d::Identity();
  Eigen::Vector3d up_optical = Eigen::Vector3d::UnitZ();  ///< world +z in the optical frame
  ObjectInfo truth;
  Eigen::Vector3d center_world_m = Eigen::Vector3d::Zero();  ///< object box centre
  std::string description;  ///< its plain-words description (objects.yaml)
};

/// Renders one view (scene_table.xml, the vehicle placed in the air, nothing stepped).
Result<RenderedView> renderObjectView(const ViewSpec& spec);

/// The object's description from sim/models/objects/objects.yaml.
Result<std::string> objectDescription(const std::string& object);

}  // namespace flyaware::sim
