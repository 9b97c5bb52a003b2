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
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "flyaware/Presense.h"
#include "flyaware/ros/log_throttle.h"
#include "flyaware/ros/node_nodelet.h"
#include "flyaware/ros/params_ros.h"
#include "flyaware/ros/perception_conversions.h"
#include "flyaware/ros/presensing_ros.h"
#include "flyaware/ros/rgbd_frames.h"
#include "flyaware/ros/tf_wait.h"

namespace flyaware {
namespace {

using perception::PhysicalPrior;
using perception::PriorQuery;

class PresensingNode {
 public:
  PresensingNode(ros::NodeHandle& nh, ros::NodeHandle& pnh)
      : nh_(nh),
        params_(loadConfigFileParam(pnh, "config_file", "presensing.yaml",
                                    &perception::loadPresenseParams)),
        local_(loadConfigFileParam(pnh, "knowledge_base_file", "knowledge_base.yaml",
                                   &perception::KnowledgeBase::load),
               nullptr),
        ros_(loadPresensingRosParams(pnh)),
        prior_client_(ros_.prior_service, ros_.prior_timeout_s),
        masks_(loadMaskClientFromRos(pnh)),
        tf_listener_(tf_buffer_) {
    if (masks_)
      ROS_INFO("presensing: the mask server at %s answers when the classical grounding is unsure",
               pnh.param<std::string>("mask_server_url", "").c_str());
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
    if (--pending_ == 0 && ros_.release_camera_when_idle && color_sub_) {
      color_sub_.shutdown();  // then false: the next request subscribes again
      depth_sub_.shutdown();
      frames_.clear();  // a later request is answered from frames taken after it
    }
    return e;
  }

  void maybeAuto() {
    if (ros_.prompt.empty() || auto_done_ || !frames_.pairReady(ros_.max_pair_skew_s))
      return;
    if (!auto_done_.exchange(true))
      publish(serve(ros_.prompt));
  }

  bool onService(Presense::Request& req, Presense::Response& res) {
    res.estimate = serve(req.prompt, req.not_before);
    publish(res.estimate);
    return true;
  }

  // The prior service's answer (PriorServiceClient: within ~prior_timeout_s of wall time), else
  // the local knowledge base's, with a note saying why (~prior_service empty: the knowledge base
  // alone, no note).
  PhysicalPrior prior(const PriorQuery& q, std::string* note) {
    const std::optional<Result<PhysicalPrior>> remote = prior_client_.query(q);
    std::string why;
    PhysicalPrior p = perception::choosePrior(remote, local_, q, &why);
    if (!remote && !ros_.prior_service.empty())
      why = "is not advertised";  // the server is down or was never started
    if (!why.empty()) {
      *note = ros_.prior_service + " " + why;
      ROS_WARN("presensing: %s %s; using the local knowledge base", ros_.prior_service.c_str(),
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
        frames_.select(out.header.stamp, ros_.wait_for_new_frame, ros_.frame_timeout_s);
    std::vector<std::string> warnings;  // what the answer fell back on (ObjectEstimate.warnings)
    if (!frame.warning.empty()) {
      ROS_WARN("presensing: %s", frame.warning.c_str());
      warnings.push_back(frame.warning);
    }
    Result<perception::ColorCloud> c = cloudOf(frame, ros_.max_pair_skew_s, ros_.depth_scale);
    if (!c) {
      out.reason = c.error().message;
      return out;
    }
    out.header = frame.color->header;
    // T_world_camera at the frame's stamp, waited for up to ~tf_timeout_s of wall time (the
    // same transform in every run however late tf's samples come in); else the latest.
    std::string tf_warning;
    const auto tf = lookupTransformOrLatest(tf_buffer_, ros_.world_frame, out.header.frame_id,
                                            out.header.stamp, ros_.tf_timeout_s, &tf_warning);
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
                             ros_.world_frame.c_str(), out.header.frame_id.c_str());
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
    static_tf_.sendTransform(objectTransform(r, out.header, T_wc, ros_.world_frame));
    last_T_wc_ = T_wc;
    return out;
  }

  void publish(const ObjectEstimate& e) {
    estimate_pub_.publish(e);
    marker_pub_.publish(objectMarkers(e, last_T_wc_, ros_.world_frame));
  }

  static constexpr std::uint32_t kFrameHistory = 30;  // 1 s at the D435i's 30 Hz
  ros::NodeHandle nh_;
  perception::PresenseParams params_;
  perception::PhysicalPriorEstimator local_;
  PresensingRosParams ros_;
  PriorServiceClient prior_client_;
  std::optional<perception::MaskClient> masks_;
  std::optional<Eigen::Isometry3d> last_T_wc_;  // world <- camera of the last found estimate
  std::atomic<bool> auto_done_{false};
  std::mutex camera_mutex_;  // the image subscriptions and pending_
  int pending_ = 0;          // requests being answered
  RgbdFrames frames_{kFrameHistory};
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
