#include "flyaware/ros/message_conversions.h"

#include <cstdio>

#include "flyaware/ros/conversions.h"

namespace flyaware {

ImuSample toImuSample(const sensor_msgs::Imu& m) {
  return ImuSample{toNs(m.header.stamp), toEigen(m.linear_acceleration),
                   toEigen(m.angular_velocity)};
}

OdometrySample toOdometrySample(const nav_msgs::Odometry& m) {
  OdometrySample s;
  s.stamp_ns = toNs(m.header.stamp);
  s.q_wb = toEigen(m.pose.pose.orientation);
  s.velocity_b = toEigen(m.twist.twist.linear);
  return s;
}

EscSample toEscSample(const MotorSpeeds& m) {
  return EscSample{toNs(m.header.stamp), m.speed_rad_s};
}

JointSample toJointSample(const sensor_msgs::JointState& m) {
  return JointSample{m.position, m.velocity};
}

std::optional<std::array<double, 4>> fourSpeeds(const std::vector<double>& v) {
  if (v.size() != 4)
    return std::nullopt;
  return std::array<double, 4>{v[0], v[1], v[2], v[3]};
}

MassEstimate toMassEstimateMsg(const PostGraspOutput& out, const ros::Time& t) {
  MassEstimate me;
  me.header.stamp = t;
  me.header.frame_id = "world";
  const bool holding =
      out.grasp_state == GraspState::kGrasped || out.grasp_state == GraspState::kReleasing;
  me.grasp_state = holding ? MassEstimate::GRASPED
                           : (out.grasp_state == GraspState::kContact ? MassEstimate::CONTACT
                                                                      : MassEstimate::FREE);
  me.mass_kg = out.object_mass_kg;
  me.external_force_n = toVector3Msg(out.external_force_n);
  me.thrust_coefficient = out.thrust_coefficient;
  me.converged = out.converged;
  me.inputs_valid = out.inputs_valid;
  me.rotor_speeds_modelled = out.rotor_speeds_modelled;
  me.thrust_loss_shift_nm = out.thrust_loss.shift_nm.norm();
  me.actuator_fault = out.thrust_loss.describe();
  return me;
}

SystemInertia toSystemInertiaMsg(const PostGraspOutput::System& sys, const ros::Time& t) {
  SystemInertia si;
  si.header.stamp = t;
  si.header.frame_id = "base_link";
  constexpr std::uint8_t kStage[] = {SystemInertia::UNLOADED, SystemInertia::PRESENSED,
                                     SystemInertia::GRASPED, SystemInertia::ADAPTED};
  si.stage = kStage[static_cast<int>(sys.stage)];
  si.mass_kg = sys.model.system.mass_kg;
  si.com_m = toPointMsg(sys.model.system.com_m_m);
  toArray9(sys.model.system.inertia_kg_m2, &si.inertia_kg_m2);
  toArray9(sys.model.gain.K_k, &si.K_k);
  si.K_k_diag = toVector3Msg(sys.model.gain.diag);
  si.clamped = sys.model.gain.clamped;
  si.object_mass_kg = sys.payload_mass_kg;
  si.disturbance_force_n = toVector3Msg(sys.disturbance_force_n);
  for (int i = 0; i < 4; ++i)
    si.rotor_speed_scale[i] = sys.rotor_speed_scale[i];
  return si;
}

visualization_msgs::Marker comMarker(const SystemInertia& si, bool loaded) {
  visualization_msgs::Marker mk;
  mk.header.stamp = si.header.stamp;
  mk.header.frame_id = "manipulator";
  mk.ns = "system_com";
  mk.type = visualization_msgs::Marker::SPHERE;
  mk.action = visualization_msgs::Marker::ADD;
  mk.pose.position = si.com_m;
  mk.pose.orientation.w = 1.0;
  mk.scale.x = mk.scale.y = mk.scale.z = 0.1;
  mk.color.r = loaded ? 1.0f : 0.2f;
  mk.color.g = loaded ? 0.3f : 0.8f;
  mk.color.b = 0.2f;
  mk.color.a = 0.9f;
  return mk;
}

std::int32_t shapeMarkerType(const std::string& shape) {
  return shape == "cylinder" ? visualization_msgs::Marker::CYLINDER
         : shape == "sphere" ? visualization_msgs::Marker::SPHERE
                             : visualization_msgs::Marker::CUBE;
}

visualization_msgs::Marker textMarker(const std::string& ns, const std::string& frame,
                                      const ros::Time& stamp, double height_m,
                                      const std::string& text) {
  visualization_msgs::Marker mk;
  mk.header.stamp = stamp;
  mk.header.frame_id = frame;
  mk.ns = ns;
  mk.type = visualization_msgs::Marker::TEXT_VIEW_FACING;
  mk.action = visualization_msgs::Marker::ADD;
  mk.pose.position.z = height_m;
  mk.pose.orientation.w = 1.0;
  mk.scale.z = 0.08;
  mk.color.r = mk.color.g = mk.color.b = mk.color.a = 1.0f;
  mk.text = text;
  return mk;
}

std::string gainText(const SystemInertia& si) {
  char text[96];
  std::snprintf(text, sizeof(text), "K_k %.2f %.2f %.2f, m_t %.2f kg", si.K_k_diag.x, si.K_k_diag.y,
                si.K_k_diag.z, si.mass_kg);
  return text;
}

std::string phaseText(const MissionStatus& st) {
  return st.reason.empty() ? st.phase : st.phase + " (" + st.reason + ")";
}

GraspState graspStateOf(const MassEstimate& m) {
  return m.grasp_state == MassEstimate::GRASPED   ? GraspState::kGrasped
         : m.grasp_state == MassEstimate::CONTACT ? GraspState::kContact
                                                  : GraspState::kFree;
}

void takeMassEstimate(const MassEstimate& m, MissionInputs* in) {
  in->grasp_state = graspStateOf(m);
  in->external_force_z_n = m.external_force_n.z;
  in->actuator_fault = m.actuator_fault;
  in->estimate_valid = m.inputs_valid;
}

TrajectorySetpoint toSetpointMsg(const FlatSample& s, const ros::Time& t) {
  TrajectorySetpoint sp;
  sp.header.stamp = t;
  sp.header.frame_id = "world";
  sp.position_m = toPointMsg(s.p);
  sp.velocity_m_s = toVector3Msg(s.v);
  sp.acceleration_m_s2 = toVector3Msg(s.a);
  sp.jerk_m_s3 = toVector3Msg(s.j);
  return sp;
}

MissionStatus toMissionStatusMsg(const MissionStatusData& s) {
  MissionStatus st;
  st.header.stamp = ros::Time(s.t_s);
  st.phase = phaseName(s.phase);
  st.phase_time_s = s.phase_time_s;
  st.failed = s.failed;
  st.reason = s.reason;
  st.object_label = s.label;
  st.object_mass_kg = s.object_mass_kg;
  return st;
}

SwitchCommand toSwitchCommandMsg(const ros::Time& at, bool on, bool follows) {
  SwitchCommand c;
  c.header.stamp = at;
  c.on = on;
  c.follows = follows;
  return c;
}

}  // namespace flyaware
