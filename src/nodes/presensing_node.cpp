// presensing: stage 1 of the paper (Sec. III-A) on the vehicle. It keeps the latest RGB-D pair
// from the realsense2_camera topics and, on the ~presense service (or a std_msgs/String on
// ~prompt, or ~prompt at start-up), segments the object the prompt names, fits its
// gravity-aligned 9D box (gravity from tf world -> camera frame), asks the
// estimate_physical_prior service for its prior (the local knowledge base when the service is
// absent or fails), and computes its mass and MoI by Eq. (3). It publishes ObjectEstimate on
// object_estimate (latched), a MarkerArray (box, label, CoM) on object_markers, and the tf frame
// `object` (under world when tf knows the camera, else under the camera frame). With
// ~mask_server_url set, a Grounded-SAM-style server answers when the classical grounding is
// unsure (confidence below mask_server_below_confidence of presensing.yaml, or nothing found).
#include <geometry_msgs/TransformStamped.h>
#include <ros/ros.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <std_msgs/String.h>
#include <tf2_ros/static_transform_broadcaster.h>
#include <tf2_ros/transform_listener.h>
#include <visualization_msgs/MarkerArray.h>

#include <Eigen/Geometry>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstring>
#include <deque>
#include <mutex>
#include <optional>
#include <stdexcept>

#include "flyaware/EstimatePhysicalPrior.h"
#include "flyaware/ObjectEstimate.h"
#include "flyaware/Presense.h"
#include "flyaware/perception/mask_client.h"
#include "flyaware/perception/physical_prior.h"
#include "flyaware/perception/presense.h"
#include "flyaware/ros/log_throttle.h"
#include "flyaware/ros/tf_wait.h"

namespace flyaware {
namespace {

using perception::ColorCloud;
using perception::ObjectEstimateData;
using perception::PhysicalPrior;
using perception::PriorQuery;

Eigen::Isometry3d toEigen(const geometry_msgs::Transform& t) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = Eigen::Vector3d(t.translation.x, t.translation.y, t.translation.z);
  T.linear() =
      Eigen::Quaterniond(t.rotation.w, t.rotation.x, t.rotation.y, t.rotation.z).toRotationMatrix();
  return T;
}

void setColor(visualization_msgs::Marker* m, float r, float g, float b, float a) {
  m->color.r = r;
  m->color.g = g;
  m->color.b = b;
  m->color.a = a;
}

geometry_msgs::Pose toPose(const Eigen::Isometry3d& T) {
  geometry_msgs::Pose p;
  p.position.x = T.translation().x();
  p.position.y = T.translation().y();
  p.position.z = T.translation().z();
  const Eigen::Quaterniond q(T.linear());
  p.orientation.w = q.w();
  p.orientation.x = q.x();
  p.orientation.y = q.y();
  p.orientation.z = q.z();
  return p;
}

class PresensingNode {
 public:
  PresensingNode(ros::NodeHandle& nh, ros::NodeHandle& pnh, perception::PresenseParams params,
                 perception::PhysicalPriorEstimator local)
      : params_(std::move(params)), local_(std::move(local)), tf_listener_(tf_buffer_) {
    pnh.param("world_frame", world_frame_, world_frame_);
    pnh.param("prior_service", prior_service_, prior_service_);
    pnh.param("depth_scale", depth_scale_, depth_scale_);
    pnh.param("max_pair_skew_s", max_pair_skew_s_, max_pair_skew_s_);
    pnh.param("tf_timeout_s", tf_timeout_s_, tf_timeout_s_);
    pnh.param("prompt", auto_prompt_, auto_prompt_);
    pnh.param("wait_for_new_frame", wait_for_new_frame_, wait_for_new_frame_);
    pnh.param("frame_timeout_s", frame_timeout_s_, frame_timeout_s_);
    std::string mask_url;
    pnh.param("mask_server_url", mask_url, mask_url);
    if (!mask_url.empty()) {
      perception::MaskServerParams mp;
      mp.base_url = mask_url;
      pnh.param("mask_server_timeout_s", mp.timeout_s, mp.timeout_s);
      Result<perception::MaskClient> c = perception::MaskClient::create(mp);
      if (!c)
        throw std::invalid_argument("parameter '" + pnh.resolveName("mask_server_url") +
                                    "': " + c.error().message);
      masks_.emplace(std::move(c).value());
      ROS_INFO("presensing: the mask server at %s answers when the classical grounding is unsure",
               mask_url.c_str());
    }
    estimate_pub_ = nh.advertise<ObjectEstimate>("object_estimate", 2, true);
    marker_pub_ = nh.advertise<visualization_msgs::MarkerArray>("object_markers", 2, true);
    pnh.param("release_camera_when_idle", release_when_idle_, release_when_idle_);
    nh_ = nh;
    subscribeCamera();
    info_sub_ = nh.subscribe("camera/color/camera_info", 2, &PresensingNode::onInfo, this);
    prompt_sub_ = pnh.subscribe<std_msgs::String>(
        "prompt", 2, [this](const std_msgs::StringConstPtr& m) { publish(serve(m->data)); });
    service_ = pnh.advertiseService("presense", &PresensingNode::onService, this);
  }

 private:
  // The image subscriptions. With ~release_camera_when_idle they are dropped once every
  // request has been answered (the first from start-up on) and taken again by the next request:
  // a camera nobody else listens to then stops streaming (the simulator stops rendering, the
  // results unchanged: its noise draws go on), which frees the CPU the lockstep runs on.
  void subscribeCamera() {
    // Queues long enough that no frame is dropped while the simulator runs ahead of a request
    // (1 s of frames, as the history: only a node starved that long drops one, and selectFrame
    // reports it).
    color_sub_ = nh_.subscribe("camera/color/image_raw", static_cast<uint32_t>(kFrameHistory),
                               &PresensingNode::onColor, this);
    depth_sub_ =
        nh_.subscribe("camera/aligned_depth_to_color/image_raw",
                      static_cast<uint32_t>(kFrameHistory), &PresensingNode::onDepth, this);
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
      // A later request is answered from frames taken after it, never from these old ones
      // (the history starts anew: no false gap either).
      std::lock_guard<std::mutex> f(frame_mutex_);
      colors_.clear();
      depths_.clear();
      color_.reset();
      depth_.reset();
    }
    return e;
  }

  void onColor(const sensor_msgs::ImageConstPtr& m) {
    {
      std::lock_guard<std::mutex> l(frame_mutex_);
      color_ = m;
      keep(colors_, m);
    }
    frame_cv_.notify_all();
    maybeAuto();
  }
  void onDepth(const sensor_msgs::ImageConstPtr& m) {
    {
      std::lock_guard<std::mutex> l(frame_mutex_);
      depth_ = m;
      keep(depths_, m);
    }
    frame_cv_.notify_all();
    maybeAuto();
  }
  void onInfo(const sensor_msgs::CameraInfoConstPtr& m) {
    std::lock_guard<std::mutex> l(frame_mutex_);
    info_ = m;
  }

  static void keep(std::deque<sensor_msgs::ImageConstPtr>& history,
                   const sensor_msgs::ImageConstPtr& m) {
    history.push_back(m);
    while (history.size() > kFrameHistory)
      history.pop_front();
  }

  using Frame = std::pair<sensor_msgs::ImageConstPtr, sensor_msgs::ImageConstPtr>;

  // The RGB-D pair a request taken at t uses (frame_mutex_ held by l). With ~wait_for_new_frame,
  // the first pair taken at or after t, from a short history: the same frame for the same t
  // however late the request is served (repeatable runs); waiting at most ~frame_timeout_s of
  // wall time for it, then the latest.
  Frame selectFrame(const ros::Time& t, std::unique_lock<std::mutex>& l) {
    if (wait_for_new_frame_) {
      Frame found;
      const auto first_after = [&] {
        for (const auto& c : colors_) {
          if (c->header.stamp < t)
            continue;
          for (const auto& d : depths_)
            if (d->header.stamp == c->header.stamp) {
              found = {c, d};
              return true;
            }
        }
        return false;
      };
      if (frame_cv_.wait_for(l, std::chrono::duration<double>(frame_timeout_s_), first_after)) {
        warnIfDropped(t, found.first->header.stamp);
        return found;
      }
      ROS_WARN("presensing: no RGB-D pair at or after t = %.3f s within %.1f s; using the latest",
               t.toSec(), frame_timeout_s_);
    } else {
      // The latest pair; just after the camera was taken again, the first one to come.
      frame_cv_.wait_for(l, std::chrono::duration<double>(frame_timeout_s_),
                         [&] { return color_ && depth_; });
    }
    return {color_, depth_};
  }

  // The pair taken for t should be the first after it; if the colour frames before it show a
  // gap (a frame of the pair was dropped: the node fell behind), a later one was taken, and the
  // run depends on the machine's load: say so (a lockstep stall for the experiment probes).
  void warnIfDropped(const ros::Time& t, const ros::Time& taken) const {
    ros::Time before;
    double period = 0.0;
    for (std::size_t i = 0; i < colors_.size(); ++i) {
      const ros::Time s = colors_[i]->header.stamp;
      if (i > 0) {
        const double d = (s - colors_[i - 1]->header.stamp).toSec();
        if (d > 0.0 && (period == 0.0 || d < period))
          period = d;
      }
      if (s < t)
        before = s;
    }
    if (period > 0.0 && !before.isZero() && (taken - before).toSec() > 1.5 * period)
      ROS_WARN(
          "presensing: the RGB-D pair after t = %.3f s was dropped (the node fell behind); "
          "took the one at t = %.3f s, a frame that came in late",
          t.toSec(), taken.toSec());
  }

  void maybeAuto() {
    if (auto_prompt_.empty() || auto_done_)
      return;
    {
      std::lock_guard<std::mutex> l(frame_mutex_);
      if (!pairReady())
        return;
    }
    if (auto_done_.exchange(true))
      return;
    publish(serve(auto_prompt_));
  }

  bool pairReady() const {
    return color_ && depth_ && info_ &&
           std::fabs((color_->header.stamp - depth_->header.stamp).toSec()) <= max_pair_skew_s_;
  }

  bool onService(Presense::Request& req, Presense::Response& res) {
    res.estimate = serve(req.prompt, req.not_before);
    publish(res.estimate);
    return true;
  }

  // A pair as a cloud, or a reason.
  Result<ColorCloud> cloud(const Frame& f) const {
    if (!f.first || !f.second || !info_)
      return makeError(ErrorCode::kInvalidArgument,
                       std::string("no RGB-D frame yet (") + (f.first ? "" : " color") +
                           (f.second ? "" : " depth") + (info_ ? "" : " camera_info") +
                           " missing)");
    if (std::fabs((f.first->header.stamp - f.second->header.stamp).toSec()) > max_pair_skew_s_)
      return makeError(ErrorCode::kInvalidArgument, "colour and depth stamps differ by more than " +
                                                        std::to_string(max_pair_skew_s_) + " s");
    const sensor_msgs::Image& c = *f.first;
    const sensor_msgs::Image& d = *f.second;
    if (c.width != d.width || c.height != d.height)
      return makeError(ErrorCode::kInvalidArgument, "colour and depth sizes differ");
    if (c.encoding != "rgb8" && c.encoding != "bgr8")
      return makeError(ErrorCode::kInvalidArgument,
                       "colour encoding " + c.encoding + " (need rgb8 or bgr8)");
    const std::size_t n = static_cast<std::size_t>(c.width) * c.height;
    if (c.step != 3 * c.width || c.data.size() != 3 * n)
      return makeError(ErrorCode::kInvalidArgument, "malformed colour image");
    std::vector<std::uint8_t> rgb(c.data.begin(), c.data.end());
    if (c.encoding == "bgr8")
      for (std::size_t i = 0; i < n; ++i)
        std::swap(rgb[3 * i], rgb[3 * i + 2]);
    const perception::PinholeIntrinsics k{info_->K[0], info_->K[4], info_->K[2], info_->K[5]};
    if (d.encoding == "16UC1" || d.encoding == "mono16") {
      if (d.step != 2 * d.width || d.data.size() != 2 * n || d.is_bigendian)
        return makeError(ErrorCode::kInvalidArgument, "malformed 16UC1 depth image");
      std::vector<std::uint16_t> depth(n);
      std::memcpy(depth.data(), d.data.data(), 2 * n);
      return perception::cloudFromRgbd(c.width, c.height, rgb, depth, depth_scale_, k);
    }
    if (d.encoding == "32FC1") {
      if (d.step != 4 * d.width || d.data.size() != 4 * n || d.is_bigendian)
        return makeError(ErrorCode::kInvalidArgument, "malformed 32FC1 depth image");
      std::vector<float> depth(n);
      std::memcpy(depth.data(), d.data.data(), 4 * n);
      return perception::cloudFromRgbdMeters(c.width, c.height, rgb, depth, k);
    }
    return makeError(ErrorCode::kInvalidArgument,
                     "depth encoding " + d.encoding + " (need 16UC1 or 32FC1)");
  }

  // T_world_camera at the frame's stamp, waited for up to ~tf_timeout_s of wall time (the same
  // transform in every run however late tf's samples come in); else the latest, with a warning.
  std::optional<Eigen::Isometry3d> worldFromCamera(const std_msgs::Header& h) const {
    std::string error;
    std::optional<geometry_msgs::TransformStamped> t =
        lookupTransformWall(tf_buffer_, world_frame_, h.frame_id, h.stamp, tf_timeout_s_, &error);
    if (!t) {
      t = lookupTransformWall(tf_buffer_, world_frame_, h.frame_id, ros::Time(0), 0.0);
      if (t)
        ROS_WARN("presensing: %s; using the latest", error.c_str());
    }
    if (!t)
      return std::nullopt;
    return toEigen(t->transform);
  }

  PhysicalPrior prior(const PriorQuery& q) {
    if (ros::service::exists(prior_service_, false)) {
      EstimatePhysicalPrior srv;
      srv.request.description = q.description;
      srv.request.size_m.x = q.size_m.x();
      srv.request.size_m.y = q.size_m.y();
      srv.request.size_m.z = q.size_m.z();
      srv.request.shape_hint = shapeName(q.shape);
      if (q.crop.width > 0) {
        srv.request.crop.width = q.crop.width;
        srv.request.crop.height = q.crop.height;
        srv.request.crop.encoding = "rgb8";
        srv.request.crop.step = 3 * q.crop.width;
        srv.request.crop.data = q.crop.rgb;
      }
      if (ros::service::call(prior_service_, srv) && srv.response.success) {
        PhysicalPrior p;
        p.beta = srv.response.beta;
        p.alpha =
            Eigen::Vector3d(srv.response.alpha[0], srv.response.alpha[1], srv.response.alpha[2]);
        p.density_kg_m3 = srv.response.density_kg_m3;
        p.density_min_kg_m3 = srv.response.density_min_kg_m3;
        p.density_max_kg_m3 = srv.response.density_max_kg_m3;
        p.confidence = srv.response.confidence;
        p.rationale = srv.response.rationale;
        p.backend = srv.response.backend;
        const std::string e = perception::checkPhysicalBounds(p);
        if (e.empty())
          return p;
        ROS_WARN(
            "presensing: %s answered an implausible prior (%s); using the local "
            "knowledge base",
            prior_service_.c_str(), e.c_str());
      } else {
        ROS_WARN("presensing: %s failed (%s); using the local knowledge base",
                 prior_service_.c_str(), srv.response.message.c_str());
      }
    }
    return local_.estimate(q);
  }

  // not_before: the request's time (zero: now).
  ObjectEstimate run(const std::string& prompt, const ros::Time& not_before = ros::Time()) {
    ObjectEstimate out;
    out.prompt = prompt;
    out.header.stamp = not_before.isZero() ? ros::Time::now() : not_before;
    std::unique_lock<std::mutex> frame_lock(frame_mutex_);
    const Frame frame = selectFrame(out.header.stamp, frame_lock);
    Result<ColorCloud> c = cloud(frame);
    if (!c) {
      out.found = false;
      out.reason = c.error().message;
      return out;
    }
    out.header = frame.first->header;
    frame_lock.unlock();  // the cloud is a copy: frames may come in while it is processed
    const std::optional<Eigen::Isometry3d> T_wc = worldFromCamera(out.header);
    std::optional<Eigen::Vector3d> up;
    if (T_wc)
      up = T_wc->linear().transpose() * Eigen::Vector3d::UnitZ();
    else
      FLYAWARE_WARN_THROTTLE(5.0, "presensing: no tf %s -> %s; fitting without gravity",
                             world_frame_.c_str(), out.header.frame_id.c_str());
    perception::MaskSource mask_server;
    if (masks_)
      mask_server = [this](const perception::RgbImage& img, const std::string& p) {
        return masks_->segment(img, p);
      };
    const ObjectEstimateData r = perception::presense(
        *c, prompt, params_, [this](const PriorQuery& q) { return prior(q); }, up, mask_server);
    if (!r.mask_server_error.empty())
      ROS_WARN("presensing: the mask server did not answer '%s' (%s); the classical answer stands",
               prompt.c_str(), r.mask_server_error.c_str());
    const perception::Detection& d = r.detection;
    out.found = d.found;
    out.reason = d.reason;
    out.answered_by = r.answered_by;
    if (!d.found)
      return out;
    out.label = d.label;
    out.confidence = static_cast<float>(d.confidence);
    Eigen::Isometry3d T_co = Eigen::Isometry3d::Identity();
    T_co.linear() = d.fit.box.rotation;
    T_co.translation() = d.fit.box.center_m;
    out.pose = toPose(T_co);
    out.size.x = d.fit.box.size_m.x();
    out.size.y = d.fit.box.size_m.y();
    out.size.z = d.fit.box.size_m.z();
    out.shape = shapeName(d.fit.shape);
    out.density_kg_m3 = r.prior.density_kg_m3;
    out.beta = r.prior.beta;
    for (int k = 0; k < 3; ++k)
      out.alpha[k] = r.prior.alpha[k];
    out.prior_source = r.prior.backend;
    out.mass_kg = r.mass_properties.mass_kg;
    out.mass_stddev_kg = r.mass_stddev_kg;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        out.inertia_kg_m2[3 * i + j] = r.mass_properties.inertia_kg_m2(i, j);
    out.alternatives = d.alternatives;
    for (double a : d.alternative_confidences)
      out.alternative_confidences.push_back(static_cast<float>(a));
    ROS_INFO("presensing: '%s' -> %s (%.2f), %s %.3f x %.3f x %.3f m, %.3f kg (%s), %.0f ms",
             prompt.c_str(), d.label.c_str(), d.confidence, out.shape.c_str(), out.size.x,
             out.size.y, out.size.z, out.mass_kg, out.prior_source.c_str(), r.latency_ms);
    broadcastObject(out, T_wc ? std::optional<Eigen::Isometry3d>(*T_wc * T_co) : std::nullopt);
    return out;
  }

  void broadcastObject(const ObjectEstimate& e, const std::optional<Eigen::Isometry3d>& T_wo) {
    geometry_msgs::TransformStamped t;
    t.header.stamp = e.header.stamp;
    t.header.frame_id = T_wo ? world_frame_ : e.header.frame_id;
    t.child_frame_id = "object";
    const geometry_msgs::Pose p = T_wo ? toPose(*T_wo) : e.pose;
    t.transform.translation.x = p.position.x;
    t.transform.translation.y = p.position.y;
    t.transform.translation.z = p.position.z;
    t.transform.rotation = p.orientation;
    static_tf_.sendTransform(t);
  }

  void publish(const ObjectEstimate& e) {
    estimate_pub_.publish(e);
    visualization_msgs::MarkerArray arr;
    visualization_msgs::Marker clear;
    clear.action = visualization_msgs::Marker::DELETEALL;
    arr.markers.push_back(clear);
    if (e.found) {
      visualization_msgs::Marker box;
      box.header = e.header;
      box.ns = "object_box";
      box.type = e.shape == "cylinder" ? visualization_msgs::Marker::CYLINDER
                 : e.shape == "sphere" ? visualization_msgs::Marker::SPHERE
                                       : visualization_msgs::Marker::CUBE;
      box.pose = e.pose;
      box.scale = e.size;
      setColor(&box, 0.1f, 0.8f, 0.3f, 0.5f);
      arr.markers.push_back(box);
      visualization_msgs::Marker com = box;
      com.ns = "object_com";
      com.type = visualization_msgs::Marker::SPHERE;
      com.scale.x = com.scale.y = com.scale.z = 0.02;
      setColor(&com, 1.0f, 0.2f, 0.2f, 1.0f);
      arr.markers.push_back(com);
      visualization_msgs::Marker label = box;
      label.ns = "object_label";
      label.type = visualization_msgs::Marker::TEXT_VIEW_FACING;
      label.pose.position.y -= 0.5 * e.size.z + 0.05;  // above it (optical y is down)
      label.scale.x = label.scale.y = 0.0;
      label.scale.z = 0.04;
      setColor(&label, 1.0f, 1.0f, 1.0f, 1.0f);
      char text[160];
      std::snprintf(text, sizeof(text), "%s %.0f g (%s)", e.label.c_str(), 1000.0 * e.mass_kg,
                    e.prior_source.c_str());
      label.text = text;
      arr.markers.push_back(label);
    }
    marker_pub_.publish(arr);
  }

  perception::PresenseParams params_;
  perception::PhysicalPriorEstimator local_;
  std::string world_frame_ = "world";
  std::string prior_service_ = "estimate_physical_prior";
  std::string auto_prompt_;
  std::atomic<bool> auto_done_{false};
  double depth_scale_ = 0.001;
  double max_pair_skew_s_ = 0.02;
  double tf_timeout_s_ = 1.0, frame_timeout_s_ = 2.0;
  bool wait_for_new_frame_ = true;
  bool release_when_idle_ = false;
  ros::NodeHandle nh_;
  std::mutex camera_mutex_;  // the image subscriptions and pending_
  int pending_ = 0;          // requests being answered
  std::mutex frame_mutex_;
  std::condition_variable frame_cv_;
  static constexpr std::size_t kFrameHistory = 30;  // 1 s at the D435i's 30 Hz
  sensor_msgs::ImageConstPtr color_, depth_;
  std::deque<sensor_msgs::ImageConstPtr> colors_, depths_;
  sensor_msgs::CameraInfoConstPtr info_;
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

int main(int argc, char** argv) {
  ros::init(argc, argv, "presensing");
  ros::NodeHandle nh, pnh("~");
  const std::string root = FLYAWARE_SOURCE_DIR;
  std::string config = root + "/config/presensing.yaml";
  std::string kb_file = root + "/config/knowledge_base.yaml";
  pnh.param("config_file", config, config);
  pnh.param("knowledge_base_file", kb_file, kb_file);
  auto params = flyaware::perception::loadPresenseParams(config);
  if (!params) {
    ROS_FATAL("presensing: parameter '%s': %s", pnh.resolveName("config_file").c_str(),
              params.error().message.c_str());
    return 1;
  }
  auto kb = flyaware::perception::KnowledgeBase::load(kb_file);
  if (!kb) {
    ROS_FATAL("presensing: parameter '%s': %s", pnh.resolveName("knowledge_base_file").c_str(),
              kb.error().message.c_str());
    return 1;
  }
  double depth_scale = 0.001;
  if (pnh.getParam("depth_scale", depth_scale) && !(depth_scale > 0.0 && depth_scale < 1.0)) {
    ROS_FATAL("presensing: parameter '%s' must be in (0, 1) m per count",
              pnh.resolveName("depth_scale").c_str());
    return 1;
  }
  try {
    flyaware::PresensingNode node(
        nh, pnh, std::move(params).value(),
        flyaware::perception::PhysicalPriorEstimator(std::move(kb).value(), nullptr));
    // Frames keep coming in (a thread of their own) while a request waits for the next one.
    ros::AsyncSpinner spinner(2);
    spinner.start();
    ros::waitForShutdown();
  } catch (const std::invalid_argument& e) {
    ROS_FATAL("presensing: %s", e.what());
    return 1;
  }
  return 0;
}
