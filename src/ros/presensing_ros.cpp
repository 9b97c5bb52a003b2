#include "flyaware/ros/presensing_ros.h"

#include <ros/service.h>

#include "flyaware/ros/params_ros.h"
#include "flyaware/ros/perception_conversions.h"

namespace flyaware {

PresensingRosParams loadPresensingRosParams(const ros::NodeHandle& pnh) {
  PresensingRosParams p;
  pnh.param("world_frame", p.world_frame, p.world_frame);
  pnh.param("prior_service", p.prior_service, p.prior_service);
  p.prior_timeout_s = positiveParam(pnh, "prior_timeout_s", p.prior_timeout_s);
  pnh.param("depth_scale", p.depth_scale, p.depth_scale);
  if (!(p.depth_scale > 0.0 && p.depth_scale < 1.0))
    throw ConfigError("parameter '" + pnh.resolveName("depth_scale") +
                      "' must be in (0, 1) m per count");
  pnh.param("max_pair_skew_s", p.max_pair_skew_s, p.max_pair_skew_s);
  pnh.param("tf_timeout_s", p.tf_timeout_s, p.tf_timeout_s);
  pnh.param("prompt", p.prompt, p.prompt);
  pnh.param("wait_for_new_frame", p.wait_for_new_frame, p.wait_for_new_frame);
  pnh.param("frame_timeout_s", p.frame_timeout_s, p.frame_timeout_s);
  pnh.param("release_camera_when_idle", p.release_camera_when_idle, p.release_camera_when_idle);
  return p;
}

std::optional<perception::MaskClient> loadMaskClientFromRos(const ros::NodeHandle& pnh) {
  perception::MaskServerParams mp;
  pnh.param("mask_server_url", mp.base_url, std::string());
  if (mp.base_url.empty())
    return std::nullopt;
  pnh.param("mask_server_timeout_s", mp.timeout_s, mp.timeout_s);
  Result<perception::MaskClient> c = perception::MaskClient::create(mp);
  if (!c)
    throw ConfigError("parameter '" + pnh.resolveName("mask_server_url") +
                      "': " + c.error().message);
  return std::move(c).value();
}

std::optional<Result<perception::PhysicalPrior>> PriorServiceClient::query(
    const perception::PriorQuery& q) {
  if (service_.empty() || !ros::service::exists(service_, false))
    return std::nullopt;
  EstimatePhysicalPrior srv;
  srv.request = toPriorRequest(q);
  const std::string name = service_;
  const std::optional<std::optional<EstimatePhysicalPrior>> r = calls_.call(
      [name, srv]() mutable {
        return ros::service::call(name, srv) ? std::optional(srv) : std::nullopt;
      },
      timeout_s_);
  if (!r)
    return makeError(ErrorCode::kInvalidArgument,
                     "did not answer within " + std::to_string(timeout_s_) + " s");
  if (*r && (*r)->response.success)
    return fromPriorResponse((*r)->response);
  return makeError(ErrorCode::kInvalidArgument,
                   *r ? (*r)->response.message : std::string("the call failed"));
}

}  // namespace flyaware
