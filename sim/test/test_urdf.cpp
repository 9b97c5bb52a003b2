// The URDF (robot_state_publisher, rviz) must draw the MJCF's robot: same manipulator offset,
// same servo axes and limits, same camera optical frame.
#include <gtest/gtest.h>
#include <urdf/model.h>

#include <Eigen/Geometry>

#include "flyaware/config/platform_yaml.h"
#include "flyaware/sim/sim_config_yaml.h"
#include "flyaware/sim/simulator.h"

namespace {

const std::string kRoot = FLYAWARE_SOURCE_DIR;

Eigen::Isometry3d toEigen(const urdf::Pose& p) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() =
      Eigen::Quaterniond(p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z).toRotationMatrix();
  T.translation() = Eigen::Vector3d(p.position.x, p.position.y, p.position.z);
  return T;
}

// base_link -> link along the tree of fixed joints.
Eigen::Isometry3d fixedChain(const urdf::Model& model, const std::string& link) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  for (auto l = model.getLink(link); l && l->parent_joint;
       l = model.getLink(l->parent_joint->parent_link_name)) {
    T = toEigen(l->parent_joint->parent_to_joint_origin_transform) * T;
  }
  return T;
}

TEST(UrdfTest, MatchesTheSimulatedRobot) {
  urdf::Model model;
  ASSERT_TRUE(model.initFile(kRoot + "/sim/urdf/aerial_manipulator.urdf"));
  const flyaware::PlatformParams platform =
      flyaware::loadPlatformFile(kRoot + "/config/platform.yaml")->params;
  // Manipulator frame: O_M = O_B - p_MB.
  EXPECT_LT((fixedChain(model, "manipulator").translation() + platform.p_mb_m).norm(), 1e-9);
  for (int i = 1; i <= 3; ++i) {
    const auto joint = model.getJoint("servo" + std::to_string(i));
    ASSERT_TRUE(joint);
    EXPECT_EQ(joint->type, urdf::Joint::REVOLUTE);
    EXPECT_DOUBLE_EQ(joint->limits->lower, platform.delta.theta_min_rad);
    EXPECT_DOUBLE_EQ(joint->limits->upper, platform.delta.theta_max_rad);
    const Eigen::Vector3d shoulder = toEigen(joint->parent_to_joint_origin_transform).translation();
    EXPECT_NEAR(shoulder.norm(), platform.delta.base_radius_m, 1e-5);
    EXPECT_NEAR(std::atan2(shoulder.y(), shoulder.x()),
                std::remainder(2.0 * M_PI * (i - 1) / 3.0, 2.0 * M_PI), 1e-5);
  }
  for (const char* j : {"ee_x", "ee_y", "ee_z"})
    EXPECT_TRUE(model.getJoint(j)) << j;

  flyaware::sim::SimConfig c = flyaware::sim::loadSimConfigFile(kRoot + "/config/sim.yaml").value();
  c.model_file = kRoot + "/sim/models/scene_hover.xml";
  c.object = "";
  auto sim = flyaware::sim::Simulator::create(c, platform);
  ASSERT_TRUE(sim.ok()) << sim.error().message;
  auto frame = (*sim)->renderCamera();
  ASSERT_TRUE(frame.ok()) << frame.error().message;
  const Eigen::Isometry3d urdf_optical = fixedChain(model, "camera_color_optical_frame");
  EXPECT_LT((urdf_optical.translation() - frame->T_base_optical.translation()).norm(), 1e-4);
  EXPECT_LT((urdf_optical.linear() - frame->T_base_optical.linear()).cwiseAbs().maxCoeff(), 1e-4);
}

}  // namespace
