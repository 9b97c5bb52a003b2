#include "flyaware/core/post_grasp_estimator.h"

#include <algorithm>
#include <cmath>

namespace flyaware {

double stampSeconds(StampNs ns) {
  // ros::Time and ros::Duration: sec + 1e-9 nsec, nsec in [0, 1e9).
  StampNs sec = ns / 1000000000;
  StampNs nsec = ns % 1000000000;
  if (nsec < 0) {
    nsec += 1000000000;
    --sec;
  }
  return static_cast<double>(sec) + 1e-9 * static_cast<double>(nsec);
}

std::string PostGraspEstimatorParams::validate() const {
  // The messages name the keys as in config/onboard.yaml's inertia_aggregator section.
  if (!(std::isfinite(thrust_coefficient) && thrust_coefficient >= 0.0))
    return "thrust_coefficient must be a positive number (0: the platform's)";
  if (!(grasp.grasp_threshold_n > 0.0 && std::isfinite(grasp.grasp_threshold_n)))
    return "grasp_threshold_n must be a positive number";
  if (!(grasp.release_threshold_n >= 0.0 && grasp.release_threshold_n < grasp.grasp_threshold_n))
    return "release_threshold_n must lie in [0, grasp_threshold_n)";
  if (!(grasp.hold_time_s >= 0.0 && std::isfinite(grasp.hold_time_s)))
    return "grasp_hold_s must be a non-negative number";
  if (!(std::isfinite(dobm_gain) && dobm_gain > 0.0))
    return "dobm_gain must be a positive number";
  if (!(fusion.process_noise_kg2_s >= 0.0 && std::isfinite(fusion.process_noise_kg2_s)))
    return "fusion_process_noise_kg2_s must be a non-negative number";
  if (!(fusion.hold_arm_speed_rad_s > 0.0 && std::isfinite(fusion.hold_arm_speed_rad_s)))
    return "fusion_hold_arm_speed_rad_s must be a positive number";
  if (!(fusion.hold_settle_s >= 0.0 && std::isfinite(fusion.hold_settle_s)))
    return "fusion_hold_settle_s must be a non-negative number";
  if (std::string e = fusion.validate(); !e.empty())
    return e;
  if (!(no_prior_depth_m > 0.0 && no_prior_depth_m < 1.0))
    return "no_prior_depth_m must be in (0, 1) m";
  if (!(std::isfinite(stale_after_s) && stale_after_s > 0.0))
    return "stale_after_s must be a positive number";
  if (!(std::isfinite(attach_timeout_s) && attach_timeout_s > 0.0))
    return "attach_timeout_s must be a positive number";
  if (std::string e = accel_filter.validate(); !e.empty())
    return "accel_filter_" + e;
  if (std::string e = governor.validate(); !e.empty())
    return e;
  if (std::string e = thrust_loss.validate(); !e.empty())
    return e;
  return com_offset.validate();
}

namespace {

ThrustLossParams withLevers(ThrustLossParams p, const MixerParams& mixer) {
  p.arm_xy_m = mixer.arm_xy_m;
  return p;
}

MassObserverParams dobmParams(const PlatformParams& platform, double gain) {
  MassObserverParams p;
  p.mass_kg = platform.mass_kg;
  p.gain = gain;
  return p;
}

ExternalForceParams forceParams(const PlatformParams& platform, double c_T) {
  ExternalForceParams p;
  p.mass_kg = platform.mass_kg;
  p.thrust_coefficient = c_T;
  return p;
}

MassFusionParams fusionParams(const PlatformParams& platform, MassFusionParams p) {
  p.mass_kg = platform.mass_kg;
  return p;
}

double startingThrustCoefficient(const PlatformParams& platform,
                                 const PostGraspEstimatorParams& p) {
  return p.thrust_coefficient > 0.0 ? p.thrust_coefficient : platform.thrust_coefficient;
}

ThrustCalibrationParams calibrationParams(const PlatformParams& platform) {
  ThrustCalibrationParams p;
  p.mass_kg = platform.mass_kg;
  return p;
}

}  // namespace

Result<PayloadPrior> payloadPrior(double mass_kg, const Eigen::Vector3d& lwh, ShapeClass shape,
                                  double suction_depth_m) {
  if (!(mass_kg > 0.0 && std::isfinite(mass_kg)))
    return makeError(ErrorCode::kInvalidArgument, "the prior mass must be a positive number");
  Result<ShapeFactors> f = analyticShapeFactors(shape, lwh);
  if (!f)
    return f.error();
  Result<ObjectPrior> prior = objectPrior(lwh, mass_kg / (f->beta * lwh.prod()), f->beta, f->alpha);
  if (!prior)
    return prior.error();
  PayloadPrior out;
  out.mass_kg = prior->mass_kg;
  out.mass_stddev_kg = 0.25 * out.mass_kg;
  out.inertia_kg_m2 = prior->inertia_kg_m2;
  out.p_eo_m = Eigen::Vector3d(0.0, 0.0, -(suction_depth_m + 0.5 * lwh.z()));
  return out;
}

PostGraspEstimator::PostGraspEstimator(const PlatformParams& platform,
                                       const PostGraspEstimatorParams& params,
                                       const MixerParams& mixer)
    : platform_(platform),
      p_(params),
      model_(platform),
      dob_(forceParams(platform, startingThrustCoefficient(platform, params))),
      grasp_(params.grasp),
      mass_obs_(dobmParams(platform, params.dobm_gain)),
      fusion_(fusionParams(platform, params.fusion)),
      com_(params.com_offset),
      calibrator_(calibrationParams(platform), startingThrustCoefficient(platform, params)),
      mixer_(mixer),
      accel_lp_(params.accel_filter),
      governor_(params.governor),
      thrust_loss_(withLevers(params.thrust_loss, mixer)) {}

void PostGraspEstimator::setPrior(const PayloadPrior& prior) {
  prior_mass_ = prior.mass_kg;
  prior_stddev_ = prior.mass_stddev_kg > 0.0 ? prior.mass_stddev_kg : 0.25 * prior.mass_kg;
  prior_inertia_ = prior.inertia_kg_m2;
  p_eo_ = prior.p_eo_m;
  have_prior_ = true;
}

void PostGraspEstimator::takeObjectEstimate(bool found, double mass_kg, double mass_stddev_kg,
                                            const Eigen::Matrix3d& inertia_kg_m2, double height_m) {
  if (!p_.use_object_estimate || !found || !(mass_kg > 0.0))
    return;
  PayloadPrior prior;
  prior.mass_kg = mass_kg;
  prior.mass_stddev_kg = mass_stddev_kg;
  prior.inertia_kg_m2 = inertia_kg_m2;
  prior.p_eo_m = Eigen::Vector3d(0.0, 0.0, -(platform_.suction_depth_m + 0.5 * height_m));
  setPrior(prior);
}

double PostGraspEstimator::objectMass() const {
  if (!p_.adapt_mass && have_prior_)
    return prior_mass_;
  return p_.fuse_prior ? fusion_.mass() : mass_obs_.mass();
}

ImuSample PostGraspEstimator::prefilterImu(const ImuSample& imu) {
  ImuSample out = imu;
  if (accel_lp_.started() && imu.stamp_ns <= last_imu_ns_) {
    // A sample again (the simulator repeats its first tick until every node is up) or an older
    // one: not a new sample, so the filter's state does not depend on how often it came.
    out.specific_force_b = accel_lp_.output();
    return out;
  }
  const double gap_s = 5.0 / p_.accel_filter.sample_rate_hz;
  if (accel_lp_.started() && stampSeconds(imu.stamp_ns - last_imu_ns_) > gap_s)
    accel_lp_.reset(imu.specific_force_b);
  if (accel_lp_.update(imu.specific_force_b)) {
    last_imu_ns_ = imu.stamp_ns;
    out.specific_force_b = accel_lp_.output();
  }
  return out;
}

PostGraspOutput PostGraspEstimator::step(const OdometrySample& odom,
                                         const std::optional<ImuSample>& imu,
                                         const std::optional<EscSample>& esc,
                                         const std::optional<JointSample>& joints) {
  const StampNs t = odom.stamp_ns;
  // Stale inputs (older than stale_after_s) are refused like invalid ones: the estimate holds.
  // Without fresh ESC telemetry the rotor speeds may come from the commands (esc_fallback).
  const bool esc_fresh =
      esc && esc->speed_rad_s.size() == 4 && stampSeconds(t - esc->stamp_ns) < p_.stale_after_s;
  std::optional<std::array<double, 4>> speeds;
  if (esc_fresh)
    speeds = std::array<double, 4>{esc->speed_rad_s[0], esc->speed_rad_s[1], esc->speed_rad_s[2],
                                   esc->speed_rad_s[3]};
  else if (p_.esc_fallback)
    speeds = governor_.expectedSpeed(t, p_.stale_after_s);
  bool inputs_valid = imu && speeds && stampSeconds(t - imu->stamp_ns) < p_.stale_after_s;
  if (inputs_valid) {
    ThrustSample s;
    s.time_s = stampSeconds(t);
    s.specific_force_b = imu->specific_force_b;
    s.R_wb = odom.q_wb.toRotationMatrix();
    for (int i = 0; i < 4; ++i)
      s.rotor_speed_rad_s[i] = (*speeds)[i];
    if (joints)  // (a non-finite speed stays non-finite: the fusion takes it as moving)
      for (std::size_t i = 0; i < std::min<std::size_t>(3, joints->velocity_rad_s.size()); ++i)
        if (!(std::fabs(joints->velocity_rad_s[i]) <= s.arm_speed_rad_s))
          s.arm_speed_rad_s = std::fabs(joints->velocity_rad_s[i]);
    const double dt = last_t_ns_ == 0 ? 0.0 : stampSeconds(t - last_t_ns_);
    const Eigen::Vector3d a_w = s.R_wb * s.specific_force_b - Eigen::Vector3d(0.0, 0.0, 9.81);
    // In-situ c_T while hovering with nothing held (paper Sec. III-B); the DOB then uses it.
    if (calibrating_ && grasp_.state() == GraspState::kFree && dt > 0.0) {
      const Eigen::Vector3d v_w = s.R_wb * odom.velocity_b;
      if (calibrator_.update(s, v_w, a_w, dt))
        dob_.setThrustCoefficient(calibrator_.thrustCoefficient());
    }
    inputs_valid = dob_.update(s);
    if (inputs_valid)
      last_specific_force_w_ = s.R_wb * s.specific_force_b;
    const Eigen::Vector3d& omega = imu->rate_b;
    const GraspState before = grasp_.state();
    const GraspState now = grasp_.update(s.time_s, dob_.force());
    const Eigen::Vector3d tau = mixer_.wrench(s.rotor_speed_rad_s).tail<3>();
    if (now == GraspState::kFree && dt > 0.0)
      com_.updateUnloaded(tau, s.R_wb, omega, a_w, dt);
    // Not while pressing onto the object (attached, or a contact not yet a grasp): the contact's
    // torque is no rotor's.
    const bool held = now == GraspState::kGrasped || now == GraspState::kReleasing;
    if (now != GraspState::kContact && (held || !attached_) && dt > 0.0) {
      std::array<double, 4> thrust{};
      for (int i = 0; i < 4; ++i)
        thrust[i] = dob_.thrustCoefficient() * s.rotor_speed_rad_s[i] * s.rotor_speed_rad_s[i];
      thrust_loss_.update(tau, thrust, s.R_wb, omega, a_w, held ? objectMass() : 0.0, !held, dt);
    }
    // A new grasp (from contact; a release that did not persist goes back to kGrasped from
    // kReleasing and keeps what the observers learned).
    if (before == GraspState::kContact && now == GraspState::kGrasped) {
      const double start = have_prior_ ? prior_mass_ : -dob_.force().z() / 9.81;
      mass_obs_.reset(start);  // Eq. (4) from the prior
      // With a prior the load has shown since the detector's persistence began (the position
      // loop carries the pre-sensed payload from the touch), so the fusion's ramp counts from
      // then. Without one the vehicle sags under the unknown load and lifts it only after the
      // confirmation: the ramp counts from the confirmation.
      fusion_.reset(start, have_prior_ ? prior_stddev_ : 0.5 * std::max(start, 0.05),
                    have_prior_ ? s.time_s - grasp_.graspTime() : 0.0);
      com_.startLoaded();
      adapt_start_ = s.time_s;
    } else if (now == GraspState::kGrasped && dt > 0.0) {
      // (The confirming sample itself gives the pre-sensed system: stage kGrasped, prior.)
      inputs_valid &= mass_obs_.update(s, dob_.thrustCoefficient(), dt);
      fusion_.update(s, dob_.thrustCoefficient(), dt);  // false in free fall: it holds
      com_.updateLoaded(tau, s.R_wb, omega, a_w, objectMass(), dt);
    }
    if (now == GraspState::kFree && before != GraspState::kFree && p_.unload_on_release)
      adapt_start_ = -1.0;
  }
  PostGraspOutput out = output(t, joints, inputs_valid);
  if (out.system && inputs_valid)
    out.system->disturbance_force_n =
        dob_.force() + out.system->payload_mass_kg * last_specific_force_w_;
  if (out.system)
    out.system->rotor_speed_scale = governor_.scale();
  out.no_input_yet = !imu && !esc;
  out.rotor_speeds_modelled = speeds && !esc_fresh;
  out.thrust_loss = thrust_loss_.state();
  last_t_ns_ = t;
  return out;
}

// prior_at_attach: attached (the mission's command) with a pre-sensed prior, the grasp not
// confirmed yet, and a load showing (or the command recent): the prior stands for the payload.
bool PostGraspEstimator::attachedUnconfirmed(StampNs t_ns, bool holding, bool* dropped_now) {
  if (!p_.prior_at_attach || !attached_ || !have_prior_ || holding) {
    attach_dropped_ = false;
    return false;
  }
  if (attach_dropped_)
    return false;
  if (grasp_.state() == GraspState::kFree &&
      stampSeconds(t_ns - attached_since_ns_) > p_.attach_timeout_s) {
    attach_dropped_ = true;
    *dropped_now = true;
    return false;
  }
  return true;
}

PostGraspOutput PostGraspEstimator::output(StampNs t_ns, const std::optional<JointSample>& joints,
                                           bool inputs_valid) {
  PostGraspOutput out;
  out.stamp_ns = t_ns;
  const GraspState g = grasp_.state();
  const bool holding = g == GraspState::kGrasped || g == GraspState::kReleasing;
  const bool tentative = attachedUnconfirmed(t_ns, holding, &out.attach_dropped);
  // (attached_since is set once the mission has attached at all: off after that is a let-go.)
  // Once the load has begun to fall after the let-go, the payload stays out until the next
  // attach: with the suction off nothing is held, and a load the DOB shows again is a force of
  // something else (the table, a rotor short of thrust), not a payload to schedule the rate
  // loop on.
  if (attached_ || !p_.unload_at_let_go)
    let_go_ = false;
  else if (g == GraspState::kReleasing && attached_since_ns_ != 0)
    let_go_ = true;
  const bool loaded = holding && !let_go_;
  out.grasp_state = g;
  out.object_mass_kg = loaded ? objectMass() : 0.0;
  out.external_force_n = dob_.force();
  out.thrust_coefficient = dob_.thrustCoefficient();
  // Converged after five time constants m_a / c of Eq. (4).
  out.converged =
      loaded && stampSeconds(t_ns) - adapt_start_ > 5.0 * platform_.mass_kg / p_.dobm_gain;
  out.inputs_valid = inputs_valid;

  Eigen::Vector3d theta = Eigen::Vector3d::Constant(0.5);
  if (joints && joints->position_rad.size() >= 3)
    theta =
        Eigen::Vector3d(joints->position_rad[0], joints->position_rad[1], joints->position_rad[2]);
  std::optional<Payload> payload;
  // Without a prior (Table IV "DOBm only") the DOBm mass still counts, as a uniform cube of
  // side 2 no_prior_depth_m (no shape is known) centred that far below the suction face.
  if (tentative || (loaded && objectMass() > 1e-3 && (have_prior_ || p_.adapt_mass))) {
    Payload pl;
    pl.mass_kg = tentative ? prior_mass_ : objectMass();
    const double side = 2.0 * p_.no_prior_depth_m;
    pl.inertia_kg_m2 =
        have_prior_
            ? scaleInertiaToMass(prior_inertia_, prior_mass_, pl.mass_kg).value()  // Eq. (5)
            : Eigen::Matrix3d(Eigen::Matrix3d::Identity() * pl.mass_kg * side * side / 6.0);
    pl.p_eo_m = have_prior_
                    ? p_eo_
                    : Eigen::Vector3d(0.0, 0.0, -(platform_.suction_depth_m + p_.no_prior_depth_m));
    if (p_.estimate_com_offset && com_.significant() && last_p_m_e_) {
      // ^E p_O across the body: ^B r of the CoM less ^B p_E (E, M and B axes are aligned).
      const Eigen::Vector3d p_b_e = *last_p_m_e_ - platform_.p_mb_m;
      pl.p_eo_m.x() = com_.offset().x() - p_b_e.x();
      pl.p_eo_m.y() = com_.offset().y() - p_b_e.y();
    }
    payload = pl;
  }
  Result<InertiaModel::Update> u = model_.update(theta, payload);
  if (!u) {
    out.system_error = u.error().message;
    out.system = last_system_;
    return out;
  }
  last_p_m_e_ = u->system.p_m_e_m;
  PostGraspOutput::System sys;
  sys.model = *u;
  sys.stage = loaded ? (out.converged ? InertiaStage::kAdapted : InertiaStage::kGrasped)
                     : (have_prior_ ? InertiaStage::kPresensed : InertiaStage::kUnloaded);
  sys.payload_mass_kg = payload ? payload->mass_kg : 0.0;
  sys.loaded = loaded;
  out.system = sys;
  last_system_ = sys;
  return out;
}

}  // namespace flyaware
