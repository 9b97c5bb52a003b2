// config/onboard.yaml holds every onboard node's parameters with their defaults: the estimator's,
// the mission's and the PX4 link's parameter structs default to exactly the file's values, and
// the file names every one of their keys.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <functional>
#include <map>
#include <string>

#include "flyaware/core/grasp_mission.h"
#include "flyaware/core/post_grasp_estimator.h"
#include "flyaware/core/sensor_failsafe.h"
#include "flyaware/mavlink/px4_link.h"

namespace flyaware {
namespace {

YAML::Node section(const std::string& name) {
  const YAML::Node root = YAML::LoadFile(FLYAWARE_SOURCE_DIR "/config/onboard.yaml");
  EXPECT_TRUE(root[name].IsMap()) << name;
  return root[name];
}

// The keys of a section whose value in the file differs from the code's default (or that the
// file lacks), named; empty when every key agrees.
std::string mismatches(const YAML::Node& s,
                       const std::map<std::string, std::function<bool(const YAML::Node&)>>& keys) {
  std::string out;
  for (const auto& [key, equal] : keys)
    if (!s[key].IsDefined() || !equal(s[key]))
      out += key + " ";
  return out;
}

auto number(double v) {
  return [v](const YAML::Node& n) { return n.as<double>() == v; };
}
auto flag(bool v) {
  return [v](const YAML::Node& n) { return n.as<bool>() == v; };
}
template <typename V>
auto vector(const V& v) {
  return [v](const YAML::Node& n) {
    if (n.size() != static_cast<std::size_t>(v.size()))
      return false;
    for (int i = 0; i < v.size(); ++i)
      if (n[i].as<double>() != v[i])
        return false;
    return true;
  };
}

TEST(OnboardYamlTest, TheEstimatorsDefaultsAreTheFiles) {
  const PostGraspEstimatorParams p;
  EXPECT_EQ(mismatches(section("inertia_aggregator"),
                       {{"grasp_threshold_n", number(p.grasp.grasp_threshold_n)},
                        {"release_threshold_n", number(p.grasp.release_threshold_n)},
                        {"grasp_hold_s", number(p.grasp.hold_time_s)},
                        {"stale_after_s", number(p.stale_after_s)},
                        {"esc_fallback", flag(p.esc_fallback)},
                        {"thrust_loss", flag(p.thrust_loss.enabled)},
                        {"thrust_loss_margin_nm", number(p.thrust_loss.margin_nm)},
                        {"thrust_loss_max_offset_m", number(p.thrust_loss.max_offset_m)},
                        {"thrust_loss_hold_s", number(p.thrust_loss.hold_s)},
                        {"thrust_loss_baseline_time_s", number(p.thrust_loss.baseline_time_s)},
                        {"dobm_gain", number(p.dobm_gain)},
                        {"fuse_prior", flag(p.fuse_prior)},
                        {"fusion_process_noise_kg2_s", number(p.fusion.process_noise_kg2_s)},
                        {"fusion_hold_arm_speed_rad_s", number(p.fusion.hold_arm_speed_rad_s)},
                        {"fusion_hold_settle_s", number(p.fusion.hold_settle_s)},
                        {"adapt_mass", flag(p.adapt_mass)},
                        {"use_object_estimate", flag(p.use_object_estimate)},
                        {"no_prior_depth_m", number(p.no_prior_depth_m)},
                        {"estimate_com_offset", flag(p.estimate_com_offset)},
                        {"com_offset_settle_s", number(p.com_offset.settle_s)},
                        {"com_offset_loaded_time_s", number(p.com_offset.loaded_time_s)},
                        {"unload_on_release", flag(p.unload_on_release)},
                        {"prior_at_attach", flag(p.prior_at_attach)},
                        {"attach_timeout_s", number(p.attach_timeout_s)},
                        {"unload_at_let_go", flag(p.unload_at_let_go)}}),
            "");
}

TEST(OnboardYamlTest, TheRateControllersFailsafeDefaultsAreTheFiles) {
  const SensorFailsafeParams p;
  EXPECT_EQ(mismatches(section("rate_controller")["failsafe"],
                       {{"imu_timeout_s", number(p.imu_timeout_s)},
                        {"imu_stuck_samples", number(p.imu_stuck_samples)},
                        {"odom_stale_s", number(p.odom_stale_s)},
                        {"odom_lost_s", number(p.odom_lost_s)},
                        {"odom_descend_s", number(p.odom_descend_s)},
                        {"descent_speed_m_s", number(p.descent_speed_m_s)},
                        {"odom_latency_warn_s", number(p.odom_latency_warn_s)},
                        {"odom_latency_confirm_s", number(p.odom_latency_confirm_s)}}),
            "");
}

TEST(OnboardYamlTest, TheMissionsDefaultsAreTheFiles) {
  const GraspMissionParams p;
  EXPECT_EQ(
      mismatches(section("mission"), {{"presense_position", vector(p.presense_position_m)},
                                      {"place_position", vector(p.place_position_m)},
                                      {"takeoff_height_m", number(p.takeoff_height_m)},
                                      {"grasp_offset_m", vector(p.grasp_offset_m)},
                                      {"cruise_speed_m_s", number(p.cruise_speed_m_s)},
                                      {"transport_speed_m_s", number(p.transport_speed_m_s)},
                                      {"max_accel_m_s2", number(p.max_accel_m_s2)},
                                      {"approach_clearance_m", number(p.approach_clearance_m)},
                                      {"descend_speed_m_s", number(p.descend_speed_m_s)},
                                      {"press_depth_m", number(p.press_depth_m)},
                                      {"lift_height_m", number(p.lift_height_m)},
                                      {"lift_speed_m_s", number(p.lift_speed_m_s)},
                                      {"touch_force_n", number(p.touch_force_n)},
                                      {"hover_s", number(p.hover_s)},
                                      {"transport", flag(p.transport)},
                                      {"land", flag(p.land)},
                                      {"calibrate_thrust", flag(p.calibrate_thrust)},
                                      {"settle_s", number(p.settle_s)},
                                      {"phase_timeout_s", number(p.phase_timeout_s)},
                                      {"lockstep", flag(p.lockstep)},
                                      {"presense_wait_s", number(p.presense_wait_s)},
                                      {"presense_timeout_s", number(p.presense_timeout_s)},
                                      {"odometry_gap_s", number(p.odometry_gap_s)},
                                      {"odometry_lost_abort_s", number(p.odometry_lost_abort_s)},
                                      {"object_lost_s", number(p.object_lost_s)},
                                      {"release_confirm_s", number(p.release_confirm_s)},
                                      {"release_lift_m", number(p.release_lift_m)},
                                      {"abort_clearance_m", number(p.abort_clearance_m)}}),
      "");
}

TEST(OnboardYamlTest, ThePx4BridgesLinkDefaultsAreTheFiles) {
  const px4::LinkConfig c;
  EXPECT_EQ(mismatches(section("px4_bridge"), {{"sysid", number(c.sysid)},
                                               {"compid", number(c.compid)},
                                               {"target_sysid", number(c.target_sysid)},
                                               {"target_compid", number(c.target_compid)},
                                               {"link_timeout_s", number(c.link_timeout_s)},
                                               {"input_timeout_s", number(c.input_timeout_s)},
                                               {"param_timeout_s", number(c.param_timeout_s)},
                                               {"param_tries", number(c.param_tries)},
                                               {"command_timeout_s", number(c.command_timeout_s)},
                                               {"kk_threshold", number(c.kk_threshold)},
                                               {"kk_min_period_s", number(c.kk_min_period_s)}}),
            "");
}

TEST(OnboardYamlTest, TheFilesValuesAreValid) {
  // The defaults pass their own validation (a node started on the file alone would run).
  EXPECT_EQ(PostGraspEstimatorParams{}.validate(), "");
  EXPECT_EQ(GraspMissionParams{}.validate(), "");
}

}  // namespace
}  // namespace flyaware
