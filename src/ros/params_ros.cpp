#include "flyaware/ros/params_ros.h"

#include <cmath>

namespace flyaware {

Result<LoadedPlatform> loadPlatformFromRos(const ros::NodeHandle& private_nh) {
  const std::string key = private_nh.resolveName("platform_file");
  std::string path;
  if (!private_nh.getParam("platform_file", path)) {
    return makeError(ErrorCode::kInvalidArgument,
                     "parameter '" + key + "' is required (path to platform.yaml)");
  }
  if (path.empty()) {
    return makeError(ErrorCode::kInvalidArgument, "parameter '" + key + "' is empty");
  }
  Result<LoadedPlatform> loaded = loadPlatformFile(path);
  if (!loaded) {
    return makeError(loaded.error().code, "parameter '" + key + "': " + loaded.error().message);
  }
  return loaded;
}

Result<ControlParams> loadControlFromRos(const ros::NodeHandle& pnh,
                                         const PlatformParams& platform) {
  std::string file = defaultControlFile();
  pnh.param("control_file", file, file);
  Result<ControlParams> c = loadControlFile(file, platform);
  if (!c) {
    return makeError(c.error().code,
                     "parameter '" + pnh.resolveName("control_file") + "': " + c.error().message);
  }
  ControlParams params = c.value();
  std::string mode;
  if (pnh.getParam("mode", mode)) {
    Result<RateMode> m = parseRateMode(mode);
    if (!m)
      return makeError(m.error().code,
                       "parameter '" + pnh.resolveName("mode") + "': " + m.error().message);
    params.mode = *m;
  }
  std::string form;
  if (pnh.getParam("iags_form", form)) {  // rate.iags_form for one run
    Result<IagsForm> f = parseIagsForm(form);
    if (!f)
      return makeError(f.error().code,
                       "parameter '" + pnh.resolveName("iags_form") + "': " + f.error().message);
    params.rate.iags_form = *f;
  }
  // The position loop's body-rate feed-forward (position.rate_feedforward) for one run.
  pnh.param("rate_feedforward", params.position.rate_feedforward, params.position.rate_feedforward);
  // The lateral disturbance feed-forward (position.disturbance_feedforward) for one run.
  pnh.param("disturbance_feedforward", params.position.disturbance_feedforward,
            params.position.disturbance_feedforward);
  pnh.param("integral_mass_handover", params.position.integral_mass_handover,
            params.position.integral_mass_handover);
  pnh.param("integral_handover_min_step_kg", params.position.integral_handover_min_step_kg,
            params.position.integral_handover_min_step_kg);
  if (const std::string e = params.position.validate(); !e.empty())
    return makeError(ErrorCode::kInvalidArgument,
                     "parameter '" + pnh.resolveName("integral_handover_min_step_kg") + "': " + e);
  return params;
}

Error parameterError(const ros::NodeHandle& pnh, const std::string& message) {
  return Error{ErrorCode::kInvalidArgument, "parameter " + pnh.getNamespace() + "/" + message};
}

Result<PostGraspEstimatorParams> loadPostGraspFromRos(const ros::NodeHandle& pnh) {
  PostGraspEstimatorParams p;
  pnh.param("thrust_coefficient", p.thrust_coefficient, p.thrust_coefficient);
  pnh.param("grasp_threshold_n", p.grasp.grasp_threshold_n, p.grasp.grasp_threshold_n);
  pnh.param("release_threshold_n", p.grasp.release_threshold_n, p.grasp.release_threshold_n);
  pnh.param("grasp_hold_s", p.grasp.hold_time_s, p.grasp.hold_time_s);
  pnh.param("dobm_gain", p.dobm_gain, p.dobm_gain);
  pnh.param("fuse_prior", p.fuse_prior, p.fuse_prior);
  pnh.param("fusion_process_noise_kg2_s", p.fusion.process_noise_kg2_s,
            p.fusion.process_noise_kg2_s);
  pnh.param("fusion_hold_arm_speed_rad_s", p.fusion.hold_arm_speed_rad_s,
            p.fusion.hold_arm_speed_rad_s);
  pnh.param("fusion_hold_settle_s", p.fusion.hold_settle_s, p.fusion.hold_settle_s);
  pnh.param("adapt_mass", p.adapt_mass, p.adapt_mass);
  pnh.param("use_object_estimate", p.use_object_estimate, p.use_object_estimate);
  pnh.param("no_prior_depth_m", p.no_prior_depth_m, p.no_prior_depth_m);
  pnh.param("estimate_com_offset", p.estimate_com_offset, p.estimate_com_offset);
  pnh.param("com_offset_settle_s", p.com_offset.settle_s, p.com_offset.settle_s);
  pnh.param("com_offset_loaded_time_s", p.com_offset.loaded_time_s, p.com_offset.loaded_time_s);
  pnh.param("unload_on_release", p.unload_on_release, p.unload_on_release);
  pnh.param("stale_after_s", p.stale_after_s, p.stale_after_s);
  pnh.param("esc_fallback", p.esc_fallback, p.esc_fallback);
  pnh.param("thrust_loss", p.thrust_loss.enabled, p.thrust_loss.enabled);
  pnh.param("thrust_loss_margin_nm", p.thrust_loss.margin_nm, p.thrust_loss.margin_nm);
  pnh.param("thrust_loss_max_offset_m", p.thrust_loss.max_offset_m, p.thrust_loss.max_offset_m);
  pnh.param("thrust_loss_hold_s", p.thrust_loss.hold_s, p.thrust_loss.hold_s);
  pnh.param("thrust_loss_baseline_time_s", p.thrust_loss.baseline_time_s,
            p.thrust_loss.baseline_time_s);
  pnh.param("accel_filter_cutoff_hz", p.accel_filter.cutoff_hz, p.accel_filter.cutoff_hz);
  pnh.param("accel_filter_rate_hz", p.accel_filter.sample_rate_hz, p.accel_filter.sample_rate_hz);
  pnh.param("speed_governor", p.governor.enabled, p.governor.enabled);
  pnh.param("speed_governor_time_constant_s", p.governor.time_constant_s,
            p.governor.time_constant_s);
  pnh.param("speed_governor_averaging_s", p.governor.averaging_s, p.governor.averaging_s);
  pnh.param("prior_at_attach", p.prior_at_attach, p.prior_at_attach);
  pnh.param("attach_timeout_s", p.attach_timeout_s, p.attach_timeout_s);
  pnh.param("unload_at_let_go", p.unload_at_let_go, p.unload_at_let_go);
  if (const std::string e = p.validate(); !e.empty())
    return parameterError(pnh, e);
  return p;
}

Result<SensorFailsafeParams> loadSensorFailsafeFromRos(const ros::NodeHandle& pnh) {
  SensorFailsafeParams p;
  pnh.param("failsafe/imu_timeout_s", p.imu_timeout_s, p.imu_timeout_s);
  pnh.param("failsafe/imu_stuck_samples", p.imu_stuck_samples, p.imu_stuck_samples);
  pnh.param("failsafe/odom_stale_s", p.odom_stale_s, p.odom_stale_s);
  pnh.param("failsafe/odom_lost_s", p.odom_lost_s, p.odom_lost_s);
  pnh.param("failsafe/odom_descend_s", p.odom_descend_s, p.odom_descend_s);
  pnh.param("failsafe/descent_speed_m_s", p.descent_speed_m_s, p.descent_speed_m_s);
  pnh.param("failsafe/odom_latency_warn_s", p.odom_latency_warn_s, p.odom_latency_warn_s);
  pnh.param("failsafe/odom_latency_confirm_s", p.odom_latency_confirm_s, p.odom_latency_confirm_s);
  if (const std::string e = p.validate(); !e.empty())
    return parameterError(pnh, "failsafe: " + e);
  return p;
}

namespace {

// A list parameter of n numbers into v; false (v untouched) if it is set but not n numbers.
template <typename V>
bool vectorParam(const ros::NodeHandle& pnh, const std::string& key, V* v) {
  std::vector<double> list;
  if (!pnh.getParam(key, list))
    return !pnh.hasParam(key);
  if (list.size() != static_cast<std::size_t>(v->size()))
    return false;
  for (int i = 0; i < v->size(); ++i)
    (*v)[i] = list[i];
  return true;
}

}  // namespace

Result<std::optional<PayloadPrior>> loadPayloadPriorFromRos(const ros::NodeHandle& pnh,
                                                            double suction_depth_m) {
  double m = 0.0;
  if (!pnh.getParam("prior_mass_kg", m) || !(m > 0.0))
    return std::optional<PayloadPrior>();
  Eigen::Vector3d size(0.1, 0.1, 0.1);
  std::string shape = "box";
  pnh.param("prior_shape", shape, shape);
  Result<ShapeClass> sc = parseShape(shape);
  if (!vectorParam(pnh, "prior_size_m", &size) || !sc)
    return parameterError(pnh,
                          "prior_size_m must be [l, w, h] and prior_shape box|cylinder|sphere");
  Result<PayloadPrior> r = payloadPrior(m, size, *sc, suction_depth_m);
  if (!r)
    return parameterError(pnh, "prior_*: " + r.error().message);
  PayloadPrior prior = r.value();
  pnh.param("prior_mass_stddev_kg", prior.mass_stddev_kg, prior.mass_stddev_kg);
  if (!vectorParam(pnh, "prior_p_eo_m", &prior.p_eo_m))
    return parameterError(pnh, "prior_p_eo_m must be [x, y, z] [m]");
  return std::optional<PayloadPrior>(prior);
}

Result<GraspMissionParams> loadGraspMissionFromRos(const ros::NodeHandle& pnh) {
  GraspMissionParams p;
  if (!vectorParam(pnh, "presense_position", &p.presense_position_m))
    return parameterError(pnh, "presense_position must be [x, y, z] [m]");
  if (!vectorParam(pnh, "place_position", &p.place_position_m))
    return parameterError(pnh, "place_position must be [x, y, z] [m]");
  if (!vectorParam(pnh, "grasp_offset_m", &p.grasp_offset_m))
    return parameterError(pnh, "grasp_offset_m must be [x, y] [m]");
  pnh.param("takeoff_height_m", p.takeoff_height_m, p.takeoff_height_m);
  pnh.param("cruise_speed_m_s", p.cruise_speed_m_s, p.cruise_speed_m_s);
  pnh.param("transport_speed_m_s", p.transport_speed_m_s, p.transport_speed_m_s);
  pnh.param("max_accel_m_s2", p.max_accel_m_s2, p.max_accel_m_s2);
  pnh.param("approach_clearance_m", p.approach_clearance_m, p.approach_clearance_m);
  pnh.param("descend_speed_m_s", p.descend_speed_m_s, p.descend_speed_m_s);
  pnh.param("press_depth_m", p.press_depth_m, p.press_depth_m);
  pnh.param("lift_height_m", p.lift_height_m, p.lift_height_m);
  pnh.param("lift_speed_m_s", p.lift_speed_m_s, p.lift_speed_m_s);
  pnh.param("touch_force_n", p.touch_force_n, p.touch_force_n);
  pnh.param("hover_s", p.hover_s, p.hover_s);
  pnh.param("transport", p.transport, p.transport);
  pnh.param("land", p.land, p.land);
  pnh.param("calibrate_thrust", p.calibrate_thrust, p.calibrate_thrust);
  pnh.param("settle_s", p.settle_s, p.settle_s);
  pnh.param("phase_timeout_s", p.phase_timeout_s, p.phase_timeout_s);
  pnh.param("lockstep", p.lockstep, p.lockstep);
  pnh.param("presense_wait_s", p.presense_wait_s, p.presense_wait_s);
  pnh.param("presense_timeout_s", p.presense_timeout_s, p.presense_timeout_s);
  pnh.param("odometry_gap_s", p.odometry_gap_s, p.odometry_gap_s);
  pnh.param("odometry_lost_abort_s", p.odometry_lost_abort_s, p.odometry_lost_abort_s);
  pnh.param("object_lost_s", p.object_lost_s, p.object_lost_s);
  pnh.param("release_confirm_s", p.release_confirm_s, p.release_confirm_s);
  pnh.param("release_lift_m", p.release_lift_m, p.release_lift_m);
  pnh.param("abort_clearance_m", p.abort_clearance_m, p.abort_clearance_m);
  if (const std::string e = p.validate(); !e.empty())
    return parameterError(pnh, e);
  return p;
}

int intParam(const ros::NodeHandle& pnh, const std::string& key, int def, int lo, int hi) {
  int v = def;
  pnh.param(key, v, def);
  if (v < lo || v > hi)
    throw ConfigError(pnh.resolveName(key) + " must be in [" + std::to_string(lo) + ", " +
                      std::to_string(hi) + "], got " + std::to_string(v));
  return v;
}

double positiveParam(const ros::NodeHandle& pnh, const std::string& key, double def) {
  double v = def;
  pnh.param(key, v, def);
  if (!(std::isfinite(v) && v > 0.0))
    throw ConfigError(pnh.resolveName(key) + " must be a positive number, got " +
                      std::to_string(v));
  return v;
}

AggregatorRosParams loadAggregatorRosParams(const ros::NodeHandle& pnh) {
  AggregatorRosParams p;
  pnh.param("wait_for_inputs", p.wait_for_inputs, p.wait_for_inputs);
  p.input_timeout_s = positiveParam(pnh, "input_timeout_s", p.input_timeout_s);
  pnh.param("prior_delay_s", p.prior_delay_s, p.prior_delay_s);
  if (!(p.prior_delay_s >= 0.0 && std::isfinite(p.prior_delay_s)))
    throw ConfigError(pnh.resolveName("prior_delay_s") + " must not be negative");
  pnh.param("calibrate_thrust", p.calibrate_thrust, p.calibrate_thrust);
  return p;
}

}  // namespace flyaware
