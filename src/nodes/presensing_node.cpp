// presensing: stage 1 of the paper (Sec. III-A) on the vehicle. It keeps the latest RGB-D pairs
// from the realsense2_camera topics and, on the ~presense service (or a std_msgs/String on
// ~prompt, or ~prompt at start-up), runs perception::presense on the pair: the object the prompt
// names, its gravity-aligned 9D box (gravity from tf world -> camera frame), its prior from the
// estimate_physical_prior service (the local knowledge base when the service is absent, fails
// or answers an implausible prior) and its mass and MoI by Eq. (3). It publishes ObjectEstimate
// on object_estimate (latched), a MarkerArray (box, label, CoM) on object_markers, and the tf
// frame `object` (under world when tf knows the camera, else under the camera frame). With
// ~mask_server_url set, a Grounded-SAM-style server answers when the classical grounding is
// unsure (confidence below mask_server_below_confidence of presensing.yaml, or nothing found).
#include <geometry_msgs/TransformStamped.h>
#include <ros/ros.h>
#include <std_msgs/String.h>
#include <tf2_ros/static_transform_broadcaster.h>
#include <tf2_ros/transform_listener.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "flyaware/Presense.h"
#include "flyaware/core/deadline_call.h"
#include "flyaware/perception/mask_client.h"
#include "flyaware/ros/log_throttle.h"
#include "flyaware/ros/node_nodelet.h"
#include "flyaware/ros/perception_conversions.h"
#include "flyaware/ros/rgbd_frames.h"
#include "flyaware/ros/tf_wait.h"

namespace flyaware {
namespace {

using perception::PhysicalPrior;
using perception::PriorQuery;

template <typename T>
T loadFile(const ros::NodeHandle& pnh, const std::string& key, const std::string& file,
           Result<T> (*load)(const std::string&)) {
  std::string path = std::string(FLYAWARE_SOURCE_DIR) + "/config/" + file;
  pnh.param(key, path, path);
  Result<T> r = load(path);
  if (!r)
    throw ConfigError("parameter '" + pnh.resolveName(key) + "': " + r.error().message);
  return std::move(r).value();
}

class PresensingNode {
 public:
  PresensingNode(ros::NodeHandle& nh, ros::NodeHandle& pnh)
      : nh_(nh),
        params_(loadFile(pnh, "config_file", "presensing.yaml", &perception::loadPresenseParams)),
        local_(loadFile(pnh, "knowledge_base_file", "knowledge_base.yaml",
                        &perception::KnowledgeBase::load),
               nullptr),
        tf_listener_(tf_buffer_) {
    pnh.param("world_frame", world_frame_, world_frame_);
    pnh.param("prior_service", prior_service_, prior_service_);
    pnh.param("prior_timeout_s", prior_timeout_s_, prior_timeout_s_);
    if (!(prior_timeout_s_ > 0.0 && std::isfinite(prior_timeout_s_)))
      throw ConfigError("parameter '" + pnh.resolveName("prior_timeout_s") +
                        "' must be a positive number of seconds");
    pnh.param("depth_scale", depth_scale_, depth_scale_);
    if (!(depth_scale_ > 0.0 && depth_scale_ < 1.0))
      throw ConfigError("parameter '" + pnh.resolveName("depth_scale") +
                        "' must be in (0, 1) m per count");
    pnh.param("max_pair_skew_s", max_pair_skew_s_, max_pair_skew_s_);
    pnh.param("tf_timeout_s", tf_timeout_s_, tf_timeout_s_);
    pnh.param("prompt", auto_prompt_, auto_prompt_);
    pnh.param("wait_for_new_frame", wait_for_new_frame_, wait_for_new_frame_);
    pnh.param("frame_timeout_s", frame_timeout_s_, frame_timeout_s_);
    pnh.param("release_camera_when_idle", release_when_idle_, release_when_idle_);
    std::string mask_url;
    pnh.param("mask_server_url", mask_url, mask_url);
    if (!mask_url.empty()) {
      perception::MaskServerParams mp;
      mp.base_url = mask_url;
      pnh.param("mask_server_timeout_s", mp.timeout_s, mp.timeout_s);
      Result<perception::MaskClient> c = perception::MaskClient::create(mp);
      if (!c)
        throw ConfigError("parameter '" + pnh.resolveName("mask_server_url") +
                          "': " + c.error().message);
      masks_.emplace(std::move(c).value());
      ROS_INFO("presensing: the mask server at %s answers when the classical grounding is unsure",
               mask_url.c_str());
    }
    estimate_pub_ = nh.advertise<ObjectEstimate>("object_estimate", 2, true);
    marker_pub_ = nh.advertise<visualization_msgs::MarkerArray>("object_markers", 2, true);
    subscribeCamera();
    info_sub_ = nh.subscribe<sensor_msgs::CameraInfo>(
        "camera/color/camera_info", 2,
        [this](const sensor_msgs::CameraInfoConstPtr& m) { frames_.setInfo(m); });
    prompt_sub_ = pnh.subscribe<std_msgs::String>(
        "prompt", 2, [this](const std_msgs::StringConstPtr& m) { publish(serve(m->data)); });
    service_ = pnh.advertiseService("presense", &PresensingNode::onService, this);
  }

 private:
  // The image subscriptions. With ~release_camera_when_idle they are dropped once every
  // request has been answered and taken again by the next request: a camera nobody else
  // listens to then stops streaming (the simulator stops rendering, the results unchanged: its
  // noise draws go on), which frees the CPU the lockstep runs on. The queues hold the frame
  // history, so no frame is dropped while the simulator runs ahead of a request.
  void subscribeCamera() {
    const auto on = [this](bool color) {
      return [this, color](const sensor_msgs::ImageConstPtr& m) {
        color ? frames_.addColor(m) : frames_.addDepth(m);
        maybeAuto();
      };
    };
    color_sub_ =
        nh_.subscribe<sensor_msgs::Image>("camera/color/image_raw", kFrameHistory, on(true));
    depth_sub_ = nh_.subscribe<sensor_msgs::Image>("camera/aligned_depth_to_color/image_raw",
                                                   kFrameHistory, on(false));
  }

  // A request's answer, with the camera taken for it (and released after, when idle).
  ObjectEstimate serve(const std::string& prompt, const ros::Time& not_before = ros::Time()) {
    {
      std::lock_guard<std::mutex> l(camera_mutex_);
      if (pending_++ == 0 && !color_sub_) {
        ROS_INFO("presensing: taking the camera again for a request");
        subscribeCamera();
      }
    }
    ObjectEstimate e = run(prompt, not_before);
    std::lock_guard<std::mutex> l(camera_mutex_);
    if (--pending_ == 0 && release_when_idle_ && color_sub_) {
      color_sub_.shutdown();  // then false: the next request subscribes again
      depth_sub_.shutdown();
      frames_.clear();  // a later request is answered from frames taken after it
    }
    return e;
  }

  void maybeAuto() {
    if (auto_prompt_.empty() || auto_done_ || !frames_.pairReady(max_pair_skew_s_))
      return;
    if (!auto_done_.exchange(true))
      publish(serve(auto_prompt_));
  }

  bool onService(Presense::Request& req, Presense::Response& res) {
    res.estimate = serve(req.prompt, req.not_before);
    publish(res.estimate);
    return true;
  }

  // The prior service's answer within ~prior_timeout_s of wall time; a call still running then
  // is left to finish on its own thread (kept in prior_calls_) and the local knowledge base
  // answers, so a hung server cannot hold pre-sensing.
  PhysicalPrior prior(const PriorQuery& q, std::string* note) {
    std::optional<Result<PhysicalPrior>> remote;
    if (ros::service::exists(prior_service_, false)) {
      EstimatePhysicalPrior srv;
      srv.request = toPriorRequest(q);
      const std::string name = prior_service_;
      const std::optional<std::optional<EstimatePhysicalPrior>> r = prior_calls_.call(
          [name, srv]() mutable {
            return ros::service::call(name, srv) ? std::optional(srv) : std::nullopt;
          },
          prior_timeout_s_);
      if (!r)
        remote = makeError(ErrorCode::kInvalidArgument,
                           "did not answer within " + std::to_string(prior_timeout_s_) + " s");
      else if (*r && (*r)->response.success)
        remote = fromPriorResponse((*r)->response);
      else
        remote = makeError(ErrorCode::kInvalidArgument,
                           *r ? (*r)->response.message : std::string("the call failed"));
    }
    std::string why;
    PhysicalPrior p = perception::choosePrior(remote, local_, q, &why);
    if (!why.empty()) {
      *note = prior_service_ + " " + why;
      ROS_WARN("presensing: %s %s; using the local knowledge base", prior_service_.c_str(),
               why.c_str());
    }
    return p;
  }

  // not_before: the request's time (zero: now).
  ObjectEstimate run(const std::string& prompt, const ros::Time& not_before = ros::Time()) {
    ObjectEstimate out;
    out.prompt = prompt;
    out.header.stamp = not_before.isZero() ? ros::Time::now() : not_before;
    const RgbdFrames::Selection frame =
        frames_.select(out.header.stamp, wait_for_new_frame_, frame_timeout_s_);
    std::vector<std::string> warnings;  // what the answer fell back on (ObjectEstimate.warnings)
    if (!frame.warning.empty()) {
      ROS_WARN("presensing: %s", frame.warning.c_str());
      warnings.push_back(frame.warning);
    }
    Result<perception::ColorCloud> c = cloudOf(frame, max_pair_skew_s_, depth_scale_);
    if (!c) {
      out.reason = c.error().message;
      return out;
    }
    out.header = frame.color->header;
    // T_world_camera at the frame's stamp, waited for up to ~tf_timeout_s of wall time (the
    // same transform in every run however late tf's samples come in); else the latest.
    std::string tf_warning;
    const auto tf = lookupTransformOrLatest(tf_buffer_, world_frame_, out.header.frame_id,
                                            out.header.stamp, tf_timeout_s_, &tf_warning);
    if (!tf_warning.empty()) {
      ROS_WARN("presensing: %s; using the latest", tf_warning.c_str());
      warnings.push_back(tf_warning + "; using the latest");
    }
    std::optional<Eigen::Isometry3d> T_wc;
    std::optional<Eigen::Vector3d> up;
    if (tf) {
      T_wc = toIsometry(tf->transform);
      up = T_wc->linear().transpose() * Eigen::Vector3d::UnitZ();
    } else
      FLYAWARE_WARN_THROTTLE(5.0, "presensing: no tf %s -> %s; fitting without gravity",
                             world_frame_.c_str(), out.header.frame_id.c_str());
    perception::MaskSource mask_server;
    if (masks_)
      mask_server = [this](const perception::RgbImage& img, const std::string& p) {
        return masks_->segment(img, p);
      };
    std::string prior_note;
    const perception::ObjectEstimateData r = perception::presense(
        *c, prompt, params_, [&](const PriorQuery& q) { return prior(q, &prior_note); }, up,
        mask_server);
    if (!r.mask_server_error.empty())
      ROS_WARN("presensing: the mask server did not answer '%s' (%s); the classical answer stands",
               prompt.c_str(), r.mask_server_error.c_str());
    fillObjectEstimate(r, &out);
    if (!prior_note.empty())
      warnings.push_back(prior_note);
    out.warnings = warnings;
    if (!out.found)
      return out;
    ROS_INFO("presensing: '%s' -> %s (%.2f), %s %.3f x %.3f x %.3f m, %.3f kg (%s), %.0f ms",
             prompt.c_str(), out.label.c_str(), out.confidence, out.shape.c_str(), out.size.x,
             out.size.y, out.size.z, out.mass_kg, out.prior_source.c_str(), r.latency_ms);
    static_tf_.sendTransform(objectTransform(r, out.header, T_wc, world_frame_));
    last_T_wc_ = T_wc;
    return out;
  }

  void publish(const ObjectEstimate& e) {
    estimate_pub_.publish(e);
    marker_pub_.publish(objectMarkers(e, last_T_wc_, world_frame_));
  }

  static constexpr std::uint32_t kFrameHistory = 30;  // 1 s at the D435i's 30 Hz
  ros::NodeHandle nh_;
  perception::PresenseParams params_;
  perception::PhysicalPriorEstimator local_;
  std::string world_frame_ = "world";
  std::optional<Eigen::Isometry3d> last_T_wc_;  // world <- camera of the last found estimate
  std::string prior_service_ = "estimate_physical_prior";
  double prior_timeout_s_ = 5.0;
  DeadlineCalls<std::optional<EstimatePhysicalPrior>> prior_calls_;
  std::string auto_prompt_;
  std::atomic<bool> auto_done_{false};
  double depth_scale_ = 0.001;
  double max_pair_skew_s_ = 0.02;
  double tf_timeout_s_ = 1.0, frame_timeout_s_ = 2.0;
  bool wait_for_new_frame_ = true;
  bool release_when_idle_ = false;
  std::mutex camera_mutex_;  // the image subscriptions and pending_
  int pending_ = 0;          // requests being answered
  RgbdFrames frames_{kFrameHistory};
  std::optional<perception::MaskClient> masks_;
  tf2_ros::Buffer tf_buffer_;
  tf2_ros::TransformListener tf_listener_;
  tf2_ros::StaticTransformBroadcaster static_tf_;
  ros::Publisher estimate_pub_, marker_pub_;
  ros::Subscriber color_sub_, depth_sub_, info_sub_, prompt_sub_;
  ros::ServiceServer service_;
};

}  // namespace
}  // namespace flyaware

// Frames keep coming in (a thread of their own) while a request waits for the next one.
FLYAWARE_NODE(flyaware::PresensingNode, Presensing, "presensing", 2)
