#include "flyaware/sim/presense_views.h"

#include <yaml-cpp/yaml.h>

#include <cmath>

#include "flyaware/config/platform_yaml.h"
#include "flyaware/sim/sim_config_yaml.h"

namespace flyaware::sim {

Result<std::string> objectDescription(const std::string& object) {
  try {
    const YAML::Node root = YAML::LoadFile(packageRoot() + "/sim/models/objects/objects.yaml");
    const YAML::Node o = root["objects"][object];
    if (!o || !o["description"])
      return makeError(ErrorCode::kInvalidArgument, "no description of object '" + object + "'");
    return o["description"].as<std::string>();
  } catch (const YAML::Exception& e) {
    return makeError(ErrorCode::kInvalidArgument, std::string("objects.yaml: ") + e.what());
  }
}

Result<RenderedView> renderObjectView(const ViewSpec& spec) {
  const std::string root = packageRoot();
  Result<LoadedPlatform> platform = loadPlatformFile(root + "/config/platform.yaml");
  if (!platform)
    return platform.error();
  Result<SimConfig> cfg = loadSimConfigFile(root + "/config/sim.yaml");
  if (!cfg)
    return cfg.error();
  SimConfig c = *cfg;
  c.model_file = root + "/sim/models/scene_table.xml";
  c.object = spec.object;
  c.object_yaw_rad = spec.object_yaw_rad;
  c.seed = spec.seed;
  c.noise = spec.noise;
  c.camera.enabled = true;
  Result<std::string> desc = objectDescription(spec.object);
  if (!desc)
    return desc.error();
  // First at the origin, to learn where the camera sits on the vehicle.
  c.initial_position_m = Eigen::Vector3d(0.0, 0.0, 1.0);
  Result<std::unique_ptr<Simulator>> probe = Simulator::create(c, platform->params);
  if (!probe)
    return probe.error();
  Result<RgbdFrame> f0 = (*probe)->renderCamera();
  if (!f0)
    return f0.error();
  ObjectInfo truth;
  bool known = false;
  for (const ObjectInfo& o : (*probe)->objects())
    if (o.name == spec.object) {
      truth = o;
      known = true;
    }
  if (!known)
    return makeError(ErrorCode::kInvalidArgument, "unknown object '" + spec.object + "'");
  const Eigen::Vector3d center =
      c.object_position_m + Eigen::Vector3d(0.0, 0.0, 0.5 * truth.size_m.z());
  const Eigen::Vector3d axis = f0->T_world_optical.linear().col(2);
  const Eigen::Vector3d cam_offset = f0->T_world_optical.translation() - c.initial_position_m;
  probe.value().reset();
  c.initial_position_m = center - spec.distance_m * axis - cam_offset;
  Result<std::unique_ptr<Simulator>> s = Simulator::create(c, platform->params);
  if (!s)
    return s.error();
  Result<RgbdFrame> f = (*s)->renderCamera();
  if (!f)
    return f.error();
  RenderedView v;
  const CameraIntrinsics& k = f->intrinsics;
  Result<perception::ColorCloud> cloud =
      perception::cloudFromRgbd(k.width, k.height, f->rgb, f->depth_mm, 0.001,
                                perception::PinholeIntrinsics{k.fx, k.fy, k.cx, k.cy});
  if (!cloud)
    return cloud.error();
  v.cloud = std::move(cloud).value();
  v.T_world_optical = f->T_world_optical;
  v.up_optical = f->T_world_optical.linear().transpose() * Eigen::Vector3d::UnitZ();
  v.truth = truth;
  v.center_world_m = center;
  v.description = *desc;
  return v;
}

}  // namespace flyaware::sim
