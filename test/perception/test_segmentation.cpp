// Tabletop segmentation, box fitting and detection on ray-cast scenes with exact geometry, the
// bad inputs of the issue (empty depth, holes, no plane, no match, NaN), and the real mug cloud.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "flyaware/perception/box_fit.h"
#include "flyaware/perception/cloud_io.h"
#include "flyaware/perception/presense.h"
#include "flyaware/perception/segmentation.h"
#include "synthetic_scene.h"

namespace flyaware::perception {
namespace {

using test::Scene;
using test::SceneBox;
using test::SceneCylinder;

PresenseParams defaults() {
  Result<PresenseParams> p = loadPresenseParams(FLYAWARE_SOURCE_DIR "/config/presensing.yaml");
  EXPECT_TRUE(p.ok()) << (p.ok() ? "" : p.error().message);
  return p.ok() ? p.value() : PresenseParams{};
}

Scene redBoxAndBlueCan() {
  Scene s;
  s.boxes.push_back(
      {Eigen::Vector3d(-0.12, 0.0, 0.05), Eigen::Vector3d(0.16, 0.10, 0.10), 0.3, {200, 30, 30}});
  s.cylinders.push_back({Eigen::Vector2d(0.12, 0.02), 0.04, 0.14, {30, 40, 190}});
  return s;
}

// Size error of l, w, h against truth (l >= w), relative.
double sizeError(const Eigen::Vector3d& est, Eigen::Vector3d truth) {
  if (truth.x() < truth.y())
    std::swap(truth.x(), truth.y());
  return ((est - truth).array().abs() / truth.array()).maxCoeff();
}

TEST(SegmentationTest, FindsTheTableAndBothObjectsWithGravity) {
  const test::SceneCamera cam = test::lookAt(Eigen::Vector3d(0, 0, 0.05), 1.0);
  const ColorCloud cloud = test::render(redBoxAndBlueCan(), cam, 0.0025, 3);
  const PresenseParams p = defaults();
  const Segmentation seg = segmentTabletop(cloud, p.segmentation, cam.up());
  ASSERT_TRUE(seg.reason.empty()) << seg.reason;
  ASSERT_FALSE(seg.planes.empty());
  // The table's normal is world up, in the optical frame.
  EXPECT_GT(std::fabs(seg.planes[0].normal.dot(cam.up())), 0.995);
  ASSERT_EQ(seg.segments.size(), 2u);
  std::vector<std::string> colours;
  for (const Segment& s : seg.segments)
    colours.push_back(s.color_name);
  EXPECT_NE(std::find(colours.begin(), colours.end(), "red"), colours.end());
  EXPECT_NE(std::find(colours.begin(), colours.end(), "blue"), colours.end());
}

TEST(SegmentationTest, FindsThePlaneWithoutGravity) {
  const test::SceneCamera cam = test::lookAt(Eigen::Vector3d(0, 0, 0.05), 1.2, 50.0);
  const ColorCloud cloud = test::render(redBoxAndBlueCan(), cam, 0.0025, 4);
  const Segmentation seg = segmentTabletop(cloud, defaults().segmentation);
  ASSERT_TRUE(seg.reason.empty()) << seg.reason;
  EXPECT_GT(std::fabs(seg.planes[0].normal.dot(cam.up())), 0.99);
  EXPECT_EQ(seg.segments.size(), 2u);
}

TEST(SegmentationTest, TouchingObjectsOfDifferentColoursAreSplit) {
  Scene s;
  // Two boxes side by side, touching along x.
  s.boxes.push_back(
      {Eigen::Vector3d(-0.06, 0.0, 0.06), Eigen::Vector3d(0.12, 0.10, 0.12), 0.0, {210, 30, 30}});
  s.boxes.push_back(
      {Eigen::Vector3d(0.06, 0.0, 0.06), Eigen::Vector3d(0.12, 0.10, 0.12), 0.0, {30, 170, 40}});
  const test::SceneCamera cam = test::lookAt(Eigen::Vector3d(0, 0, 0.06), 1.0);
  const ColorCloud cloud = test::render(s, cam, 0.0025, 5);
  const PresenseParams p = defaults();
  const Segmentation seg = segmentTabletop(cloud, p.segmentation, cam.up());
  ASSERT_EQ(seg.segments.size(), 2u) << seg.reason;
  const Detection d = detectObject(cloud, "the green box", p, cam.up());
  ASSERT_TRUE(d.found) << d.reason;
  EXPECT_EQ(d.color_name, "green");
  EXPECT_LT(sizeError(d.fit.box.size_m, Eigen::Vector3d(0.12, 0.10, 0.12)), 0.12);
}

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

TEST(DetectionTest, GroundsColourAndShapeWords) {
  const test::SceneCamera cam = test::lookAt(Eigen::Vector3d(0, 0, 0.05), 1.0);
  const ColorCloud cloud = test::render(redBoxAndBlueCan(), cam, 0.0025, 8);
  const PresenseParams p = defaults();
  const Detection can = detectObject(cloud, "the blue can", p, cam.up());
  ASSERT_TRUE(can.found) << can.reason;
  EXPECT_EQ(can.fit.shape, ShapeClass::kCylinder);
  EXPECT_EQ(can.candidates, 2);
  EXPECT_GT(can.confidence, 0.8);
  const Detection box = detectObject(cloud, "red box", p, cam.up());
  ASSERT_TRUE(box.found) << box.reason;
  EXPECT_EQ(box.fit.shape, ShapeClass::kBox);
  EXPECT_LT(sizeError(box.fit.box.size_m, Eigen::Vector3d(0.16, 0.10, 0.10)), 0.06)
      << box.fit.box.size_m.transpose();
  // Spatial words: the box is on the image's left (world -x is image left).
  EXPECT_EQ(detectObject(cloud, "the object on the left", p, cam.up()).color_name, "red");
  EXPECT_EQ(detectObject(cloud, "the object on the right", p, cam.up()).color_name, "blue");
  EXPECT_EQ(detectObject(cloud, "the tallest object", p, cam.up()).color_name, "blue");
}

TEST(DetectionTest, AnAmbiguousPromptGivesAlternativesAndLowConfidence) {
  const test::SceneCamera cam = test::lookAt(Eigen::Vector3d(0, 0, 0.05), 1.0);
  const ColorCloud cloud = test::render(redBoxAndBlueCan(), cam, 0.0025, 9);
  const Detection d = detectObject(cloud, "the thing", defaults(), cam.up());
  ASSERT_TRUE(d.found) << d.reason;
  EXPECT_LT(d.confidence, 0.8);
  EXPECT_EQ(d.alternatives.size(), 1u);
  EXPECT_EQ(d.all.size(), 2u);
}

TEST(DetectionTest, NothingMatchingThePromptIsNotFound) {
  const test::SceneCamera cam = test::lookAt(Eigen::Vector3d(0, 0, 0.05), 1.0);
  const ColorCloud cloud = test::render(redBoxAndBlueCan(), cam, 0.0025, 10);
  const Detection d = detectObject(cloud, "the yellow ball", defaults(), cam.up());
  EXPECT_FALSE(d.found);
  EXPECT_FALSE(d.reason.empty());
}

TEST(BadInputTest, EmptyDepthImage) {
  const test::SceneCamera cam = test::lookAt(Eigen::Vector3d(0, 0, 0.05), 1.0);
  std::vector<std::uint8_t> rgb(640 * 480 * 3, 100);
  std::vector<std::uint16_t> depth(640 * 480, 0);
  Result<ColorCloud> cloud = cloudFromRgbd(640, 480, rgb, depth, 0.001, cam.intrinsics);
  ASSERT_TRUE(cloud.ok());
  const Detection d = detectObject(*cloud, "the red box", defaults(), cam.up());
  EXPECT_FALSE(d.found);
  EXPECT_NE(d.reason.find("empty depth"), std::string::npos) << d.reason;
}

TEST(BadInputTest, DepthFullOfHoles) {
  const test::SceneCamera cam = test::lookAt(Eigen::Vector3d(0, 0, 0.05), 1.0);
  ColorCloud cloud = test::render(redBoxAndBlueCan(), cam);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  for (std::size_t i = 0; i < cloud.size(); ++i)
    if (i % 37 != 0)
      cloud.xyz[i] = Eigen::Vector3f::Constant(nan);
  const Detection d = detectObject(cloud, "the red box", defaults(), cam.up());
  EXPECT_FALSE(d.found);
  EXPECT_NE(d.reason.find("holes"), std::string::npos)
      << d.reason << " valid " << cloud.validCount();
}

TEST(BadInputTest, NoSupportPlane) {
  Scene s;
  s.table = false;  // objects floating in front of nothing
  s.boxes.push_back(
      {Eigen::Vector3d(0, 0, 0.05), Eigen::Vector3d(0.6, 0.6, 0.5), 0.2, {200, 30, 30}});
  const test::SceneCamera cam = test::lookAt(Eigen::Vector3d(0, 0, 0.05), 1.5, 0.0);
  const ColorCloud cloud = test::render(s, cam, 0.0025, 11);
  const Detection d = detectObject(cloud, "the red box", defaults());
  EXPECT_FALSE(d.found);
  EXPECT_FALSE(d.reason.empty());
}

TEST(BadInputTest, AnEmptyTableHasNoObject) {
  Scene s;
  const test::SceneCamera cam = test::lookAt(Eigen::Vector3d(0, 0, 0.0), 1.0);
  const Detection d =
      detectObject(test::render(s, cam, 0.0025, 12), "the red box", defaults(), cam.up());
  EXPECT_FALSE(d.found);
  EXPECT_NE(d.reason.find("no object"), std::string::npos) << d.reason;
}

TEST(BadInputTest, NaNAndInfinitePixelsAreIgnored) {
  const test::SceneCamera cam = test::lookAt(Eigen::Vector3d(0, 0, 0.05), 1.0);
  ColorCloud cloud = test::render(redBoxAndBlueCan(), cam, 0.0025, 13);
  for (std::size_t i = 0; i < cloud.size(); i += 11)
    cloud.xyz[i] = Eigen::Vector3f::Constant(i % 2 ? std::numeric_limits<float>::quiet_NaN()
                                                   : std::numeric_limits<float>::infinity());
  const Detection d = detectObject(cloud, "the red box", defaults(), cam.up());
  ASSERT_TRUE(d.found) << d.reason;
  EXPECT_TRUE(d.fit.box.size_m.allFinite());
  EXPECT_TRUE(d.fit.box.center_m.allFinite());
  EXPECT_LT(sizeError(d.fit.box.size_m, Eigen::Vector3d(0.16, 0.10, 0.10)), 0.08);
}

TEST(BadInputTest, MalformedCloudAndParameters) {
  ColorCloud c;
  c.width = 10;
  c.height = 10;
  c.xyz.resize(5);
  EXPECT_FALSE(segmentTabletop(c, SegmentationParams{}).reason.empty());
  SegmentationParams bad;
  bad.cluster_tolerance_m = std::nan("");
  EXPECT_FALSE(bad.validate().empty());
  std::vector<std::uint8_t> rgb(12, 0);
  std::vector<std::uint16_t> depth(3, 1000);  // too few
  EXPECT_FALSE(cloudFromRgbd(2, 2, rgb, depth, 0.001, PinholeIntrinsics{500, 500, 1, 1}).ok());
  EXPECT_FALSE(cloudFromRgbd(2, 2, rgb, std::vector<std::uint16_t>(4, 1000), -1.0,
                             PinholeIntrinsics{500, 500, 1, 1})
                   .ok());
}

TEST(RealCloudTest, MugRadiusFromTheStereoTabletopScene) {
  Result<ColorCloud> cloud =
      loadPcd(FLYAWARE_SHARED_DATA_DIR "/pcl/table_scene_mug_stereo_textured.pcd");
  ASSERT_TRUE(cloud.ok()) << cloud.error().message;
  const Detection d = detectObject(*cloud, "the mug", defaults());
  ASSERT_TRUE(d.found) << d.reason;
  EXPECT_EQ(d.fit.shape, ShapeClass::kCylinder);
  EXPECT_NEAR(d.fit.cylinder_radius_m, 0.0396, 0.003);  // the target
}

TEST(CloudIoTest, MissingAndMalformedFilesAreErrors) {
  EXPECT_FALSE(loadPcd("/nonexistent/cloud.pcd").ok());
  EXPECT_FALSE(loadRgbdPng("/nonexistent/c.png", "/nonexistent/d.png",
                           PinholeIntrinsics{616, 616, 319.5, 239.5}, 0.001)
                   .ok());
}

TEST(CloudIoTest, PngRoundTripKeepsTheDepthToAMillimetre) {
  const test::SceneCamera cam = test::lookAt(Eigen::Vector3d(0, 0, 0.05), 1.0);
  const ColorCloud cloud = test::render(redBoxAndBlueCan(), cam);
  const std::string dir = ::testing::TempDir();
  ASSERT_TRUE(saveRgbdPng(cloud, dir + "/c.png", dir + "/d.png").ok());
  Result<ColorCloud> back = loadRgbdPng(dir + "/c.png", dir + "/d.png", cam.intrinsics, 0.001);
  ASSERT_TRUE(back.ok()) << back.error().message;
  ASSERT_EQ(back->size(), cloud.size());
  for (std::size_t i = 0; i < cloud.size(); i += 97) {
    ASSERT_EQ(std::isfinite(cloud.xyz[i].z()), std::isfinite(back->xyz[i].z()));
    if (std::isfinite(cloud.xyz[i].z())) {
      EXPECT_NEAR(cloud.xyz[i].z(), back->xyz[i].z(), 0.0006);
    }
    EXPECT_EQ(cloud.rgb[i], back->rgb[i]);
  }
}

}  // namespace
}  // namespace flyaware::perception
