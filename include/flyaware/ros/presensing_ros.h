// ROS side of the presensing node: its parameters, the prior service called with a deadline,
// and the mask server's client from its parameters.
#pragma once

#include <ros/node_handle.h>

#include <optional>
#include <string>

#include "flyaware/EstimatePhysicalPrior.h"
#include "flyaware/core/deadline_call.h"
#include "flyaware/core/result.h"
#include "flyaware/perception/mask_client.h"
#include "flyaware/perception/physical_prior.h"

namespace flyaware {

/// The presensing node's own parameters (the algorithm's are in ~config_file).
struct PresensingRosParams {
  std::string world_frame = "world";
  std::string prior_service = "estimate_physical_prior";
  double prior_timeout_s = 5.0;    ///< wall time the prior service has to answer
  double depth_scale = 0.001;      ///< m per depth count, in (0, 1)
  double max_pair_skew_s = 0.02;   ///< colour and depth stamps at most this far apart
  double tf_timeout_s = 1.0;       ///< wall time tf has to give world <- camera at a frame's stamp
  std::string prompt;              ///< answered once at start-up when set
  bool wait_for_new_frame = true;  ///< a request waits for a frame stamped after it
  double frame_timeout_s = 2.0;
  bool release_camera_when_idle = false;  ///< unsubscribe the camera between requests
};
/// Throws ConfigError naming the parameter.
PresensingRosParams loadPresensingRosParams(const ros::NodeHandle& pnh);

/// The client of ~mask_server_url (with ~mask_server_timeout_s); none when the URL is unset.
/// Throws ConfigError naming the parameter when the URL is bad.
std::optional<perception::MaskClient> loadMaskClientFromRos(const ros::NodeHandle& pnh);

/// The prior service (EstimatePhysicalPrior) called with a deadline of wall time: a call still
/// running then is left to finish on its own thread, so a hung server cannot hold pre-sensing.
class PriorServiceClient {
 public:
  PriorServiceClient(std::string service, double timeout_s)
      : service_(std::move(service)), timeout_s_(timeout_s) {}

  /// None when the service is not advertised (or named ""); else its prior, or the error: no answer
  /// within the deadline, the call failed, or the server said it failed.
  std::optional<Result<perception::PhysicalPrior>> query(const perception::PriorQuery& q);
  const std::string& service() const { return service_; }

 private:
  std::string service_;
  double timeout_s_;
  DeadlineCalls<std::optional<EstimatePhysicalPrior>> calls_;
};

}  // namespace flyaware
