#include "flyaware/ros/perception_conversions.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "flyaware/ros/conversions.h"
#include "flyaware/ros/message_conversions.h"

namespace flyaware {

perception::ImageView viewOf(const sensor_msgs::Image& m) {
  perception::ImageView v;
  v.width = static_cast<int>(m.width);
  v.height = static_cast<int>(m.height);
  v.step = m.step;
  v.encoding = m.encoding;
  v.big_endian = m.is_bigendian != 0;
  v.data = m.data.data();
  v.size = m.data.size();
  return v;
}

Result<perception::ColorCloud> cloudOf(const RgbdFrames::Selection& f, double max_skew_s,
                                       double depth_scale) {
  if (!f.color || !f.depth || !f.info)
    return makeError(ErrorCode::kInvalidArgument,
                     std::string("no RGB-D frame yet (") + (f.color ? "" : " color") +
                         (f.depth ? "" : " depth") + (f.info ? "" : " camera_info") + " missing)");
  if (std::fabs((f.color->header.stamp - f.depth->header.stamp).toSec()) > max_skew_s)
    return makeError(ErrorCode::kInvalidArgument, "colour and depth stamps differ by more than " +
                                                      std::to_string(max_skew_s) + " s");
  const perception::PinholeIntrinsics k{f.info->K[0], f.info->K[4], f.info->K[2], f.info->K[5]};
  return perception::cloudFromImages(viewOf(*f.color), viewOf(*f.depth), depth_scale, k);
}

Eigen::Isometry3d toIsometry(const geometry_msgs::Transform& t) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = Eigen::Vector3d(t.translation.x, t.translation.y, t.translation.z);
  T.linear() =
      Eigen::Quaterniond(t.rotation.w, t.rotation.x, t.rotation.y, t.rotation.z).toRotationMatrix();
  return T;
}

Eigen::Isometry3d toIsometry(const geometry_msgs::Pose& p) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = toEigen(p.position);
  T.linear() = toEigen(p.orientation).normalized().toRotationMatrix();
  return T;
}

geometry_msgs::Pose toPoseMsg(const Eigen::Isometry3d& T) {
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

EstimatePhysicalPrior::Request toPriorRequest(const perception::PriorQuery& q) {
  EstimatePhysicalPrior::Request r;
  r.description = q.description;
  r.size_m.x = q.size_m.x();
  r.size_m.y = q.size_m.y();
  r.size_m.z = q.size_m.z();
  r.shape_hint = shapeName(q.shape);
  if (q.crop.width > 0) {
    r.crop.width = q.crop.width;
    r.crop.height = q.crop.height;
    r.crop.encoding = "rgb8";
    r.crop.step = 3 * q.crop.width;
    r.crop.data = q.crop.rgb;
  }
  return r;
}

perception::PhysicalPrior fromPriorResponse(const EstimatePhysicalPrior::Response& r) {
  perception::PhysicalPrior p;
  p.beta = r.beta;
  p.alpha = Eigen::Vector3d(r.alpha[0], r.alpha[1], r.alpha[2]);
  p.density_kg_m3 = r.density_kg_m3;
  p.density_min_kg_m3 = r.density_min_kg_m3;
  p.density_max_kg_m3 = r.density_max_kg_m3;
  p.confidence = r.confidence;
  p.rationale = r.rationale;
  p.backend = r.backend;
  return p;
}

void toPriorResponse(const perception::PhysicalPrior& p, EstimatePhysicalPrior::Response* r) {
  r->success = p.backend != "none";
  r->beta = p.beta;
  for (int k = 0; k < 3; ++k)
    r->alpha[k] = p.alpha[k];
  r->density_kg_m3 = p.density_kg_m3;
  r->density_min_kg_m3 = p.density_min_kg_m3;
  r->density_max_kg_m3 = p.density_max_kg_m3;
  r->confidence = static_cast<float>(p.confidence);
  r->rationale = p.rationale;
  r->backend = p.backend;
}

void fillObjectEstimate(const perception::ObjectEstimateData& r, ObjectEstimate* out) {
  const perception::Detection& d = r.detection;
  out->found = d.found;
  out->reason = d.reason;
  out->answered_by = r.answered_by;
  if (!d.found)
    return;
  out->label = d.label;
  out->confidence = static_cast<float>(d.confidence);
  Eigen::Isometry3d T_co = Eigen::Isometry3d::Identity();
  T_co.linear() = d.fit.box.rotation;
  T_co.translation() = d.fit.box.center_m;
  out->pose = toPoseMsg(T_co);
  out->size.x = d.fit.box.size_m.x();
  out->size.y = d.fit.box.size_m.y();
  out->size.z = d.fit.box.size_m.z();
  out->shape = shapeName(d.fit.shape);
  out->density_kg_m3 = r.prior.density_kg_m3;
  out->beta = r.prior.beta;
  for (int k = 0; k < 3; ++k)
    out->alpha[k] = r.prior.alpha[k];
  out->prior_source = r.prior.backend;
  out->mass_kg = r.mass_properties.mass_kg;
  out->mass_stddev_kg = r.mass_stddev_kg;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      out->inertia_kg_m2[3 * i + j] = r.mass_properties.inertia_kg_m2(i, j);
  out->alternatives = d.alternatives;
  for (double a : d.alternative_confidences)
    out->alternative_confidences.push_back(static_cast<float>(a));
}

geometry_msgs::TransformStamped objectTransform(const perception::ObjectEstimateData& r,
                                                const std_msgs::Header& camera,
                                                const std::optional<Eigen::Isometry3d>& T_wc,
                                                const std::string& world_frame) {
  geometry_msgs::TransformStamped t;
  t.header.stamp = camera.stamp;
  t.header.frame_id = T_wc ? world_frame : camera.frame_id;
  t.child_frame_id = "object";
  Eigen::Isometry3d T_co = Eigen::Isometry3d::Identity();
  T_co.linear() = r.detection.fit.box.rotation;
  T_co.translation() = r.detection.fit.box.center_m;
  const geometry_msgs::Pose p = toPoseMsg(T_wc ? *T_wc * T_co : T_co);
  t.transform.translation.x = p.position.x;
  t.transform.translation.y = p.position.y;
  t.transform.translation.z = p.position.z;
  t.transform.rotation = p.orientation;
  return t;
}

namespace {

void setColor(visualization_msgs::Marker* m, float r, float g, float b, float a) {
  m->color.r = r;
  m->color.g = g;
  m->color.b = b;
  m->color.a = a;
}

}  // namespace

visualization_msgs::MarkerArray objectMarkers(const ObjectEstimate& e,
                                              const std::optional<Eigen::Isometry3d>& T_wc,
                                              const std::string& world_frame) {
  visualization_msgs::MarkerArray arr;
  visualization_msgs::Marker clear;
  clear.action = visualization_msgs::Marker::DELETEALL;
  arr.markers.push_back(clear);
  if (!e.found)
    return arr;
  visualization_msgs::Marker box;
  box.header = e.header;
  box.ns = "object_box";
  box.type = shapeMarkerType(e.shape);
  box.pose = e.pose;
  // "Up" for the label: world z, or in the optical frame (z ahead, y down) -y.
  Eigen::Vector3d up = -Eigen::Vector3d::UnitY();
  if (T_wc) {
    box.header.frame_id = world_frame;
    box.pose = toPoseMsg(*T_wc * toIsometry(e.pose));
    up = Eigen::Vector3d::UnitZ();
  }
  box.scale = e.size;
  setColor(&box, 0.1f, 0.8f, 0.3f, 0.6f);
  arr.markers.push_back(box);
  visualization_msgs::Marker com = box;
  com.ns = "object_com";
  com.type = visualization_msgs::Marker::SPHERE;
  com.scale.x = com.scale.y = com.scale.z = 0.04;
  setColor(&com, 1.0f, 0.2f, 0.2f, 1.0f);
  arr.markers.push_back(com);
  visualization_msgs::Marker label = box;
  label.ns = "object_label";
  label.type = visualization_msgs::Marker::TEXT_VIEW_FACING;
  const double half = 0.5 * std::max({e.size.x, e.size.y, e.size.z});
  label.pose.position = toPointMsg(toEigen(box.pose.position) + (half + 0.08) * up);
  label.pose.orientation = geometry_msgs::Quaternion();
  label.pose.orientation.w = 1.0;
  label.scale.x = label.scale.y = 0.0;
  label.scale.z = 0.08;
  setColor(&label, 1.0f, 1.0f, 1.0f, 1.0f);
  char text[160];
  std::snprintf(text, sizeof(text), "%s %s %.0f g (%s)", e.label.c_str(), e.shape.c_str(),
                1000.0 * e.mass_kg, e.prior_source.c_str());
  label.text = text;
  arr.markers.push_back(label);
  return arr;
}

}  // namespace flyaware
