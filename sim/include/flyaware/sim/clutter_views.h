// Rendered views of cluttered tabletops for the pre-sensing benchmark (flyaware_presense_eval
// --scenes clutter): 4-10 objects on a speckled table over a carpet, touching, stacked, lying,
// mugs with handles, two- and three-colour labels, distractors of the target's colour, under
// varied light, seen from the mission's pre-sensing poses (0.5-3 m, 20-60 deg down) with D435i
// artefacts (depth noise growing with z^2, holes on dark surfaces, flying pixels at edges).
#pragma once

#include <Eigen/Geometry>
#include <cstdint>
#include <string>
#include <vector>

#include "flyaware/core/inertia_model.h"
#include "flyaware/core/result.h"
#include "flyaware/perception/point_cloud.h"

namespace flyaware::sim {

/// One object of a clutter scene and the truth about it.
struct ClutterObject {
  std::string noun;                 ///< box, can, cup, mug, bottle
  std::vector<std::string> colors;  ///< its colour names, main colour first
  ShapeClass shape = ShapeClass::kBox;
  Eigen::Vector3d center_world_m = Eigen::Vector3d::Zero();  ///< of its gravity-aligned box
  Eigen::Vector3d size_m = Eigen::Vector3d::Zero();          ///< l >= w, h (world up)
  double yaw_rad = 0.0;
  bool lying = false;     ///< a cylinder on its side
  bool on_other = false;  ///< stands on another object
  int visible_px = 0;     ///< its pixels in the frame, not hidden by another object
};

/// Pixels of an object in view below which no prompt names it (a tenth of a can at 2 m).
constexpr int kMinVisiblePx = 150;

/// A rendered clutter view.
struct ClutterView {
  std::string scene_type;  ///< touching, stacked, lying, mugs, labels
  perception::ColorCloud cloud;
  Eigen::Isometry3d T_world_optical = Eigen::Isometry3d::Identity();
  Eigen::Vector3d up_optical = Eigen::Vector3d::UnitZ();
  std::vector<ClutterObject> objects;
};

/// The scene types, in the order renderClutterView cycles through them.
const std::vector<std::string>& clutterSceneTypes();

/// Renders the clutter view of `seed` (its scene type is clutterSceneTypes()[seed % 5]).
Result<ClutterView> renderClutterView(std::uint64_t seed);

/// A prompt naming object `target` by its attributes (colours, noun, and when another object
/// shares them a size word, a position in the image, "in front" or "behind", or "next to" a third
/// object), or empty when no such prompt is unambiguous or the object
/// shows fewer than kMinVisiblePx pixels.
std::string clutterPrompt(const ClutterView& view, int target);

}  // namespace flyaware::sim
