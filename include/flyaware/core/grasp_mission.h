// The grasp mission (the paper's Task 1 and Table III runs) as a state machine: take off, fly
// to the pre-sensing pose, pre-sense, approach above the object, descend with the suction on
// until the DOB confirms the grasp, lift, hover, transport, place, release, retreat and land.
// Every phase has a timeout; a failure aborts to a hover where the vehicle is, or, at a table
// (descend, grasp, place, release), abort_clearance_m above where it is. ROS-free: the
// mission node feeds it the odometry, the mass estimate and the pre-sensing answer, and sends
// its references and switch commands.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "flyaware/core/delta_kinematics.h"
#include "flyaware/core/min_jerk.h"
#include "flyaware/core/platform_params.h"
#include "flyaware/core/post_grasp.h"

namespace flyaware {

enum class MissionPhase {
  kIdle,
  kTakeoff,
  kGotoPresense,
  kPresense,
  kApproach,
  kDescend,
  kGrasp,
  kLift,
  kHover,
  kTransport,
  kPlace,
  kRelease,
  kRetreat,
  kLand,
  kDone,
  kAbort
};

/// The phase's name as MissionStatus carries it ("goto_presense", ...).
const char* phaseName(MissionPhase phase);

struct GraspMissionParams {
  Eigen::Vector3d presense_position_m{1.97, 0.0, 1.61};  ///< where it hovers to pre-sense
  Eigen::Vector3d place_position_m{8.0, 0.0, 0.75};      ///< where the object's bottom goes
  double takeoff_height_m = 1.0;
  Eigen::Vector2d grasp_offset_m = Eigen::Vector2d::Zero();  ///< off the top's centre [m]
  double cruise_speed_m_s = 1.0;
  double transport_speed_m_s = 4.0;
  double max_accel_m_s2 = 3.0;
  double approach_clearance_m = 0.12;  ///< the suction face this far above the top
  double descend_speed_m_s = 0.1;
  double press_depth_m = 0.01;  ///< the descent's end below the top
  double lift_height_m = 0.3;
  double lift_speed_m_s = 0.3;
  double touch_force_n = 0.5;  ///< the table pushes back: the DOB's upward force [N]
  double hover_s = 3.0;        ///< loaded hover before the transport
  bool transport = true;
  bool land = true;
  bool calibrate_thrust = true;  ///< in-situ c_T on the way to the pre-sensing pose
  double settle_s = 2.0;         ///< hover at the pre-sensing pose before the request
  double phase_timeout_s = 20.0;
  /// In lockstep the pre-sensing answer is taken exactly presense_wait_s after the request,
  /// waited for up to presense_timeout_s; otherwise as soon as it is in.
  bool lockstep = false;
  double presense_wait_s = 0.5;
  double presense_timeout_s = 10.0;
  /// A gap in the odometry longer than odometry_gap_s pauses the mission's clock: the reference
  /// resumes where it stopped instead of jumping ahead along its segment. Longer than
  /// odometry_lost_abort_s (the rate controller's failsafe has held and descended meanwhile): the
  /// mission aborts to a hover where the vehicle is [s].
  double odometry_gap_s = 0.05;
  double odometry_lost_abort_s = 1.0;
  /// The estimator's grasp state free this long while the object should be held: it was lost,
  /// and the mission aborts to a hover [s].
  double object_lost_s = 0.2;
  /// The let-go not confirmed (the estimator's grasp state not free) after this long of valid
  /// estimates since it (a time the estimator holds its estimate, its inputs gone, does not
  /// count): the mission aborts, climbing clear of the table, since with the suction off what
  /// the DOB still shows is no held object (a rotor short of thrust, the table's push) [s].
  double release_confirm_s = 1.5;
  /// At the let-go the suction face rises this far off the object's top, at descend_speed_m_s,
  /// while the release is confirmed [m].
  double release_lift_m = 0.03;
  /// An abort at a table (descend, grasp, place, release) climbs this far, at lift_speed_m_s,
  /// before it hovers [m].
  double abort_clearance_m = 0.3;
  /// Empty when valid, else a message naming the offending key.
  std::string validate() const;
};

/// The pre-sensing answer, with the object's centre in the world (tf's `object`).
struct PresenseAnswer {
  bool found = false;
  std::string reason;
  std::string label;
  double mass_kg = 0.0;
  Eigen::Vector3d center_w = Eigen::Vector3d::Zero();
  double height_m = 0.0;
};

/// What the node's pre-sensing request gives when asked (given how long it may wait [s]).
struct PresensePoll {
  enum class Status { kPending, kAnswered, kFailed } status = Status::kPending;
  PresenseAnswer answer;
  std::string reason;  ///< kFailed: why (service unavailable, no transform)
};

struct MissionInputs {
  double t_s = 0.0;
  Eigen::Vector3d p_w = Eigen::Vector3d::Zero();  ///< vehicle position [m]
  Eigen::Quaterniond q_wb = Eigen::Quaterniond::Identity();
  GraspState grasp_state = GraspState::kFree;  ///< the estimator's (kGrasped while releasing)
  double external_force_z_n = 0.0;             ///< the DOB's, world z [N]
  /// The estimator's inputs were valid (false: it holds its estimate, e.g. the IMU gone).
  bool estimate_valid = true;
  /// "" or the estimator's actuator fault (a rotor short of thrust): the mission aborts to a
  /// hover with it as the reason.
  std::string actuator_fault;
  /// The arm's joint angles of the previous sample (empty: none yet) [rad].
  std::optional<Eigen::Vector3d> theta_rad;
};

/// The mission's state as MissionStatus reports it.
struct MissionStatusData {
  double t_s = 0.0;
  MissionPhase phase = MissionPhase::kIdle;
  double phase_time_s = 0.0;
  bool failed = false;
  std::string reason;  ///< why it aborted, or what the last phase reported
  std::string label;
  double object_mass_kg = 0.0;
  std::string note;  ///< in MissionOutput::entered: the note given on entering
};

enum class MissionSwitch { kSuction, kCalibrate, kAttach };

struct MissionOutput {
  FlatSample reference;
  /// Switches commanded in this step, in order.
  std::vector<std::pair<MissionSwitch, bool>> commanded;
  bool request_presense = false;           ///< ask for the object in a frame from now on
  std::vector<MissionStatusData> entered;  ///< phases entered in this step
};

class GraspMission {
 public:
  /// params must be valid (validate()).
  GraspMission(const PlatformParams& platform, const GraspMissionParams& params);

  /// One odometry sample; poll answers the pre-sensing request while in kPresense.
  MissionOutput step(const MissionInputs& in,
                     const std::function<PresensePoll(double wait_s)>& poll);

  MissionPhase phase() const { return phase_; }
  MissionStatusData status() const;
  /// The switch's state (empty: not commanded yet; in lockstep all start off).
  std::optional<bool> switchState(MissionSwitch s) const { return switches_[static_cast<int>(s)]; }

 private:
  struct Row {
    MissionPhase from;
    bool (GraspMission::*when)() const;
    void (GraspMission::*then)();
  };
  static const Row kTable[];

  double inPhase() const { return now_ - phase_start_; }
  bool segmentDone() const { return now_ - seg_start_ >= seg_.duration(); }
  bool settledFor(double s) const { return now_ - seg_start_ > seg_.duration() + s; }
  bool arrived(double tol) const { return segmentDone() && (pos_ - seg_.end()).norm() < tol; }
  void enter(MissionPhase phase, const std::string& note = "");
  void moveTo(const Eigen::Vector3d& to, double v_max);
  /// Aborts with `why` (and where it hovers appended): where the vehicle is, or, at a table and
  /// with the odometry live, abort_clearance_m above it.
  void abort(const std::string& why, bool odometry_live = true);
  bool atTable() const;
  /// The phase table (kTable) and the phase timeout for this step; gap: time since the last step.
  void transition(double gap);
  void command(MissionSwitch s, bool on);
  void suction(bool on);
  std::optional<Eigen::Vector3d> eeOffset() const;
  void usePresense(const PresenseAnswer& e);

  // The transition table's conditions and actions, one pair per row.
  bool always() const { return true; }
  bool takeoffReached() const { return arrived(0.1); }
  bool presensePoseSettled() const { return arrived(0.05) && settledFor(p_.settle_s); }
  bool aboveObjectSettled() const { return arrived(0.03) && settledFor(1.0); }
  bool touched() const;
  bool graspConfirmed() const { return in_.grasp_state == GraspState::kGrasped; }
  bool liftedWithoutLoad() const { return segmentDone() && settledFor(1.0); }
  bool hoverDone() const { return inPhase() >= p_.hover_s; }
  /// The estimator has seen no load for object_lost_s while the object should be held (lift,
  /// hover, transport): a moment of "free" (an estimator restarting) is not a loss.
  bool objectLost() const { return free_for_ >= p_.object_lost_s; }
  bool abovePlaceSettled() const { return arrived(0.1) && settledFor(1.0); }
  bool placedSettled() const { return segmentDone() && settledFor(0.5); }
  bool released() const { return in_.grasp_state == GraspState::kFree; }
  bool releaseUnconfirmed() const { return release_valid_s_ > p_.release_confirm_s; }
  bool landingDescentDue() const { return segmentDone() && ref_.p.z() > 0.3; }
  void gotoPresense();
  void startPresense();
  void pollPresense();
  void descend();
  void grasp();
  void lift() { enter(MissionPhase::kLift); }
  void abortNoGrasp();
  void abortObjectLost();
  void abortReleaseUnconfirmed();
  void hover() { enter(MissionPhase::kHover); }
  void transportOrDone();
  void place();
  void release();
  void retreat();
  void landOrDone();
  void descendToFloor();
  void landed();

  PlatformParams platform_;
  GraspMissionParams p_;
  DeltaKinematics kinematics_;
  MissionInputs in_;
  Eigen::Vector3d pos_ = Eigen::Vector3d::Zero();  ///< the vehicle's, this sample
  double now_ = 0.0;
  std::optional<double> last_t_;  // the previous sample's time
  double period_ = 0.0;           // the odometry's spacing (the last gap up to odometry_gap_s)
  double free_for_ = 0.0;         // how long the estimator's grasp state has been free [s]
  double release_valid_s_ = 0.0;  // time of valid estimates in the release phase [s]
  MissionPhase phase_ = MissionPhase::kIdle;
  std::string note_, label_;
  bool failed_ = false;
  double phase_start_ = 0.0, seg_start_ = 0.0, presense_request_t_ = 0.0;
  FlatSample ref_;
  MinJerkSegment seg_;
  Eigen::Vector3d object_top_ = Eigen::Vector3d::Zero(), ee_offset_ = Eigen::Vector3d::Zero();
  double object_h_ = 0.0, object_mass_ = 0.0;
  std::optional<bool> switches_[3];
  MissionOutput* out_ = nullptr;  // the step's output, while it runs
  const std::function<PresensePoll(double)>* poll_ = nullptr;
  bool presense_pending_ = false;
};

}  // namespace flyaware
