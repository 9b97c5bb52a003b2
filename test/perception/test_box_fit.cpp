// fitBox: gravity-aligned boxes of exact size and yaw, cylinders with their radius, lying
// cylinders told from low boxes, a mug's handle, an open top, bad input.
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

// The single segment of a scene seen from `distance` at `pitch_deg`, fitted.
Result<BoxFit> fitOnly(const Scene& s, const Eigen::Vector3d& target, double distance,
                       double pitch_deg, unsigned seed) {
  const test::SceneCamera cam = test::lookAt(target, distance, pitch_deg);
  const ColorCloud cloud = test::render(s, cam, 0.0025, seed);
  const PresenseParams p = defaults();
  const Segmentation seg = segmentTabletop(cloud, p.segmentation, cam.up());
  if (seg.segments.size() != 1u)
    return makeError(ErrorCode::kInvalidArgument,
                     std::to_string(seg.segments.size()) + " segments: " + seg.reason);
  return fitBox(cloud, seg, 0, p.box, p.segmentation);
}

TEST(BoxFitTest, AFarBoxIsNotWidenedTowardsTheCamera) {
  // The side facing the camera meets the top at an edge: its points just below it, in the top's
  // noise band, drop onto the top's outline rather than casting in front of it (which widened
  // this box by 14-17 %; about 7 % remain at 2 m, within one pixel and the depth smoothing).
  for (const double pitch : {25.0, 35.0}) {
    Scene s;
    const Eigen::Vector3d size(0.16, 0.06, 0.06);
    s.boxes.push_back({Eigen::Vector3d(0.0, 0.0, 0.03), size, 0.0, {40, 90, 200}});
    Result<BoxFit> fit = fitOnly(s, Eigen::Vector3d(0, 0, 0.03), 2.0, pitch, 35);
    ASSERT_TRUE(fit.ok()) << fit.error().message;
    EXPECT_TRUE(fit->top_face);
    EXPECT_NEAR(fit->box.size_m.y(), size.y(), 0.10 * size.y())
        << "pitch " << pitch << ": " << fit->box.size_m.transpose();
  }
}

TEST(BoxFitTest, ALyingCylinderIsALyingCylinderOfItsSize) {
  // Half of it is hidden under its crest: the visible footprint is half its diameter wide. Seen
  // from the mission's pre-sensing range and pitches, its lids in view or not; the depth noise
  // grows with the square of the distance.
  for (const double distance : {1.0, 2.0, 2.5})
    for (const double pitch : {25.0, 55.0})
      for (const double yaw : {0.4, 1.3}) {
        Scene s;
        test::SceneCylinder can{Eigen::Vector2d(0.0, 0.0), 0.04, 0.12, {200, 160, 30}};
        can.lying = true;
        can.yaw = yaw;
        s.cylinders.push_back(can);
        const std::string view = "distance " + std::to_string(distance) + " pitch " +
                                 std::to_string(pitch) + " yaw " + std::to_string(yaw);
        Result<BoxFit> fit = fitOnly(s, Eigen::Vector3d(0, 0, 0.04), distance, pitch, 31);
        ASSERT_TRUE(fit.ok()) << view << ": " << fit.error().message;
        EXPECT_EQ(fit->shape, ShapeClass::kCylinder) << view;
        EXPECT_TRUE(fit->lying) << view;
        EXPECT_LT(sizeError(fit->box.size_m, Eigen::Vector3d(0.12, 0.08, 0.08)), 0.2)
            << view << ": " << fit->box.size_m.transpose();
        // The diameter, across and up alike, is the crest's height.
        EXPECT_NEAR(fit->box.size_m.y(), 0.08, 0.004) << view;
        EXPECT_NEAR(fit->box.size_m.z(), 0.08, 0.004) << view;
        EXPECT_NEAR(fit->cylinder_radius_m, 0.04, 0.002) << view;
      }
}

TEST(BoxFitTest, ALowFlatBoxIsNoLyingCylinder) {
  // Longer than high and about as wide as high: the section a lying can would show.
  // A box lying flat (a cereal box on its face), and one seen corner-on.
  for (const auto& [size, yaw] : {std::pair{Eigen::Vector3d(0.18, 0.065, 0.048), 0.3},
                                  std::pair{Eigen::Vector3d(0.17, 0.065, 0.08), 0.3},
                                  std::pair{Eigen::Vector3d(0.30, 0.20, 0.06), 0.3},
                                  std::pair{Eigen::Vector3d(0.16, 0.07, 0.06), M_PI / 4.0}}) {
    Scene s;
    s.boxes.push_back({Eigen::Vector3d(0.0, 0.0, 0.5 * size.z()), size, yaw, {40, 160, 60}});
    Result<BoxFit> fit = fitOnly(s, Eigen::Vector3d(0, 0, 0.03), 1.0, 40.0, 32);
    ASSERT_TRUE(fit.ok()) << fit.error().message;
    EXPECT_EQ(fit->shape, ShapeClass::kBox) << size.transpose();
    EXPECT_FALSE(fit->lying) << size.transpose();
    EXPECT_LT(sizeError(fit->box.size_m, size), 0.1) << fit->box.size_m.transpose();
  }
}

TEST(BoxFitTest, ABoxAsHighAsWideIsNoLyingCylinderFromAnyPresensingView) {
  // The section of a lying can, its corners aside: from near and far, steep and shallow.
  for (const Eigen::Vector3d& size :
       {Eigen::Vector3d(0.12, 0.08, 0.08), Eigen::Vector3d(0.20, 0.09, 0.10)})
    for (const double distance : {1.0, 2.5})
      for (const double pitch : {25.0, 55.0})
        for (const double yaw : {0.4, 1.3}) {
          Scene s;
          s.boxes.push_back({Eigen::Vector3d(0.0, 0.0, 0.5 * size.z()), size, yaw, {40, 160, 60}});
          Result<BoxFit> fit = fitOnly(s, Eigen::Vector3d(0, 0, 0.04), distance, pitch, 33);
          ASSERT_TRUE(fit.ok()) << fit.error().message;
          EXPECT_EQ(fit->shape, ShapeClass::kBox)
              << size.transpose() << " distance " << distance << " pitch " << pitch << " yaw "
              << yaw << ": lying " << fit->lying;
        }
}

TEST(BoxFitTest, AMugsHandleIsSeenOffItsSideAndAPlainCylinderHasNone) {
  Scene mug;
  mug.cylinders.push_back({Eigen::Vector2d(0.0, 0.0), 0.04, 0.10, {40, 160, 60}});
  // The handle, turned to the camera's side (the camera looks along world +y).
  mug.boxes.push_back(
      {Eigen::Vector3d(0.052, 0.0, 0.05), Eigen::Vector3d(0.025, 0.012, 0.06), 0.0, {40, 160, 60}});
  Result<BoxFit> with = fitOnly(mug, Eigen::Vector3d(0, 0, 0.05), 0.8, 40.0, 33);
  ASSERT_TRUE(with.ok()) << with.error().message;
  EXPECT_EQ(with->shape, ShapeClass::kCylinder);
  EXPECT_GT(with->scores.handle, 0.03);
  // The handle does not widen the mug.
  EXPECT_NEAR(with->box.size_m.x(), 0.08, 0.008) << with->box.size_m.transpose();

  Scene can;
  can.cylinders.push_back({Eigen::Vector2d(0.0, 0.0), 0.04, 0.10, {40, 160, 60}});
  Result<BoxFit> without = fitOnly(can, Eigen::Vector3d(0, 0, 0.05), 0.8, 40.0, 33);
  ASSERT_TRUE(without.ok()) << without.error().message;
  EXPECT_LT(without->scores.handle, 0.01);
}

TEST(BoxFitTest, AnOpenTopIsSeenAndACapIsNot) {
  // From above, the far half of an open cup shows its wall's inside below the rim; a can's cap
  // hides it. The cup is sized by its rim and footprint, the can by its cap.
  for (const double pitch : {35.0, 50.0}) {
    for (const bool open : {true, false}) {
      Scene s;
      test::SceneCylinder cyl{Eigen::Vector2d(0.0, 0.0), 0.04, 0.09, {200, 60, 40}};
      cyl.open = open;
      s.cylinders.push_back(cyl);
      Result<BoxFit> fit = fitOnly(s, Eigen::Vector3d(0, 0, 0.045), 0.9, pitch, 34);
      ASSERT_TRUE(fit.ok()) << fit.error().message;
      EXPECT_EQ(fit->shape, ShapeClass::kCylinder) << "pitch " << pitch << " open " << open;
      if (open)
        EXPECT_GE(fit->scores.open, kOpenTopShare) << "pitch " << pitch;
      else
        EXPECT_LT(fit->scores.open, 0.1) << "pitch " << pitch;
      EXPECT_LT(sizeError(fit->box.size_m, Eigen::Vector3d(0.08, 0.08, 0.09)), 0.1)
          << "pitch " << pitch << " open " << open << ": " << fit->box.size_m.transpose();
    }
  }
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
