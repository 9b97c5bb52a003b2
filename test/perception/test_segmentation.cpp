// segmentTabletop on ray-cast scenes with exact geometry: the support plane with and without
// gravity, and touching objects split by colour; the white balance of a frame.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "flyaware/perception/segmentation.h"
#include "tabletop_fixtures.h"

namespace flyaware::perception {
namespace {

using test::defaults;
using test::redBoxAndBlueCan;
using test::Scene;
using test::sizeError;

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

// A 100 x 100 frame, the first `share` of its pixels of colour a, the rest of colour b.
ColorCloud twoColourFrame(std::array<std::uint8_t, 3> a, std::array<std::uint8_t, 3> b,
                          double share) {
  ColorCloud c;
  c.width = c.height = 100;
  c.xyz.assign(100 * 100, Eigen::Vector3f(0.0f, 0.0f, 1.0f));
  c.rgb.assign(100 * 100, b);
  for (int i = 0; i < static_cast<int>(share * 100 * 100); ++i)
    c.rgb[i] = a;
  return c;
}

TEST(WhiteBalanceTest, ACastOnAWhiteLabelGoes) {
  // A white label read bluish (chroma 0.11) beside a red can.
  const ColorCloud c = twoColourFrame({200, 205, 225}, {200, 40, 40}, 0.2);
  const ColorCloud w = whiteBalanced(c, 1.5);
  const auto& white = w.rgb.front();
  EXPECT_LE(std::max({white[0], white[1], white[2]}) - std::min({white[0], white[1], white[2]}), 3);
  EXPECT_EQ(colorName(rgbToHsv(w.rgb.back())), "red");
}

TEST(WhiteBalanceTest, ATintedSurfaceIsNoWhite) {
  // A blue-grey carpet (chroma 0.23) and a pink box, no white: the frame keeps its colours, and
  // pink stays pink rather than turning red.
  const ColorCloud c = twoColourFrame({115, 128, 150}, {240, 115, 165}, 0.7);
  const ColorCloud w = whiteBalanced(c, 1.5);
  EXPECT_EQ(w.rgb, c.rgb);
  EXPECT_EQ(colorName(rgbToHsv(w.rgb.back())), "pink");
}

}  // namespace
}  // namespace flyaware::perception
