// Instances in clutter on ray-cast scenes with exact geometry: touching objects, an object
// standing on another, a lid on its box, a mug's handle, and what lies beyond the support.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "flyaware/perception/box_fit.h"
#include "flyaware/perception/presense.h"
#include "flyaware/perception/segmentation.h"
#include "synthetic_scene.h"

namespace flyaware::perception {
namespace {

using test::Scene;

PresenseParams defaults() {
  Result<PresenseParams> p = loadPresenseParams(FLYAWARE_SOURCE_DIR "/config/presensing.yaml");
  EXPECT_TRUE(p.ok()) << (p.ok() ? "" : p.error().message);
  return p.ok() ? p.value() : PresenseParams{};
}

// Relative size error of l, w, h against truth (l >= w).
double sizeError(const Eigen::Vector3d& est, Eigen::Vector3d truth) {
  if (truth.x() < truth.y())
    std::swap(truth.x(), truth.y());
  return ((est - truth).array().abs() / truth.array()).maxCoeff();
}

// A red box, a yellow box and a blue can in a row, each touching the next.
Scene touchingRow() {
  Scene s;
  s.boxes.push_back(
      {Eigen::Vector3d(-0.10, 0.0, 0.05), Eigen::Vector3d(0.10, 0.10, 0.10), 0.0, {210, 30, 30}});
  s.boxes.push_back(
      {Eigen::Vector3d(0.0, 0.0, 0.04), Eigen::Vector3d(0.10, 0.10, 0.08), 0.0, {230, 200, 30}});
  s.cylinders.push_back({Eigen::Vector2d(0.095, 0.0), 0.045, 0.13, {40, 60, 200}});
  return s;
}

TEST(InstanceSegmentationTest, AnObjectOnALargerOneIsAnObjectOfItsOwn) {
  Scene s;
  s.boxes.push_back(
      {Eigen::Vector3d(0.0, 0.0, 0.05), Eigen::Vector3d(0.26, 0.18, 0.10), 0.2, {200, 40, 30}});
  s.boxes.push_back(
      {Eigen::Vector3d(0.0, 0.0, 0.13), Eigen::Vector3d(0.08, 0.06, 0.06), 0.2, {30, 60, 200}});
  const test::SceneCamera cam = test::lookAt(Eigen::Vector3d(0, 0, 0.08), 0.9, 45.0);
  const ColorCloud cloud = test::render(s, cam, 0.0025, 21);
  const PresenseParams p = defaults();
  const Segmentation seg = segmentTabletop(cloud, p.segmentation, cam.up());
  ASSERT_EQ(seg.segments.size(), 2u) << seg.reason;
  const Detection top = detectObject(cloud, "the blue box", p, cam.up());
  ASSERT_TRUE(top.found) << top.reason;
  // Its box starts on the lower box's top, not on the table.
  EXPECT_LT(sizeError(top.fit.box.size_m, Eigen::Vector3d(0.08, 0.06, 0.06)), 0.2)
      << top.fit.box.size_m.transpose();
  const Detection bottom = detectObject(cloud, "the red box", p, cam.up());
  ASSERT_TRUE(bottom.found) << bottom.reason;
  EXPECT_LT(sizeError(bottom.fit.box.size_m, Eigen::Vector3d(0.26, 0.18, 0.10)), 0.1)
      << bottom.fit.box.size_m.transpose();
}

TEST(InstanceSegmentationTest, ALidOfAnotherColourStaysWithItsBox) {
  Scene s;
  s.boxes.push_back(
      {Eigen::Vector3d(0.0, 0.0, 0.04), Eigen::Vector3d(0.22, 0.12, 0.08), 0.3, {60, 150, 210}});
  s.boxes.push_back(
      {Eigen::Vector3d(0.0, 0.0, 0.0875), Eigen::Vector3d(0.23, 0.13, 0.015), 0.3, {210, 30, 40}});
  const test::SceneCamera cam = test::lookAt(Eigen::Vector3d(0, 0, 0.05), 1.0, 40.0);
  const ColorCloud cloud = test::render(s, cam, 0.0025, 22);
  const PresenseParams p = defaults();
  const Segmentation seg = segmentTabletop(cloud, p.segmentation, cam.up());
  ASSERT_EQ(seg.segments.size(), 1u) << seg.reason;
  const Detection d = detectObject(cloud, "the container with the red lid", p, cam.up());
  ASSERT_TRUE(d.found) << d.reason;
  EXPECT_LT(sizeError(d.fit.box.size_m, Eigen::Vector3d(0.23, 0.13, 0.095)), 0.1)
      << d.fit.box.size_m.transpose();
}

TEST(InstanceSegmentationTest, TouchingObjectsOfThreeColoursComeApart) {
  const Scene s = touchingRow();
  const test::SceneCamera cam = test::lookAt(Eigen::Vector3d(0, 0, 0.05), 1.0, 40.0);
  const ColorCloud cloud = test::render(s, cam, 0.0025, 23);
  const PresenseParams p = defaults();
  const Segmentation seg = segmentTabletop(cloud, p.segmentation, cam.up());
  ASSERT_EQ(seg.segments.size(), 3u) << seg.reason;
  const Detection d = detectObject(cloud, "the yellow box", p, cam.up());
  ASSERT_TRUE(d.found) << d.reason;
  EXPECT_LT(sizeError(d.fit.box.size_m, Eigen::Vector3d(0.10, 0.10, 0.08)), 0.15)
      << d.fit.box.size_m.transpose();
  const Detection can = detectObject(cloud, "the blue can", p, cam.up());
  ASSERT_TRUE(can.found) << can.reason;
  EXPECT_EQ(can.fit.shape, ShapeClass::kCylinder);
}

TEST(InstanceSegmentationTest, TheThreadCountDoesNotChangeTheResult) {
  // The colour split and the box fits run per cluster on segmentation.threads threads; each
  // cluster's result has its own slot, so one thread and four give the same segments and fits.
  Scene s = touchingRow();
  s.cylinders.push_back({Eigen::Vector2d(-0.05, 0.20), 0.04, 0.10, {40, 160, 60}});
  s.boxes.push_back(
      {Eigen::Vector3d(0.15, 0.2, 0.03), Eigen::Vector3d(0.12, 0.08, 0.06), 0.4, {200, 200, 200}});
  const test::SceneCamera cam = test::lookAt(Eigen::Vector3d(0, 0.1, 0.05), 1.0, 40.0);
  const ColorCloud cloud = test::render(s, cam, 0.0025, 29);
  PresenseParams one = defaults(), four = defaults();
  one.segmentation.threads = 1;
  four.segmentation.threads = 4;
  const Segmentation a = segmentTabletop(cloud, one.segmentation, cam.up());
  const Segmentation b = segmentTabletop(cloud, four.segmentation, cam.up());
  ASSERT_GE(a.segments.size(), 4u) << a.reason;
  ASSERT_EQ(a.segments.size(), b.segments.size());
  for (std::size_t k = 0; k < a.segments.size(); ++k) {
    EXPECT_EQ(a.segments[k].indices, b.segments[k].indices) << "segment " << k;
    EXPECT_EQ(a.segments[k].color_name, b.segments[k].color_name) << "segment " << k;
  }
  for (const char* prompt : {"the yellow box", "the blue can", "the green can", "the white box"}) {
    const Detection x = detectObject(cloud, prompt, one, cam.up());
    const Detection y = detectObject(cloud, prompt, four, cam.up());
    ASSERT_TRUE(x.found) << prompt << ": " << x.reason;
    ASSERT_EQ(x.found, y.found) << prompt;
    EXPECT_EQ(x.label, y.label) << prompt;
    EXPECT_EQ(x.fit.box.size_m, y.fit.box.size_m) << prompt;
    EXPECT_EQ(x.fit.box.center_m, y.fit.box.center_m) << prompt;
    EXPECT_EQ(x.candidates, y.candidates) << prompt;
  }
}

TEST(InstanceSegmentationTest, SupervoxelsAndLccpAlsoSplitTouchingObjects) {
  // The alternative backend (segmentation.lccp): convex patches joined across convex edges.
  Scene s;
  s.boxes.push_back(
      {Eigen::Vector3d(-0.06, 0.0, 0.05), Eigen::Vector3d(0.10, 0.10, 0.10), 0.0, {210, 30, 30}});
  s.cylinders.push_back({Eigen::Vector2d(0.045, 0.0), 0.045, 0.13, {40, 60, 200}});
  const test::SceneCamera cam = test::lookAt(Eigen::Vector3d(0, 0, 0.05), 0.9, 40.0);
  const ColorCloud cloud = test::render(s, cam, 0.0025, 25);
  PresenseParams p = defaults();
  p.segmentation.lccp = true;
  p.segmentation.split_by_color = false;  // the split by convexity alone
  const Segmentation seg = segmentTabletop(cloud, p.segmentation, cam.up());
  ASSERT_EQ(seg.segments.size(), 2u) << seg.reason;
  const Detection can = detectObject(cloud, "the blue can", p, cam.up());
  ASSERT_TRUE(can.found) << can.reason;
  EXPECT_EQ(can.fit.shape, ShapeClass::kCylinder);
  EXPECT_NEAR(can.fit.box.size_m.z(), 0.13, 0.01);
}

TEST(InstanceSegmentationTest, AMugsHandleStaysWithTheMug) {
  Scene s;
  s.cylinders.push_back({Eigen::Vector2d(0.0, 0.0), 0.04, 0.10, {40, 160, 60}});
  // The handle: a thin box touching the mug's side, as tall as most of the mug.
  s.boxes.push_back(
      {Eigen::Vector3d(0.052, 0.0, 0.05), Eigen::Vector3d(0.025, 0.012, 0.07), 0.0, {40, 160, 60}});
  const test::SceneCamera cam = test::lookAt(Eigen::Vector3d(0, 0, 0.05), 0.8, 40.0);
  const ColorCloud cloud = test::render(s, cam, 0.0025, 24);
  const PresenseParams p = defaults();
  const Segmentation seg = segmentTabletop(cloud, p.segmentation, cam.up());
  ASSERT_EQ(seg.segments.size(), 1u) << seg.reason;
  const Detection d = detectObject(cloud, "the green mug", p, cam.up());
  ASSERT_TRUE(d.found) << d.reason;
  EXPECT_NEAR(d.fit.box.size_m.z(), 0.10, 0.01);
}

TEST(InstanceSegmentationTest, NothingBeyondTheSupportsEdgeIsAnObject) {
  Scene s;
  s.table_half_size = 0.3;
  s.boxes.push_back(
      {Eigen::Vector3d(0.0, 0.0, 0.05), Eigen::Vector3d(0.10, 0.08, 0.10), 0.0, {210, 30, 30}});
  // A box at table height beyond the table's edge (on a shelf the camera does not see).
  s.boxes.push_back(
      {Eigen::Vector3d(0.5, 0.1, 0.05), Eigen::Vector3d(0.10, 0.08, 0.10), 0.0, {30, 170, 40}});
  const test::SceneCamera cam = test::lookAt(Eigen::Vector3d(0.1, 0, 0.05), 1.2, 45.0);
  const ColorCloud cloud = test::render(s, cam, 0.0025, 25);
  const PresenseParams p = defaults();
  const Segmentation seg = segmentTabletop(cloud, p.segmentation, cam.up());
  ASSERT_EQ(seg.segments.size(), 1u) << seg.reason;
  EXPECT_EQ(seg.segments[0].color_name, "red");
  const Detection d = detectObject(cloud, "the green box", p, cam.up());
  EXPECT_FALSE(d.found) << d.label << " " << d.fit.box.center_m.transpose();
}

TEST(InstanceSegmentationTest, ATopFaceIsNoSupport) {
  // Two wide flat boxes side by side: their tops are horizontal planes, but smaller than a support.
  Scene s;
  s.boxes.push_back(
      {Eigen::Vector3d(-0.14, 0.0, 0.03), Eigen::Vector3d(0.25, 0.18, 0.06), 0.0, {210, 30, 30}});
  s.boxes.push_back(
      {Eigen::Vector3d(0.14, 0.0, 0.03), Eigen::Vector3d(0.25, 0.18, 0.06), 0.0, {210, 30, 30}});
  const test::SceneCamera cam = test::lookAt(Eigen::Vector3d(0, 0, 0.03), 1.0, 50.0);
  const ColorCloud cloud = test::render(s, cam, 0.0025, 26);
  const Segmentation seg = segmentTabletop(cloud, defaults().segmentation, cam.up());
  ASSERT_FALSE(seg.planes.empty()) << seg.reason;
  EXPECT_NEAR(seg.planes[0].height(cam.T_world_optical.inverse() * Eigen::Vector3d(0, 0, 0)), 0.0,
              0.005);  // the table, not a box top
  EXPECT_GE(seg.segments.size(), 1u);
}

}  // namespace
}  // namespace flyaware::perception
