// The core's outputs as the project's messages (and back): one converter per message, so the
// nodes only call them.
#pragma once

#include <nav_msgs/Odometry.h>
#include <sensor_msgs/Imu.h>
#include <sensor_msgs/JointState.h>
#include <visualization_msgs/Marker.h>

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "flyaware/MassEstimate.h"
#include "flyaware/MissionStatus.h"
#include "flyaware/MotorSpeeds.h"
#include "flyaware/SwitchCommand.h"
#include "flyaware/SystemInertia.h"
#include "flyaware/TrajectorySetpoint.h"
#include "flyaware/core/grasp_mission.h"
#include "flyaware/core/min_jerk.h"
#include "flyaware/core/post_grasp_estimator.h"

namespace flyaware {

/// The estimator's inputs from their messages: the IMU (accelerometer and gyro), the motion
/// capture's attitude and body velocity, the ESC's rotor speeds and the arm's joint state.
ImuSample toImuSample(const sensor_msgs::Imu& m);
OdometrySample toOdometrySample(const nav_msgs::Odometry& m);
EscSample toEscSample(const MotorSpeeds& m);
JointSample toJointSample(const sensor_msgs::JointState& m);

/// Four rotor speeds (MotorCommand, MotorSpeeds) as an array; none unless there are four.
std::optional<std::array<double, 4>> fourSpeeds(const std::vector<double>& speed_rad_s);

/// The estimator's mass, grasp state and DOB force (kReleasing reads GRASPED), stamped t.
MassEstimate toMassEstimateMsg(const PostGraspOutput& out, const ros::Time& t);

/// The system inertia and K_k (Eq. 6-8, 14), stamped t, in base_link axes.
SystemInertia toSystemInertiaMsg(const PostGraspOutput::System& sys, const ros::Time& t);

/// The system CoM c_t as an rviz sphere in the manipulator frame (red when loaded).
visualization_msgs::Marker comMarker(const SystemInertia& si, bool loaded);

/// The rviz marker type of a shape name: "cylinder", "sphere", else a cube (a box).
std::int32_t shapeMarkerType(const std::string& shape);

/// rviz text `height_m` above the origin of `frame` (TEXT_VIEW_FACING, 8 cm letters, white).
visualization_msgs::Marker textMarker(const std::string& ns, const std::string& frame,
                                      const ros::Time& stamp, double height_m,
                                      const std::string& text);

/// "K_k 1.21 1.22 1.05, m_t 2.41 kg" for the text over the vehicle.
std::string gainText(const SystemInertia& si);

/// "phase (reason)" of the mission's status, for the text over the vehicle.
std::string phaseText(const MissionStatus& st);

/// A MassEstimate's grasp state as the core's (GRASPED covers the release's persistence).
GraspState graspStateOf(const MassEstimate& m);

/// What the mission reads of the aggregator's estimate: its grasp state, the DOB's vertical
/// force, the actuator fault and whether its inputs were valid.
void takeMassEstimate(const MassEstimate& m, MissionInputs* in);

/// A flat-output reference stamped t in the world frame.
TrajectorySetpoint toSetpointMsg(const FlatSample& s, const ros::Time& t);

MissionStatus toMissionStatusMsg(const MissionStatusData& s);

/// An on/off command taking effect at `at`; follows: another comes before the receiver could
/// act past this one.
SwitchCommand toSwitchCommandMsg(const ros::Time& at, bool on, bool follows);

}  // namespace flyaware
