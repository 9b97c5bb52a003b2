// fitBox: gravity-aligned boxes of exact size and yaw, cylinders with their radius, bad input.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "flyaware/perception/box_fit.h"
#include "flyaware/perception/segmentation.h"
#include "tabletop_fixtures.h"

namespace flyaware::perception {
namespace {

using test::defaults;
using test::redBoxAndBlueCan;
using test::Scene;
using test::sizeError;

TEST(BoxFitTest, GravityAlignedBoxOfExactSizeAndYaw) {
  Scene s;
  const double yaw = 0.5;
  s.boxes.push_back(
      {Eigen::Vector3d(0.0, 0.0, 0.09), Eigen::Vector3d(0.20, 0.12, 0.18), yaw, {200, 120, 30}});
  const test::SceneCamera cam = test::lookAt(Eigen::Vector3d(0, 0, 0.09), 1.0);
  const ColorCloud cloud = test::render(s, cam, 0.0025, 6);
  const PresenseParams p = defaults();
  const Segmentation seg = segmentTabletop(cloud, p.segmentation, cam.up());
  ASSERT_EQ(seg.segments.size(), 1u) << seg.reason;
  Result<BoxFit> fit = fitBox(cloud, seg, 0, p.box, p.segmentation);
  ASSERT_TRUE(fit.ok()) << fit.error().message;
  EXPECT_EQ(fit->shape, ShapeClass::kBox);
  EXPECT_TRUE(fit->top_face);
  EXPECT_LT(sizeError(fit->box.size_m, Eigen::Vector3d(0.20, 0.12, 0.18)), 0.05)
      << fit->box.size_m.transpose();
  // z axis = the plane normal = world up; x axis along the long side (yaw, mod pi).
  const Eigen::Matrix3d R_w = cam.T_world_optical.linear() * fit->box.rotation;
  EXPECT_GT(std::fabs(R_w.col(2).z()), 0.995);
  const double est_yaw = std::atan2(R_w(1, 0), R_w(0, 0));
  EXPECT_LT(std::fabs(std::remainder(est_yaw - yaw, M_PI)), 3.0 * M_PI / 180.0);
  // Centre in world within 1 cm.
  const Eigen::Vector3d c_w = cam.T_world_optical * fit->box.center_m;
  EXPECT_LT((c_w - Eigen::Vector3d(0, 0, 0.09)).norm(), 0.01);
  EXPECT_NEAR(fit->box.rotation.determinant(), 1.0, 1e-9);
}

TEST(BoxFitTest, CylinderIsClassifiedWithItsRadius) {
  Scene s;
  s.cylinders.push_back({Eigen::Vector2d(0.0, 0.0), 0.05, 0.16, {40, 40, 200}});
  const test::SceneCamera cam = test::lookAt(Eigen::Vector3d(0, 0, 0.08), 0.9);
  const ColorCloud cloud = test::render(s, cam, 0.0025, 7);
  const PresenseParams p = defaults();
  const Segmentation seg = segmentTabletop(cloud, p.segmentation, cam.up());
  ASSERT_EQ(seg.segments.size(), 1u) << seg.reason;
  Result<BoxFit> fit = fitBox(cloud, seg, 0, p.box, p.segmentation);
  ASSERT_TRUE(fit.ok()) << fit.error().message;
  EXPECT_EQ(fit->shape, ShapeClass::kCylinder);
  EXPECT_NEAR(fit->box.size_m.x(), 0.10, 0.006);
  EXPECT_NEAR(fit->box.size_m.y(), 0.10, 0.006);
  EXPECT_NEAR(fit->box.size_m.z(), 0.16, 0.008);
}

TEST(BoxFitTest, RejectsABadIndex) {
  const test::SceneCamera cam = test::lookAt(Eigen::Vector3d(0, 0, 0.05), 1.0);
  const ColorCloud cloud = test::render(redBoxAndBlueCan(), cam);
  const PresenseParams p = defaults();
  const Segmentation seg = segmentTabletop(cloud, p.segmentation, cam.up());
  EXPECT_FALSE(fitBox(cloud, seg, 7, p.box, p.segmentation).ok());
  EXPECT_FALSE(fitBox(cloud, seg, -1, p.box, p.segmentation).ok());
}

}  // namespace
}  // namespace flyaware::perception
