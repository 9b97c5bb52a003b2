#include "flyaware/core/grasp_mission.h"

#include <algorithm>
#include <cmath>

namespace flyaware {

const char* phaseName(MissionPhase phase) {
  switch (phase) {
    case MissionPhase::kIdle:
      return "idle";
    case MissionPhase::kTakeoff:
      return "takeoff";
    case MissionPhase::kGotoPresense:
      return "goto_presense";
    case MissionPhase::kPresense:
      return "presense";
    case MissionPhase::kApproach:
      return "approach";
    case MissionPhase::kDescend:
      return "descend";
    case MissionPhase::kGrasp:
      return "grasp";
    case MissionPhase::kLift:
      return "lift";
    case MissionPhase::kHover:
      return "hover";
    case MissionPhase::kTransport:
      return "transport";
    case MissionPhase::kPlace:
      return "place";
    case MissionPhase::kRelease:
      return "release";
    case MissionPhase::kRetreat:
      return "retreat";
    case MissionPhase::kLand:
      return "land";
    case MissionPhase::kDone:
      return "done";
    case MissionPhase::kAbort:
      return "abort";
  }
  return "unknown";
}

std::string GraspMissionParams::validate() const {
  const auto positive = [](double v) { return std::isfinite(v) && v > 0.0; };
  const auto nonneg = [](double v) { return std::isfinite(v) && v >= 0.0; };
  if (!presense_position_m.allFinite())
    return "presense_position must be three finite numbers [m]";
  if (!place_position_m.allFinite())
    return "place_position must be three finite numbers [m]";
  if (!grasp_offset_m.allFinite())
    return "grasp_offset_m must be two finite numbers [m]";
  if (!nonneg(takeoff_height_m))
    return "takeoff_height_m must be a non-negative number";
  if (!positive(cruise_speed_m_s))
    return "cruise_speed_m_s must be a positive number";
  if (!positive(transport_speed_m_s))
    return "transport_speed_m_s must be a positive number";
  if (!positive(max_accel_m_s2))
    return "max_accel_m_s2 must be a positive number";
  if (!nonneg(approach_clearance_m))
    return "approach_clearance_m must be a non-negative number";
  if (!positive(descend_speed_m_s))
    return "descend_speed_m_s must be a positive number";
  if (!nonneg(press_depth_m))
    return "press_depth_m must be a non-negative number";
  if (!nonneg(lift_height_m))
    return "lift_height_m must be a non-negative number";
  if (!positive(lift_speed_m_s))
    return "lift_speed_m_s must be a positive number";
  if (!positive(touch_force_n))
    return "touch_force_n must be a positive number";
  if (!nonneg(hover_s))
    return "hover_s must be a non-negative number";
  if (!nonneg(settle_s))
    return "settle_s must be a non-negative number";
  if (!positive(phase_timeout_s))
    return "phase_timeout_s must be a positive number";
  if (!nonneg(presense_wait_s))
    return "presense_wait_s must be a non-negative number";
  if (!positive(presense_timeout_s))
    return "presense_timeout_s must be a positive number";
  if (!nonneg(object_lost_s))
    return "object_lost_s must be a non-negative number";
  if (!positive(release_confirm_s))
    return "release_confirm_s must be a positive number";
  if (!nonneg(release_lift_m))
    return "release_lift_m must be a non-negative number";
  if (!nonneg(abort_clearance_m))
    return "abort_clearance_m must be a non-negative number";
  if (!positive(odometry_gap_s) || !positive(odometry_lost_abort_s) ||
      odometry_lost_abort_s < odometry_gap_s)
    return "odometry_gap_s and odometry_lost_abort_s must be positive numbers, the first not "
           "above the second";
  return {};
}

// One row per transition: in phase `from`, the first row whose condition holds acts. Each
// phase also times out after phase_timeout_s beyond its segment (step()).
const GraspMission::Row GraspMission::kTable[] = {
    {MissionPhase::kTakeoff, &GraspMission::takeoffReached, &GraspMission::gotoPresense},
    {MissionPhase::kGotoPresense, &GraspMission::presensePoseSettled, &GraspMission::startPresense},
    {MissionPhase::kPresense, &GraspMission::always, &GraspMission::pollPresense},
    {MissionPhase::kApproach, &GraspMission::aboveObjectSettled, &GraspMission::descend},
    {MissionPhase::kDescend, &GraspMission::touched, &GraspMission::grasp},
    {MissionPhase::kGrasp, &GraspMission::graspConfirmed, &GraspMission::lift},
    {MissionPhase::kGrasp, &GraspMission::liftedWithoutLoad, &GraspMission::abortNoGrasp},
    {MissionPhase::kLift, &GraspMission::objectLost, &GraspMission::abortObjectLost},
    {MissionPhase::kLift, &GraspMission::segmentDone, &GraspMission::hover},
    {MissionPhase::kHover, &GraspMission::objectLost, &GraspMission::abortObjectLost},
    {MissionPhase::kHover, &GraspMission::hoverDone, &GraspMission::transportOrDone},
    {MissionPhase::kTransport, &GraspMission::objectLost, &GraspMission::abortObjectLost},
    {MissionPhase::kTransport, &GraspMission::abovePlaceSettled, &GraspMission::place},
    {MissionPhase::kPlace, &GraspMission::placedSettled, &GraspMission::release},
    {MissionPhase::kRelease, &GraspMission::released, &GraspMission::retreat},
    {MissionPhase::kRelease, &GraspMission::releaseUnconfirmed,
     &GraspMission::abortReleaseUnconfirmed},
    {MissionPhase::kRetreat, &GraspMission::segmentDone, &GraspMission::landOrDone},
    {MissionPhase::kLand, &GraspMission::landingDescentDue, &GraspMission::descendToFloor},
    {MissionPhase::kLand, &GraspMission::segmentDone, &GraspMission::landed},
};

GraspMission::GraspMission(const PlatformParams& platform, const GraspMissionParams& params)
    : platform_(platform), p_(params), kinematics_(platform.delta) {
  if (p_.lockstep)  // the switches go out from the first sample, off as their receivers start
    for (auto& s : switches_)
      s = false;
}

MissionOutput GraspMission::step(const MissionInputs& in,
                                 const std::function<PresensePoll(double)>& poll) {
  MissionOutput out;
  out_ = &out;
  poll_ = &poll;
  in_ = in;
  pos_ = in.p_w;
  now_ = in.t_s;
  const double gap = last_t_ ? now_ - *last_t_ : 0.0;
  last_t_ = now_;
  bool lost = false;  // odometry lost for too long: aborted, no other transition this step
  if (gap > p_.odometry_gap_s) {
    // The mission's clock stood still over the gap: every timer moves on by it (less one period).
    const double paused = gap - period_;
    phase_start_ += paused;
    seg_start_ += paused;
    presense_request_t_ += paused;
    if (gap > p_.odometry_lost_abort_s && phase_ != MissionPhase::kIdle &&
        phase_ != MissionPhase::kDone && phase_ != MissionPhase::kAbort) {
      abort("odometry lost for " + std::to_string(gap).substr(0, 4) + " s", false);
      lost = true;
    }
  } else if (gap > 0.0) {
    period_ = gap;
  }
  if (!lost)
    transition(gap);
  ref_ = seg_.at(now_ - seg_start_);
  out.reference = ref_;
  out_ = nullptr;
  poll_ = nullptr;
  return out;
}

void GraspMission::transition(double gap) {
  free_for_ = in_.grasp_state == GraspState::kFree ? free_for_ + gap : 0.0;
  if (phase_ != MissionPhase::kRelease)
    release_valid_s_ = 0.0;
  else if (in_.estimate_valid)
    release_valid_s_ += gap;
  if (phase_ == MissionPhase::kIdle) {
    ref_.p = pos_;
    seg_ = MinJerkSegment(pos_, pos_ + Eigen::Vector3d(0, 0, p_.takeoff_height_m),
                          p_.cruise_speed_m_s, p_.max_accel_m_s2);
    seg_start_ = now_;
    enter(MissionPhase::kTakeoff);
  }
  const bool flying = phase_ != MissionPhase::kDone && phase_ != MissionPhase::kAbort;
  if (flying && !in_.actuator_fault.empty()) {
    abort(in_.actuator_fault);
    return;
  }
  const double T = inPhase();
  if (flying && T > p_.phase_timeout_s + seg_.duration()) {
    abort(std::string(phaseName(phase_)) + " timed out after " + std::to_string(T).substr(0, 5) +
          " s");
    return;
  }
  for (const Row& r : kTable)
    if (r.from == phase_ && (this->*r.when)()) {
      (this->*r.then)();
      return;
    }
}

MissionStatusData GraspMission::status() const {
  MissionStatusData st;
  st.t_s = now_;
  st.phase = phase_;
  st.phase_time_s = inPhase();
  st.failed = failed_;
  st.reason = note_;
  st.label = label_;
  st.object_mass_kg = object_mass_;
  return st;
}

void GraspMission::enter(MissionPhase phase, const std::string& note) {
  phase_ = phase;
  phase_start_ = now_;
  if (!note.empty())
    note_ = note;
  MissionStatusData st = status();
  st.note = note;
  if (out_)
    out_->entered.push_back(st);
}

// A segment from the current reference to `to`.
void GraspMission::moveTo(const Eigen::Vector3d& to, double v_max) {
  seg_ = MinJerkSegment(ref_.p, to, v_max, p_.max_accel_m_s2);
  seg_start_ = now_;
}

bool GraspMission::atTable() const {
  return phase_ == MissionPhase::kDescend || phase_ == MissionPhase::kGrasp ||
         phase_ == MissionPhase::kPlace || phase_ == MissionPhase::kRelease;
}

void GraspMission::abort(const std::string& why, bool odometry_live) {
  failed_ = true;
  const bool climb = odometry_live && atTable() && p_.abort_clearance_m > 0.0;
  const Eigen::Vector3d to = pos_ + Eigen::Vector3d(0.0, 0.0, climb ? p_.abort_clearance_m : 0.0);
  seg_ = MinJerkSegment(pos_, to, p_.lift_speed_m_s, p_.max_accel_m_s2);
  seg_start_ = now_;
  enter(MissionPhase::kAbort,
        why + (climb ? ": climbing " + std::to_string(p_.abort_clearance_m).substr(0, 4) +
                           " m clear of the table, then hovering"
                     : ": hovering where it is"));
}

void GraspMission::command(MissionSwitch s, bool on) {
  switches_[static_cast<int>(s)] = on;
  if (out_)
    out_->commanded.emplace_back(s, on);
}

// Letting go also ends the "attached" the touch announced.
void GraspMission::suction(bool on) {
  command(MissionSwitch::kSuction, on);
  if (!on)
    command(MissionSwitch::kAttach, false);
}

// End effector minus vehicle position in world (arm held still during the mission): the
// forward kinematics (Eq. 2a) of the previous sample's joint state, turned by this sample's
// attitude (^B p_E: M and B axes are aligned).
std::optional<Eigen::Vector3d> GraspMission::eeOffset() const {
  if (!in_.theta_rad)
    return std::nullopt;
  const Result<Eigen::Vector3d> p_m_e = kinematics_.forward(*in_.theta_rad);
  if (!p_m_e)
    return std::nullopt;
  return Eigen::Vector3d(in_.q_wb * (*p_m_e - platform_.p_mb_m));
}

void GraspMission::gotoPresense() {
  moveTo(p_.presense_position_m, p_.cruise_speed_m_s);
  // In-situ c_T calibration (paper Sec. III-B) while the vehicle hovers with nothing held;
  // the calibrator itself keeps to the hover windows.
  command(MissionSwitch::kCalibrate, p_.calibrate_thrust);
  enter(MissionPhase::kGotoPresense);
}

void GraspMission::startPresense() {
  enter(MissionPhase::kPresense);
  // The c_T calibration of the unloaded hover ran on the way; freeze it before the grasp.
  command(MissionSwitch::kCalibrate, false);
  presense_request_t_ = now_;
  presense_pending_ = true;
  out_->request_presense = true;
}

// In lockstep the answer is taken exactly presense_wait_s after the request: before that the
// vehicle hovers; at that sample the node (so the simulator) waits until it is in.
void GraspMission::pollPresense() {
  if (!presense_pending_)
    return;
  const bool due = now_ - presense_request_t_ >= p_.presense_wait_s;
  if (p_.lockstep && !due)
    return;
  const PresensePoll r = (*poll_)(p_.lockstep ? p_.presense_timeout_s : 0.0);
  if (r.status == PresensePoll::Status::kPending) {
    if (p_.lockstep || now_ - presense_request_t_ > p_.presense_timeout_s)
      abort("pre-sensing did not answer within " + std::to_string(p_.presense_timeout_s) + " s");
    return;
  }
  presense_pending_ = false;
  if (r.status == PresensePoll::Status::kFailed) {
    if (r.answer.found) {
      label_ = r.answer.label;
      object_mass_ = r.answer.mass_kg;
    }
    abort(r.reason);
    return;
  }
  usePresense(r.answer);
}

void GraspMission::usePresense(const PresenseAnswer& e) {
  if (!e.found) {
    abort("pre-sensing found nothing: " + e.reason);
    return;
  }
  label_ = e.label;
  object_mass_ = e.mass_kg;
  object_top_ = Eigen::Vector3d(e.center_w.x(), e.center_w.y(), e.center_w.z() + 0.5 * e.height_m) +
                Eigen::Vector3d(p_.grasp_offset_m.x(), p_.grasp_offset_m.y(), 0.0);
  object_h_ = e.height_m;
  const std::optional<Eigen::Vector3d> off = eeOffset();
  if (!off) {
    abort("no end-effector position (no joint state, or its forward kinematics failed)");
    return;
  }
  ee_offset_ = *off;
  // The vehicle target puts the suction face `clearance` above the top.
  const Eigen::Vector3d above =
      object_top_ - ee_offset_ +
      Eigen::Vector3d(0, 0, platform_.suction_depth_m + p_.approach_clearance_m);
  moveTo(above, p_.cruise_speed_m_s);
  enter(MissionPhase::kApproach, label_ + ", " + std::to_string(object_mass_).substr(0, 5) + " kg");
}

void GraspMission::descend() {
  suction(true);
  const Eigen::Vector3d down = object_top_ - ee_offset_ +
                               Eigen::Vector3d(0, 0, platform_.suction_depth_m - p_.press_depth_m);
  seg_ = MinJerkSegment(ref_.p, down, p_.descend_speed_m_s, 0.5);
  seg_start_ = now_;
  enter(MissionPhase::kDescend);
}

bool GraspMission::touched() const {
  return in_.external_force_z_n > p_.touch_force_n ||
         (segmentDone() && inPhase() > seg_.duration() + 0.3);
}

// Pressed onto the top with the suction on: lift slowly; the load shows once the object leaves
// the table, and the estimator's DOB confirms the grasp. Until then the estimator may stand the
// pre-sensed payload in for it (prior_at_attach).
void GraspMission::grasp() {
  command(MissionSwitch::kAttach, true);
  moveTo(ref_.p + Eigen::Vector3d(0, 0, p_.lift_height_m), p_.lift_speed_m_s);
  enter(MissionPhase::kGrasp);
}

void GraspMission::abortObjectLost() {
  abort(std::string("the object was lost in ") + phaseName(phase_) +
        " (the load left the vehicle)");
}

void GraspMission::abortReleaseUnconfirmed() {
  abort("the release is not confirmed " + std::to_string(p_.release_confirm_s).substr(0, 4) +
        " s after the let-go (the DOB still shows a load)");
}

void GraspMission::abortNoGrasp() {
  abort("no grasp: the DOB saw no load after lifting " +
        std::to_string(p_.lift_height_m).substr(0, 4) + " m");
}

void GraspMission::transportOrDone() {
  if (!p_.transport) {
    enter(MissionPhase::kDone, "holding the object in hover");
    return;
  }
  const Eigen::Vector3d above_place =
      p_.place_position_m - ee_offset_ +
      Eigen::Vector3d(0, 0, platform_.suction_depth_m + object_h_ + p_.approach_clearance_m + 0.1);
  moveTo(Eigen::Vector3d(above_place.x(), above_place.y(), std::max(above_place.z(), ref_.p.z())),
         p_.transport_speed_m_s);
  enter(MissionPhase::kTransport);
}

void GraspMission::place() {
  moveTo(p_.place_position_m - ee_offset_ +
             Eigen::Vector3d(0, 0, platform_.suction_depth_m + object_h_ + 0.01),
         0.2);
  enter(MissionPhase::kPlace);
}

void GraspMission::release() {
  suction(false);
  // Off the object's top while the let-go is confirmed: the cup no longer presses on it.
  moveTo(ref_.p + Eigen::Vector3d(0.0, 0.0, p_.release_lift_m), p_.descend_speed_m_s);
  enter(MissionPhase::kRelease);
}

void GraspMission::retreat() {
  moveTo(ref_.p + Eigen::Vector3d(0, 0, 0.3), 0.3);
  enter(MissionPhase::kRetreat);
}

void GraspMission::landOrDone() {
  if (!p_.land) {
    enter(MissionPhase::kDone, "placed");
    return;
  }
  // Back off the table, then down to the floor (the legs touch at a base height of 0.22 m).
  seg_ = MinJerkSegment(ref_.p, ref_.p - Eigen::Vector3d(1.5, 0.0, 0.0), p_.cruise_speed_m_s,
                        p_.max_accel_m_s2);
  seg_start_ = now_;
  enter(MissionPhase::kLand);
}

void GraspMission::descendToFloor() {
  moveTo(Eigen::Vector3d(ref_.p.x(), ref_.p.y(), 0.25), 0.4);
}

void GraspMission::landed() {
  suction(false);
  enter(MissionPhase::kDone, "placed and landed");
}

}  // namespace flyaware
